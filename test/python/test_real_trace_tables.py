"""scripts/real_trace_tables.py: the real-trace tables from small evaluate CSVs, text in, text out."""
import real_trace_tables as rtt
from helpers import EVAL_HEADER, eval_row, write


def table2_csv(path, acc):
    return write(path, [
        EVAL_HEADER,
        eval_row("table2", 7, "fused", "0", acc, 1.0, 0.78, 1.0, thesis=("0.92", "1.00", "0.83", "1.00")),
        eval_row("table2", 7, "fused", "1e-06", 0.97, 1.0, 0.93, 1.0),
        eval_row("table2", 7, "average", "", 0.54, 0.1, 0.0, 1.0, thesis=("0.54", "0.00", "0.00", "1.00")),
        eval_row("table2", 7, "max", "", 0.94, 0.89, 1.0, 0.89, thesis=("0.94", "0.89", "1.00", "0.89")),
        eval_row("table2", 7, "robot", "", 0.63, 1.0, 0.21, 1.0),
    ])


def test_load_keys_the_method_with_process_noise_as_q(tmp_path):
    data = rtt.load(table2_csv(str(tmp_path / "m.csv"), 0.90))
    assert sorted(data[7]) == ["average", "fused", "max", "q", "robot"]
    assert data[7]["q"]["process_noise"] == "1e-06"


def test_table2_text(tmp_path, capsys):
    main = table2_csv(str(tmp_path / "m.csv"), 0.90)
    real = table2_csv(str(tmp_path / "r.csv"), 0.88)
    rtt.table2(main, real, "synthetic")
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("| # | p | mu_s | sigma_s | theta | mu_p, sigma_p | W | | P | Ours Acc | Prec | Rec | "
                               "Spec | Ours (q = 1e-06) Acc |")
    assert lines[2] == ("| 7 | 1 | llll | hhhh | 0.75 | 0.50, 0.05 | 5 | thesis | | 0.92 | 1.00 | 0.83 | 1.00 | - | - | "
                        "- | - | 0.54 | 0.00 | 0.00 | 1.00 | 0.94 | 0.89 | 1.00 | 0.89 |")
    assert lines[3] == ("| | | | | | | | synthetic | 260 | 0.90 | 1.00 | 0.78 | 1.00 | 0.97 | 1.00 | 0.93 | 1.00 | 0.54 | "
                        "0.10 | 0.00 | 1.00 | 0.94 | 0.89 | 1.00 | 0.89 |")
    assert lines[4].startswith("| | | | | | | | real (vtest) | 260 | 0.88 |")
    assert len(lines) == 5


def test_variants_text(tmp_path, capsys):
    a = table2_csv(str(tmp_path / "a.csv"), 0.90)
    listing = write(str(tmp_path / "v.txt"), ["changepoint,1e-6,300,%s" % a, "window30,1e-6,never,"])
    rtt.variants(listing)
    lines = capsys.readouterr().out.splitlines()
    assert "Row 7 (p 1, llll/hhhh, theta 0.75, W 5)" in lines[0]
    assert lines[2] == ("| `changepoint` | 1e-6 | 300 | 0.90 / 1.00 / 0.78 / 1.00 | 0.97 / 1.00 / 0.93 / 1.00 | "
                        "0.54 / 0.10 / 0.00 / 1.00 | 0.94 / 0.89 / 1.00 / 0.89 | 0.90 / 0.97 / 0.54 / 0.94 |")
    assert lines[3] == "| `window30` | 1e-6 | never | - | - | - | - | - |"
