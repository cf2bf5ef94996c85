"""scripts/report_prose.py on the command line: choose-q on a small CSV, bad usage."""
import os
import subprocess
import sys

from helpers import EVAL_HEADER, eval_row, write

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "report_prose.py")


def test_choose_q(tmp_path):
    rows = [EVAL_HEADER] + [eval_row("grid", 0, "fused", q, acc, 1.0, 1.0, 1.0)
                            for q, acc in (("0", 0.7), ("1e-08", 0.80), ("1e-06", 0.90), ("0.001", 0.85))]
    out = subprocess.run([sys.executable, SCRIPT, "choose-q", write(str(tmp_path / "e.csv"), rows)],
                         capture_output=True, text=True)
    assert out.returncode == 0
    assert out.stdout == "1e-06\n"


def test_bad_usage():
    out = subprocess.run([sys.executable, SCRIPT], capture_output=True, text=True)
    assert out.returncode == 2 and "Usage:" in out.stderr
    out = subprocess.run([sys.executable, SCRIPT, "fragments", "stray"], capture_output=True, text=True)
    assert out.returncode == 2
