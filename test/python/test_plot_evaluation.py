"""scripts/plot_evaluation.py: the trace readers, the level runs of the step response, and the figures
drawn from small trace directories (real PNGs)."""
import math
import os

import pytest

import plot_evaluation as pe
from helpers import write

STEPS_HEADER = ("stamp,phase," + ",".join("%s,%s_level,%s_weight_camera,%s_weight_cloud" % (k, k, k, k)
                                          for k in ("robot", "thesis", "thesis_q", "thesis_fix", "average", "max")))


def scenario_dir(tmp_path):
    d = str(tmp_path / "traces")
    write(os.path.join(d, "scenario_phases.csv"), ["name,start,end,seed", "nobody,0.00,1.00,1",
                                                    "\"noisy camera, steady cloud\",1.00,2.00,1"])
    rows = [STEPS_HEADER]
    for k in range(1, 30):
        t = k / 15.0
        level = "clear" if t < 1.0 else "brake"
        method = "%.6f,%s,0.5,0.5" % (0.0 if t < 1.0 else 0.9, level)
        baseline = "%.6f,%s,," % (0.0 if t < 1.0 else 0.9, level)
        rows.append("%.4f,%s,%s" % (t, "nobody" if t < 1.0 else "\"noisy camera, steady cloud\"",
                                    ",".join([method] * 4 + [baseline] * 2)))
    write(os.path.join(d, "scenario_steps.csv"), rows)
    write(os.path.join(d, "scenario_inputs.csv"), ["stamp,modality,detected,score", "0.0130,camera,0,",
                                                    "1.0130,camera,1,0.900000", "1.0410,cloud,1,0.850000"])
    return d


def test_level_runs():
    runs = pe.level_runs([0.1, 0.2, 0.3, 0.4], ["clear", "clear", "brake", "slow"], 0.1)
    assert [r[2] for r in runs] == ["clear", "brake", "slow"]
    assert [r[:2] for r in runs] == [pytest.approx((0.0, 0.2)), pytest.approx((0.2, 0.3)), pytest.approx((0.3, 0.4))]
    assert pe.level_runs([], [], 0.1) == []


def test_load_scenario(tmp_path):
    phases, steps, inputs = pe.load_scenario(scenario_dir(tmp_path))
    assert phases == [("nobody", 0.0, 1.0), ("noisy camera, steady cloud", 1.0, 2.0)]
    assert len(steps["stamp"]) == 29
    assert steps["robot_level"][0] == "clear" and steps["max_level"][-1] == "brake"
    assert math.isnan(steps["average_weight_camera"][0])
    assert steps["phase"][-1] == "noisy camera, steady cloud"
    assert inputs[0] == (0.013, "camera", False, None)
    assert inputs[2] == (1.041, "cloud", True, 0.85)


def test_step_response_figure(tmp_path):
    d = scenario_dir(tmp_path)
    path = str(tmp_path / "fig10.png")
    pe.step_response(d, path, "1e-06")
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000


def config_trace(d, name, robot=True):
    rows = ["frame,modality1,simulated,truth,fused,fused_q,average,max" + (",robot" if robot else "")]
    for t in range(560):
        m1 = "" if t < 150 else "0.900000"
        rows.append("%d,%s,0.150000,%d,0.5,0.5,0.5,0.9%s" % (t, m1, 1 if t >= 300 else 0, ",0.6" if robot else ""))
    write(os.path.join(d, name), rows)


def test_find_and_load_trace(tmp_path):
    d = str(tmp_path / "t")
    write(os.path.join(d, "index.csv"), [
        "file,pattern,mu_s,sigma_s,theta,prior_mean,prior_std,window,process_noise,seed,stable_from",
        "a.csv,1,llll,hhhh,0.75,0.50,0.05,5,1e-06,1,300"])
    config_trace(d, "a.csv")
    index = pe.load_index(d)
    row = pe.find(index, 1, "llll", "hhhh", 0.75, 5, 0.5)
    assert row["file"] == "a.csv"
    t = pe.load_trace(d, row)
    assert math.isnan(t["modality1"][0]) and t["modality1"][200] == 0.9
    assert t["robot"][10] == 0.6
    with pytest.raises(SystemExit):
        pe.find(index, 2, "llll", "hhhh", 0.75, 5, 0.5)
    path = str(tmp_path / "f.png")
    pe.figure(d, [row, row], 2, "test", path)  # with the robot column
    config_trace(d, "a.csv", robot=False)
    pe.figure(d, [row], 1, "test", path)  # traces of an older evaluate: no robot column
    assert open(path, "rb").read()[:4] == b"\x89PNG"
