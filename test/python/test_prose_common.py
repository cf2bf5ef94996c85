"""scripts/prose_common.py: formatting, the readers of evaluate's outputs and the shared analyses."""
import prose_common as pc
from helpers import EVAL_HEADER, eval_row, write


def test_number_formats():
    assert pc.f2(0.875) == "0.88"
    assert pc.fq("1e-06") == "1e-6"
    assert pc.fq("0.0001") == "1e-4"
    assert pc.fq("2e-06") == "2e-6"
    assert pc.fq("0") == "0"
    assert pc.span(0.861, 0.879) == "0.86-0.88"
    assert pc.span(0.901, 0.899) == "0.90"
    assert pc.frames_range(3, 3) == "frame 3"
    assert pc.frames_range(3, 9) == "frames 3-9"


def test_lists_and_changes():
    assert pc.rows_list([]) == "none"
    assert pc.rows_list([7]) == "row 7"
    assert pc.rows_list([1, 2, 7]) == "rows 1, 2 and 7"
    assert pc.join_and(["a", "b", "c"]) == "a, b and c"
    assert pc.join_and(["a"]) == "a"
    assert pc.change(0.5, 0.502) == "stays at 0.50"
    assert pc.change(0.5, 0.8) == "rises from 0.50 to 0.80"
    assert pc.change(0.8, 0.5, " (q)") == "falls from 0.80 to 0.50 (q)"


def test_load_eval_and_grid_mean(tmp_path):
    csv = write(str(tmp_path / "e.csv"), [
        EVAL_HEADER,
        eval_row("grid", 0, "fused", "0", 0.80, 1.0, 0.6, 1.0),
        eval_row("grid", 0, "fused", "1e-06", 0.90, 1.0, 0.8, 1.0),
        eval_row("grid", 0, "robot", "", 0.70, 1.0, 0.4, 1.0),
        eval_row("grid", 0, "fused", "0", 0.60, 1.0, 0.6, 1.0, config=("2", "llll", "hhhh", "0.75", "0.50", "0.05", "5")),
        eval_row("table2", 7, "fused", "0", 0.90, 1.0, 0.78, 1.0, thesis=("0.92", "1.00", "0.83", "1.00")),
    ])
    grid, t2 = pc.load_eval(csv)
    assert len(grid) == 2
    key = ("1", "llll", "hhhh", "0.75", "0.50", "0.05", "5")
    assert set(grid[key]) == {"fused:0", "fused:1e-06", "robot"}
    assert t2[7]["fused:0"]["thesis_rec"] == "0.83"
    assert pc.qs_of(grid) == ["0", "1e-06"]
    assert abs(pc.grid_mean(grid, "fused:0", "acc") - 0.70) < 1e-12
    assert abs(pc.grid_mean(grid, "fused:0", "acc", lambda k: k[0] == "2") - 0.60) < 1e-12
    assert pc.four(t2[7]["fused:0"]) == "0.90 / 1.00 / 0.78 / 1.00"
    assert pc.thesis4(t2[7]["fused:0"]) == "0.92 / 1.00 / 0.83 / 1.00"


def test_recommend_q_takes_the_smallest_within_the_tie(tmp_path):
    rows = [EVAL_HEADER]
    for q, acc in (("0", 0.80), ("1e-07", 0.886), ("1e-06", 0.890), ("1e-05", 0.889)):
        rows.append(eval_row("grid", 0, "fused", q, acc, 1.0, 1.0, 1.0))
    grid, _ = pc.load_eval(write(str(tmp_path / "e.csv"), rows))
    assert pc.recommend_q(grid) == "1e-07"  # 0.886 is within 0.005 of the best 0.890


def test_markdown_sections_and_claims(tmp_path):
    md = write(str(tmp_path / "t.md"), [
        "<!-- begin claims -->",
        "| Claim (thesis) | Thesis | q0 | q | Verdict (q = 0) | Verdict (q) |",
        "|---|---|---|---|---|---|",
        "| Higher precision | \"consistently\" | precision 3, specificity 4, both 2 of 5 configurations | both 5 of 5 "
        "configurations | does not hold | holds |",
        "<!-- end claims -->",
    ])
    c = pc.claims(md)
    assert len(c) == 1 and c[0][0] == "Higher precision"
    assert pc.claim_counts(c[0][2]) == (2, 5)
    assert pc.holds(c[0][5]) and not pc.holds(c[0][4])
    assert pc.md_section(md, "other") == []


def test_trace_analyses():
    trace = [dict(truth=t, fused=f) for t, f in
             (("0", "0.2"), ("0", "0.8"), ("0", "0.9"), ("1", "0.7"), ("1", "0.8"), ("0", "0.76"))]
    assert pc.fp_runs(trace, 0.75) == (3, [[1, 2], [5, 5]])
    assert pc.rise_frame(trace, 0.75) == 4
    assert pc.rise_frame(trace + [dict(truth="0", fused="0.1")], 0.75) is None
    # windows of W = 3 detected scores with a variance below epsilon: the saturated run 1.0, 1.0, 1.0
    detected = [True, True, True, True, False, True]
    score = [0.5, 1.0, 1.0, 1.0, 0.0, 1.0]
    assert pc.low_variance_windows(detected, score, 3, 1e-6, 6) == [3, 5]


def test_help_defaults_and_header_default(tmp_path):
    text = ("options:\n"
            "  --scale S              image scale factor (default 1.05)\n"
            "  --every N              full scan every N frames (0.5 s at 15 Hz)\n"
            "  --min-size W --max-size H  box limits (default 40, 400)\n")
    assert pc.help_defaults(text) == [("--scale", "1.05", "image scale factor"),
                                      ("--min-size", "40", "box limits"), ("--max-size", "400", "box limits")]
    hdr = write(str(tmp_path / "p.h"), ["  double prior_mean = 0.5;  ///< mu_p", "  double slow_threshold = 0.3;"])
    assert pc.header_default(hdr, "prior_mean") == "0.5"
    assert pc.header_default(hdr, "slow_threshold") == "0.3"
    assert pc.header_default(hdr, "absent") is None
    assert pc.header_default(str(tmp_path / "missing.h"), "prior_mean") is None


def test_wrap_keeps_tables_and_list_indentation():
    text = "- " + " ".join(["word"] * 30) + "\n| a | b |"
    out = pc.wrap(text, width=40).split("\n")
    assert out[0].startswith("- word") and len(out[0]) <= 40
    assert all(line.startswith("  word") for line in out[1:-1])
    assert out[-1] == "| a | b |"
