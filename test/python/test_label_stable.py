"""scripts/label_stable.py: the stable part of a score trace, by hand-made series."""
import subprocess
import sys
import os

import label_stable as ls
from helpers import write

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "label_stable.py")


def trace_csv(path, rows):
    return write(path, ["frame,detected,score,x,y,width,height"] +
                 ["%d,%d,%s,10,20,30,40" % (t, d, s) for t, d, s in rows])


def test_change_point_of_a_step():
    t, before, after = ls.change_point([0.1] * 6 + [0.9] * 4)
    assert t == 6
    assert abs(before - 0.1) < 1e-12 and abs(after - 0.9) < 1e-12
    # ties: the earliest
    assert ls.change_point([0.0, 1.0, 0.0, 1.0])[0] == 1


def test_window_rule_and_rules():
    detected = [False] * 5 + [True] * 10
    score = [0.0] * 5 + [0.95] * 10
    assert ls.window_rule(detected, score, 4, 4, 0.9) == 5
    assert ls.window_rule(detected, score, 4, 4, 0.99) is None
    names = [name for name, _, _ in ls.rules(detected, score)]
    assert names == ["changepoint", "detected", "high", "window30", "window60"]


def test_load_and_tracks(tmp_path):
    path = trace_csv(str(tmp_path / "t.csv"), [(0, 1, "0.5"), (1, 1, "0.7"), (3, 0, ""), (5, 1, "0.9"), (9, 1, "0.2")])
    detected, score, boxes = ls.load(path, 8)
    assert detected == [True, True, False, False, False, True, False, False]
    assert score[1] == 0.7 and score[3] == 0.0
    assert boxes[0] == (10.0, 20.0, 30.0, 40.0) and boxes[2] is None
    k = ls.tracks(detected, score, boxes)
    assert k == [dict(start=0, end=5, n=3, sum=0.5 + 0.7 + 0.9)]
    assert abs(ls.iou((0, 0, 2, 2), (1, 0, 2, 2)) - 2.0 / 6.0) < 1e-12


def test_command_line(tmp_path):
    rows = [(t, 1 if t >= 300 else 0, "0.95" if t >= 300 else "") for t in range(560)]
    path = trace_csv(str(tmp_path / "t.csv"), rows)
    out = subprocess.run([sys.executable, SCRIPT, path], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout == "300\n"
    flat = trace_csv(str(tmp_path / "f.csv"), [(t, 0, "") for t in range(560)])
    out = subprocess.run([sys.executable, SCRIPT, flat], capture_output=True, text=True)
    assert out.returncode == 1 and "never becomes stable" in out.stderr
    assert subprocess.run([sys.executable, SCRIPT], capture_output=True).returncode == 2
