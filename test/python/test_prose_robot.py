"""scripts/prose_robot.py: the scenario verdicts and the trace analyses behind the robot-mode prose, and
the fragments on small inputs (the exact sentences)."""
import math
import os

import prose_robot as pr
from helpers import write

SCEN_HEADER = ("variant,method,seed,nobody_clear_share,onset,person_brake_share,gone_clear,blind_not_clear,"
               "return_clear,false_brake_share,steady_weight_share,meets_targets,missed")


def scen_row(variant, method, seed, onset="0.1333", gone="0.8000", blind="0.4667", met=1, missed="",
             nobody="1.0000", false_brake="0.0000", steady="1.0000"):
    return ",".join([variant, method, str(seed), nobody, onset, "0.9000", gone, blind, "0.1333", false_brake, steady,
                     str(met), missed])


def scenarios(tmp_path):
    rows = [SCEN_HEADER]
    for v in ("default noise", "harsher noise"):
        rows.append(scen_row(v, "robot", 1))
        rows.append(scen_row(v, "robot", 2, onset="0.5333" if v == "harsher noise" else "0.2667",
                             met=0 if v == "harsher noise" else 1,
                             missed="person appears: first BRAKE after 0.533 s (target <= 0.5 s)"
                             if v == "harsher noise" else ""))
        for m in ("thesis", "thesis_q"):
            for s in (1, 2):
                rows.append(scen_row(v, m, s, gone="inf", blind="0.0000", met=0, nobody="0.0000",
                                     false_brake="1.0000", steady="0.6667"))
        for m in ("thesis_fix", "average", "max"):
            for s in (1, 2):
                rows.append(scen_row(v, m, s, onset="0.9333", gone="0.3333", blind="inf", met=0,
                                     false_brake="0.1200" if m == "max" else "0.0000"))
    return write(str(tmp_path / "s.csv"), rows)


def test_load_and_statistics(tmp_path):
    sc = pr.load_scenarios(scenarios(tmp_path))
    robot = sc["default noise"]["robot"]
    assert len(robot) == 2 and robot[1]["onset"] == 0.2667
    mean, worst, never = pr.time_stats(robot, "onset")
    assert abs(mean - 0.2) < 1e-12 and worst == 0.2667 and never == 0
    assert pr.time_stats(sc["default noise"]["thesis"], "gone_clear") == (None, None, 2)
    assert pr.seconds((0.2, 0.2667, 0)) == "0.20 s (at most 0.27 s)"
    assert pr.seconds((0.2, 0.2667, 1)) == "0.20 s (at most 0.27 s); never in 1 seeds"
    assert pr.seconds((None, None, 2)) == "never"
    assert pr.timed((None, None, 2), "CLEAR %s later", "never CLEAR") == "never CLEAR"
    assert pr.timed((0.5, 0.5, 0), "CLEAR %s later", "never CLEAR") == "CLEAR 0.50 s (at most 0.50 s) later"
    assert pr.met(sc["harsher noise"]["robot"]) == 1
    assert pr.num(0.005) == "0.005" and pr.num(2.0) == "2"


def test_frame_errors_by_where_they_fall():
    trace = [dict(truth="1", modality1="", robot="0.1", fused="0.9"),       # FN, modality 1 missing
             dict(truth="0", modality1="0.5", robot="0.8", fused="0.1"),    # FP, before the stable part
             dict(truth="1", modality1="0.9", robot="0.7", fused="0.8"),    # FN in the stable part
             dict(truth="1", modality1="0.9", robot="0.9", fused="0.8")]    # TP
    e = pr.frame_errors(trace, 0.75, "robot", 2)
    assert e == {"fn": {"missing": 1, "unstable": 0, "stable": 1}, "fp": {"missing": 0, "unstable": 1, "stable": 0}}
    assert pr.dominant(e["fp"]) == "unstable"
    assert pr.dominant({"a": 0, "b": 0}) is None
    assert abs(pr.sample_variance([1.0, 2.0, 3.0, math.nan]) - 1.0) < 1e-12
    assert math.isnan(pr.sample_variance([1.0]))


def test_config_number(tmp_path):
    md = write(str(tmp_path / "m.md"), [
        "<!-- begin robot_configuration -->", "| Setting | Value |", "|---|---|",
        "| Robot mode on the thesis' protocol | ...; process noise rate 2 per s, variance floor 0.005; ... |",
        "| Frames | 15 per second: frame t ... |", "<!-- end robot_configuration -->"])
    assert pr.config_number(md, "Robot mode on the thesis' protocol", r"variance floor ([0-9.e+-]+)") == 0.005
    assert pr.config_number(md, "Frames", r"^([0-9.]+) per second") == 15.0
    assert pr.config_number(md, "Absent", r"(\d)") is None


class FakeReport(pr.RobotProse):
    def __init__(self, a):
        self.a = a
        self.q_eval = "1e-06"


def test_scenario_fragments(tmp_path):
    r = FakeReport(dict(scenario_csv=scenarios(tmp_path)))
    text = r.robot_scenarios()
    lines = text.split("\n")
    assert len(lines) == 4 and all(line.startswith("- **") for line in lines)
    assert lines[0].startswith("- **The robot mode meets every target in 2 of 2 seeds with the default noise and 1 of "
                               "2 seeds with the harsher noise** (missed: harsher noise, seed 2: person appears: first "
                               "BRAKE after 0.533 s (target <= 0.5 s)). With the default noise: first BRAKE 0.20 s (at "
                               "most 0.27 s) after the person appears, CLEAR for good 0.80 s (at most 0.80 s) after the "
                               "person leaves")
    assert "- **The thesis mode (q = 0 and q = 1e-6 per step) misses a target in every one of the 2 seeds.**" in text
    assert "after the person leaves it is never CLEAR again" in text
    assert "it stays CLEAR when every sensor dies" in text
    assert "max brakes on the camera's false alarms in a share of 0.12 of the steps (worst seed 0.12" in text
    assert r.robot_recommendation_short() == (" (the package's default; it meets every target of the scenario suite "
                                              "in 2 of 2 seeds)")
    assert FakeReport(dict()).robot_scenarios() == "(The scenario suite was not run.)"
    assert FakeReport(dict(scenario_csv=os.path.join(str(tmp_path), "none.csv"))).robot_recommendation() is None


def protocol_report(tmp_path):
    """A run of one Table 2 row (row 7) whose robot mode loses recall in modality 1's stable part."""
    from helpers import EVAL_HEADER, eval_row
    import prose_common as pc
    csv = write(str(tmp_path / "e.csv"), [
        EVAL_HEADER,
        eval_row("grid", 0, "fused", "0", 0.90, 1.0, 0.78, 1.0), eval_row("grid", 0, "fused", "1e-06", 0.97, 1.0, 0.93, 1.0),
        eval_row("grid", 0, "robot", "", 0.63, 1.0, 0.21, 1.0), eval_row("grid", 0, "average", "", 0.54, 0.0, 0.0, 1.0),
        eval_row("grid", 0, "max", "", 0.94, 0.89, 1.0, 0.89),
        eval_row("table2", 7, "fused", "0", 0.90, 1.0, 0.78, 1.0), eval_row("table2", 7, "fused", "1e-06", 0.97, 1.0, 0.93, 1.0),
        eval_row("table2", 7, "robot", "", 0.63, 1.0, 0.21, 1.0)])
    traces = str(tmp_path / "traces")
    write(os.path.join(traces, "index.csv"), [
        "file,pattern,mu_s,sigma_s,theta,prior_mean,prior_std,window,process_noise,seed,stable_from",
        "a.csv,1,llll,hhhh,0.75,0.50,0.05,5,1e-06,1,8"])
    rows = ["frame,modality1,simulated,truth,fused,fused_q,average,max,robot"]
    for t in range(12):  # stable from frame 8: modality 1 at 0.90 / 0.92, the simulated at 0.1 / 0.3
        m1 = "" if t < 4 else "%.2f" % (0.9 if t % 2 else 0.92)
        rows.append("%d,%s,%.1f,%d,0.8,0.8,0.5,0.9,0.6" % (t, m1, 0.1 if t % 2 else 0.3, 1 if t >= 8 else 0))
    write(os.path.join(traces, "a.csv"), rows)
    md = write(str(tmp_path / "m.md"), [
        "<!-- begin configuration -->", "| Setting | Value |", "|---|---|",
        "| Stable part of modality 1 (ground truth) | frames >= 8 |", "<!-- end configuration -->",
        "<!-- begin robot_configuration -->", "| Setting | Value |", "|---|---|",
        "| Robot mode on the thesis' protocol | process noise rate 2 per s, variance floor 0.005; |",
        "| Frames | 15 per second |", "<!-- end robot_configuration -->"])

    class Report(pr.RobotProse):
        config_value = staticmethod(lambda md_, setting, pattern: "8")

    r = Report()
    r.a = dict(main_md=md, main_traces=traces)
    r.q_eval = "1e-06"
    r.epsilon = "1e-06"
    r.main_label = "synthetic"
    r.main_grid, r.main_t2 = pc.load_eval(csv)
    return r


def test_protocol_fragments(tmp_path):
    r = protocol_report(tmp_path)
    rows = r._robot_rows()
    assert [row[0] for row in rows] == [7]
    overview = r.protocol_overview(rows)
    assert overview.startswith("**Overall.** Over the 1 configurations of the grid (synthetic) the robot mode's mean "
                               "Acc / Prec / Rec / Spec are 0.63 / 1.00 / 0.21 / 1.00; the thesis mode's 0.90 / 1.00 / "
                               "0.78 / 1.00 with q = 0 and 0.97 / 1.00 / 0.93 / 1.00 with q = 1e-6;")
    assert overview.endswith("more than 0.05 above the thesis mode's (q = 0) in none and more than 0.05 below it in "
                             "row 7.")
    floor = r.protocol_floor(rows)
    assert floor.startswith("**Worse where modality 1 alone is reliable: the variance floor.** In row 7 the robot "
                            "mode's recall is 0.21 against the thesis mode's 0.78 (q = 0); 4 of its 4 false negatives "
                            "there (first seed) are in modality 1's stable part.")
    assert "sample variance 0.0001 in the first seed" in floor       # 0.90 / 0.92 alternating
    assert "so it weighs at most 1 / 0.005 = 200" in floor
    assert "in row 7 its estimate has a mean of 0.60 over the stable part (thesis mode 0.80)" in floor
    assert r.protocol_not_detected(rows) is None
    assert r.protocol_verdict().startswith("**In short:** on the thesis' own protocol the robot mode's grid accuracy "
                                           "(0.63) is below the thesis mode's with q = 0 (0.90)")


def test_summary_bullet_names_the_reasons_the_data_show(tmp_path):
    r = protocol_report(tmp_path)
    s = r.robot_summary()
    assert s.startswith("- **The robot mode on the thesis' own protocol** (synthetic, grid means): accuracy 0.63 "
                        "against 0.90 for the thesis mode (q = 0), 0.97 with process noise q = 1e-6, 0.54 for the "
                        "average and 0.94 for max")
    assert s.endswith(": its variance floor costs it recall where one steady modality has to outvote the other).")
