"""The robot-mode fragments of docs/evaluation.md (a mixin of scripts/report_prose.py's Report): the
robot mode (docs/method.md section 8) beside the thesis mode on the thesis' own protocol (section 7),
and every method on the robot scenario suite. Every number is computed from the run's outputs:
evaluate's CSVs and Markdown, the first-seed traces and the scenario suite's verdicts and steps."""
import csv
import math
import os
import re

from prose_common import (METRICS, f2, first_seed_trace, fq, grid_mean, join_and, md_rows, md_section,
                          rows_list)

SCENARIO_VARIANTS = ("default noise", "harsher noise")
TIME_FIELDS = ("onset", "gone_clear", "blind_not_clear", "return_clear")
DELTA = 0.05  # a row counts as better / worse by more than this (mean over the seeds)


# ---------------------------------------------------------------- inputs and pure analyses

def load_scenarios(path):
    """{variant: {method: [row]}} of evaluate --scenario-csv; numbers as floats (inf for never)."""
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            row = dict(r)
            for k, v in r.items():
                if k not in ("variant", "method", "missed"):
                    row[k] = float(v)
            out.setdefault(r["variant"], {}).setdefault(r["method"], []).append(row)
    return out


def time_stats(rows, field):
    """(mean, max) over the seeds where it happened, and how many never did; (None, None, n) if none."""
    finite = [r[field] for r in rows if math.isfinite(r[field])]
    never = len(rows) - len(finite)
    if not finite:
        return None, None, never
    return sum(finite) / len(finite), max(finite), never


def mean_of(rows, field):
    return sum(r[field] for r in rows) / len(rows)


def seconds(stats):
    """'0.16 s (at most 0.40 s)', 'never', '... ; never in 2 seeds'."""
    mean, worst, never = stats
    if mean is None:
        return "never"
    s = "%s s (at most %s s)" % (f2(mean), f2(worst))
    return s + ("; never in %d seeds" % never if never else "")


def timed(stats, happened, never):
    """`happened` with the time filled in ('CLEAR %s after ...'), or `never` when it never happened; a note
    when it did not happen in every seed."""
    if stats[0] is None:
        return never
    return happened % seconds(stats)


def num(v):
    """0.005, 2, 15 (%g)."""
    return "%g" % v


def met(rows):
    return sum(1 for r in rows if r["meets_targets"] == 1)


def config_number(md, setting, pattern):
    """A number from a row of evaluate's robot_configuration section (None if absent)."""
    for r in md_rows(md_section(md, "robot_configuration")):
        if r[0] == setting:
            m = re.search(pattern, r[1])
            if m:
                return float(m.group(1))
    return None


def frame_errors(trace, theta, key, stable_from):
    """The false negatives and false positives of one method in a first-seed trace, by where they fall:
    {"fn": {...}, "fp": {...}} with counts at frames where modality 1 is missing ("missing"), detected
    before its stable part ("unstable") and in its stable part ("stable")."""
    out = {"fn": {"missing": 0, "unstable": 0, "stable": 0}, "fp": {"missing": 0, "unstable": 0, "stable": 0}}
    for t, x in enumerate(trace):
        value = float(x[key]) if x[key] != "" else math.nan
        decided = value >= theta
        if x["truth"] == "1" and not decided:
            kind = "fn"
        elif x["truth"] == "0" and decided:
            kind = "fp"
        else:
            continue
        where = "missing" if x["modality1"] == "" else "stable" if t >= stable_from else "unstable"
        out[kind][where] += 1
    return out


def sample_variance(values):
    values = [v for v in values if not math.isnan(v)]
    if len(values) < 2:
        return math.nan
    m = sum(values) / len(values)
    return sum((v - m) ** 2 for v in values) / (len(values) - 1)


def dominant(counts):
    """The category with most frames, or None when there are none."""
    total = sum(counts.values())
    return max(counts, key=counts.get) if total else None


# ---------------------------------------------------------------- the fragments

class RobotProse:
    # -- inputs
    def _scenarios(self):
        if not hasattr(self, "_scen"):
            path = self.a.get("scenario_csv")
            self._scen = load_scenarios(path) if path and os.path.exists(path) else None
        return self._scen

    def _robot_rows(self):
        """[(row, thesis q = 0, thesis q, robot)] of the Table 2 rows of the main run."""
        return [(n, v["fused:0"], v["fused:" + self.q_eval], v["robot"]) for n, v in sorted(self.main_t2.items())
                if "robot" in v]

    def _trace_errors(self, r):
        """frame_errors of the robot mode and the thesis mode (q = 0) in a row's first-seed trace."""
        traces = self.a.get("main_traces")
        tr = first_seed_trace(traces, r) if traces else None
        if tr is None or "robot" not in tr[0]:
            return None
        stable = int(self.config_value(self.a["main_md"], "Stable part of modality 1 (ground truth)",
                                       r"frames >= (\d+)") or 300)
        theta = float(r["theta"])
        return dict(robot=frame_errors(tr, theta, "robot", stable), thesis=frame_errors(tr, theta, "fused", stable),
                    trace=tr, stable=stable)

    # -- the summary bullet and the recommendation
    def robot_summary(self):
        g = self.main_grid
        if not any("robot" in c for c in g.values()):
            return None
        acc = {k: grid_mean(g, k, "acc") for k in ("fused:0", "fused:" + self.q_eval, "robot", "average", "max")}
        rows = self._robot_rows()
        why = [text for paragraph, text in (
            (self.protocol_floor(rows), "its variance floor costs it recall where one steady modality has to outvote "
                                        "the other"),
            (self.protocol_reactive(rows), "its short memory costs it specificity where both modalities are noisy"),
            (self.protocol_not_detected(rows), "\"not detected\" as evidence gains it specificity")) if paragraph]
        s = ("- **The robot mode on the thesis' own protocol** (%s, grid means): accuracy %s against %s for the "
             "thesis mode (q = 0), %s with process noise q = %s, %s for the average and %s for max (section \"The "
             "robot mode beside the thesis mode\"%s)." % (
                 self.main_label, f2(acc["robot"]), f2(acc["fused:0"]), f2(acc["fused:" + self.q_eval]),
                 fq(self.q_eval), f2(acc["average"]), f2(acc["max"]), ": " + "; ".join(why) if why else ""))
        sc = self._scenarios()
        if sc:
            parts = []
            for variant in SCENARIO_VARIANTS:
                if variant in sc:
                    rows = sc[variant]
                    parts.append("%s: robot mode %d of %d, %s" % (
                        variant, met(rows["robot"]), len(rows["robot"]),
                        join_and("%s %d" % (self.method_label(m), met(rows[m])) for m in rows if m != "robot")))
            s += (" Seeds of the robot scenario suite in which a method meets every target of the robot-mode issue: "
                  "%s." % "; ".join(parts))
        return s

    def robot_recommendation_short(self):
        sc = self._scenarios()
        if not sc or "default noise" not in sc:
            return " (the package's default)"
        rows = sc["default noise"]["robot"]
        return (" (the package's default; it meets every target of the scenario suite in %d of %d seeds)"
                % (met(rows), len(rows)))

    def robot_recommendation(self):
        sc = self._scenarios()
        if not sc:
            return None
        rows = sc["default noise"]["robot"]
        return ("- **mode robot** (the package's default, with its default parameters): the only method here that "
                "meets every target of the robot scenario suite (%d of %d seeds with the default noise); the thesis "
                "mode cannot say CLEAR with nobody in view and latches after a person leaves. The bullets below tune "
                "the thesis mode, for a reproduction or a replay of the thesis' setting." % (met(rows), len(rows)))

    def method_label(self, key):
        return {"robot": "robot mode", "thesis": "thesis mode (q = 0)", "thesis_q": "thesis mode (q = %s)" %
                fq(self.q_eval), "thesis_fix": "thesis mode tuned by hand", "average": "average",
                "max": "max"}.get(key, key)

    # -- the thesis' protocol
    def robot_protocol(self):
        rows = self._robot_rows()
        if not rows:
            return "(The robot mode was not evaluated in this run.)"
        parts = [self.protocol_overview(rows), self.protocol_floor(rows), self.protocol_not_detected(rows),
                 self.protocol_reactive(rows), self.protocol_lag(rows), self.protocol_verdict()]
        return "\n".join("%d. %s" % (i + 1, p) for i, p in enumerate(p for p in parts if p))

    def _rows_where(self, rows, metric, sign):
        """Table 2 rows where the robot mode's metric is higher (sign +1) or lower (-1) than the thesis
        mode's (q = 0) by more than DELTA."""
        k = metric + "_mean"
        return [r for r in rows if sign * (float(r[3][k]) - float(r[1][k])) > DELTA]

    def protocol_overview(self, rows):
        g = self.main_grid
        qk = "fused:" + self.q_eval
        mean = {m: [grid_mean(g, m, k) for k in METRICS] for m in ("robot", "fused:0", qk, "average", "max")}

        def count(other):
            higher = sum(1 for c in g.values() if float(c["robot"]["acc_mean"]) > float(c[other]["acc_mean"]) + 0.005)
            lower = sum(1 for c in g.values() if float(c["robot"]["acc_mean"]) < float(c[other]["acc_mean"]) - 0.005)
            return higher, lower

        h0, l0 = count("fused:0")
        hq, lq = count(qk)
        better = [r[0] for r in self._rows_where(rows, "acc", +1)]
        worse = [r[0] for r in self._rows_where(rows, "acc", -1)]
        return ("**Overall.** Over the %d configurations of the grid (%s) the robot mode's mean Acc / Prec / Rec / "
                "Spec are %s; the thesis mode's %s with q = 0 and %s with q = %s; the average's %s, max's %s. Its "
                "accuracy is higher than the thesis mode's (q = 0) in %d configurations and lower in %d (the rest "
                "within 0.005); against the thesis mode with q = %s: higher in %d, lower in %d. In Table 2's readable "
                "rows its accuracy is more than %s above the thesis mode's (q = 0) in %s and more than %s below it in "
                "%s." % (
                    len(g), self.main_label, " / ".join(f2(v) for v in mean["robot"]),
                    " / ".join(f2(v) for v in mean["fused:0"]), " / ".join(f2(v) for v in mean[qk]), fq(self.q_eval),
                    " / ".join(f2(v) for v in mean["average"]), " / ".join(f2(v) for v in mean["max"]), h0, l0,
                    fq(self.q_eval), hq, lq, DELTA, rows_list(better), DELTA, rows_list(worse)))

    def protocol_floor(self, rows):
        floor = config_number(self.a["main_md"], "Robot mode on the thesis' protocol", r"variance floor ([0-9.e+-]+)")
        candidates = []
        for r in self._rows_where(rows, "rec", -1):
            e = self._trace_errors(r[3])
            if e and dominant(e["robot"]["fn"]) == "stable":
                candidates.append((r, e))
        if not candidates or floor is None:
            return None
        r, e = candidates[0]
        stable = e["stable"]
        tr = e["trace"][stable:]
        v1 = sample_variance([float(x["modality1"]) if x["modality1"] else math.nan for x in tr])
        vs = sample_variance([float(x["simulated"]) for x in tr])
        ms = sum(float(x["simulated"]) for x in tr) / len(tr)
        mr = sum(float(x["robot"]) for x in tr) / len(tr)
        mt = sum(float(x["fused"]) for x in tr) / len(tr)
        eps = float(self.epsilon or 1e-6)
        fn_stable = sum(c[1]["robot"]["fn"]["stable"] for c in candidates)
        fn_all = sum(sum(c[1]["robot"]["fn"].values()) for c in candidates)
        return ("**Worse where modality 1 alone is reliable: the variance floor.** In %s the robot mode's recall is "
                "%s against the thesis mode's %s (q = 0); %d of its %d false negatives there (first seed) are in "
                "modality 1's stable part. Modality 1's stable scores vary little (sample variance %.4f in the first "
                "seed), far below the robot mode's variance floor of %s, so it weighs at most 1 / %s = %.0f, where "
                "the thesis mode gives it 1 / (%.4f + epsilon) = %.0f; next to the simulated modality (mean %s, "
                "variance %.4f there) the robot mode averages the two: in row %d its estimate has a mean of %s over the "
                "stable part (thesis mode %s) against theta = %s. The floor is what keeps a scorer that repeats one "
                "value from locking the estimate (docs/method.md section 8); on this protocol it costs recall "
                "wherever one steady modality has to outvote another." % (
                    rows_list(c[0][0] for c in candidates),
                    join_and(f2(float(c[0][3]["rec_mean"])) for c in candidates),
                    join_and(f2(float(c[0][1]["rec_mean"])) for c in candidates), fn_stable, fn_all, v1, num(floor),
                    num(floor), 1.0 / floor, v1, 1.0 / (v1 + eps), f2(ms), vs, r[0], f2(mr), f2(mt), r[3]["theta"]))

    def protocol_not_detected(self, rows):
        better = []
        for r in self._rows_where(rows, "spec", +1):
            e = self._trace_errors(r[3])
            if e and dominant(e["thesis"]["fp"]) == "missing":
                better.append((r, e))
        fn_missing, fn_total = 0, 0
        for r in rows:
            e = self._trace_errors(r[3])
            if e:
                fn_missing += e["robot"]["fn"]["missing"]
                fn_total += sum(e["robot"]["fn"].values())
        if not better:
            return None
        fp_missing = sum(b[1]["thesis"]["fp"]["missing"] for b in better)
        fp_all = sum(sum(b[1]["thesis"]["fp"].values()) for b in better)
        robot_fp = sum(sum(b[1]["robot"]["fp"].values()) for b in better)
        return ("**Better where modality 1 sees nobody: \"not detected\" is evidence.** In %s the thesis mode's "
                "false positives are frames where modality 1 reported nothing and the simulated modality alone, high "
                "but not reliable (negative in the ground truth), decides: %d of its %d false positives there (first "
                "seed); the robot mode fuses modality 1's \"not detected\" as a score of 0 and has %d. Its "
                "specificity is %s against %s. The same rule costs recall where the ground truth counts one reliable "
                "modality as enough while modality 1 still reports nobody: over the readable rows %d of the robot "
                "mode's %d false negatives (first seed) are at such frames." % (
                    rows_list(b[0][0] for b in better), fp_missing, fp_all, robot_fp,
                    join_and(f2(float(b[0][3]["spec_mean"])) for b in better),
                    join_and(f2(float(b[0][1]["spec_mean"])) for b in better), fn_missing, fn_total))

    def protocol_reactive(self, rows):
        rate = config_number(self.a["main_md"], "Robot mode on the thesis' protocol", r"process noise rate ([0-9.e+-]+)")
        floor = config_number(self.a["main_md"], "Robot mode on the thesis' protocol", r"variance floor ([0-9.e+-]+)")
        fps = config_number(self.a["main_md"], "Frames", r"^([0-9.]+) per second")
        worse = []
        for r in self._rows_where(rows, "spec", -1):
            e = self._trace_errors(r[3])
            if e and dominant(e["robot"]["fp"]) == "unstable":
                worse.append((r, e))
        if not worse or rate is None or floor is None or not fps:
            return None
        grow = rate / fps
        fp_unstable = sum(w[1]["robot"]["fp"]["unstable"] for w in worse)
        fp_all = sum(sum(w[1]["robot"]["fp"].values()) for w in worse)
        return ("**Worse where both modalities are noisy: it follows the newest scores.** In %s the robot mode's "
                "specificity is %s against the thesis mode's %s; %d of its %d false positives there (first seed) are "
                "frames where modality 1 is detected but not yet stable. Its estimate's variance grows by %s per s x "
                "1 / %s s = %.3f per frame, %.0f times the floor, so each score moves it by most of its distance "
                "(a gain of at least %.2f for a score with the floor's variance): it is a short-memory weighted "
                "average of the newest scores, and two noisy modalities that are high at the same time make it high. "
                "The thesis mode's prior accumulates every window and does not follow them." % (
                    rows_list(w[0][0] for w in worse), join_and(f2(float(w[0][3]["spec_mean"])) for w in worse),
                    join_and(f2(float(w[0][1]["spec_mean"])) for w in worse), fp_unstable, fp_all, num(rate),
                    num(fps), grow, grow / floor, grow / (grow + floor)))

    def protocol_lag(self, rows):
        up = self._rows_where(rows, "rec", +1)
        if not up:
            return None
        return ("**Better where the thesis mode lags.** In %s the robot mode's recall is %s against %s for the thesis "
                "mode with q = 0, whose cumulative prior needs many frames to follow modality 1 into its stable part "
                "(docs/method.md section 3); with process noise q = %s the thesis mode gets %s." % (
                    rows_list(r[0] for r in up), join_and(f2(float(r[3]["rec_mean"])) for r in up),
                    join_and(f2(float(r[1]["rec_mean"])) for r in up), fq(self.q_eval),
                    join_and(f2(float(r[2]["rec_mean"])) for r in up)))

    def protocol_verdict(self):
        g = self.main_grid
        qk = "fused:" + self.q_eval
        r, t0, tq = (grid_mean(g, k, "acc") for k in ("robot", "fused:0", qk))

        def cmp(a, b):
            return "above" if a > b + 0.005 else "below" if a < b - 0.005 else "level with"

        return ("**In short:** on the thesis' own protocol the robot mode's grid accuracy (%s) is %s the thesis "
                "mode's with q = 0 (%s) and %s the thesis mode's with process noise q = %s (%s). The protocol rewards "
                "a long memory and one steady modality outvoting the other, which the robot mode gives up on purpose; "
                "what it is for is the robot scenario suite below." % (
                    f2(r), cmp(r, t0), f2(t0), cmp(r, tq), fq(self.q_eval), f2(tq)))

    # -- the scenario suite
    def _noisy_phase_brake(self):
        """{method: BRAKE share} in the 'noisy camera, steady cloud' phase of the first seed's steps."""
        traces = self.a.get("main_traces")
        path = os.path.join(traces, "scenario_steps.csv") if traces else None
        if not path or not os.path.exists(path):
            return {}
        with open(path) as f:
            steps = [r for r in csv.DictReader(f) if r["phase"].startswith("noisy")]
        keys = [k[:-6] for k in (steps[0].keys() if steps else []) if k.endswith("_level")]
        return {k: sum(1 for r in steps if r[k + "_level"] == "brake") / len(steps) for k in keys}

    def robot_scenarios(self):
        sc = self._scenarios()
        if not sc:
            return "(The scenario suite was not run.)"
        parts = [self.scenario_robot(sc), self.scenario_thesis(sc), self.scenario_hand_fix(sc),
                 self.scenario_baselines(sc)]
        return "\n".join("- " + p for p in parts if p)

    def scenario_robot(self, sc):
        d = sc["default noise"]["robot"]
        misses = []
        for variant in SCENARIO_VARIANTS:
            for r in sc.get(variant, {}).get("robot", []):
                if r["meets_targets"] != 1:
                    misses.append("%s, seed %d: %s" % (variant, r["seed"], r["missed"]))
        counts = join_and("%d of %d seeds with the %s" % (met(sc[v]["robot"]), len(sc[v]["robot"]), v)
                          for v in SCENARIO_VARIANTS if v in sc)
        s = ("**The robot mode meets every target in %s**%s. With the default noise: %s, %s, %s, %s, false BRAKE in "
             "a share of %s of the steps under the camera's false alarms (worst seed %s), and the steady cloud "
             "outweighs the noisy camera in a share of %s of the steps." % (
                 counts, " (missed: %s)" % "; ".join(misses) if misses else "",
                 timed(time_stats(d, "onset"), "first BRAKE %s after the person appears", "never BRAKE with a person"),
                 timed(time_stats(d, "gone_clear"), "CLEAR for good %s after the person leaves",
                       "never CLEAR again after the person leaves"),
                 timed(time_stats(d, "blind_not_clear"), "not CLEAR %s after the sensors die (the timeout)",
                       "CLEAR while every sensor is silent"),
                 timed(time_stats(d, "return_clear"), "CLEAR again %s after they return",
                       "never CLEAR after they return"),
                 f2(mean_of(d, "false_brake_share")), f2(max(r["false_brake_share"] for r in d)),
                 f2(mean_of(d, "steady_weight_share"))))
        s += (" Where it is weaker: with a person in view it is at BRAKE in a share of %s of the steps after the first "
              "second (worst seed %s; max: %s), because the estimate follows each newest score: a miss (a score of "
              "0) or a low score pulls it under the brake threshold for a frame." % (
                  f2(mean_of(d, "person_brake_share")), f2(min(r["person_brake_share"] for r in d)),
                  f2(mean_of(sc["default noise"]["max"], "person_brake_share"))))
        noisy = self._noisy_phase_brake()
        if "robot" in noisy:
            s += (" In the noisy-camera phase (a person in view, the cloud steady at its score) the cloud weighs more "
                  "at every step, yet the estimate follows each newest camera score: in the first seed (Fig. 10) it "
                  "is at BRAKE in %s of that phase's steps (max %s, the thesis mode tuned by hand %s)." % (
                      f2(noisy["robot"]), f2(noisy.get("max", math.nan)), f2(noisy.get("thesis_fix", math.nan))))
        return s

    def scenario_thesis(self, sc):
        d = sc["default noise"]
        t, tq = d["thesis"], d["thesis_q"]
        counts = ("misses a target in every one of the %d seeds" % len(t) if met(t) == 0 and met(tq) == 0 else
                  "meets every target in %d and %d of %d seeds" % (met(t), met(tq), len(t)))
        s = ("**The thesis mode (q = 0 and q = %s per step) %s.** With nobody in view its CLEAR "
             "share is %s" % (fq(self.q_eval), counts, f2(mean_of(t, "nobody_clear_share"))))
        if mean_of(t, "nobody_clear_share") == 0:
            s += " (every scorer says \"not detected\" = missing, so I(T) is the prior's mean, SLOW)"
        s += "; " + timed(time_stats(t, "gone_clear"), "after the person leaves it is CLEAR for good %s later",
                          "after the person leaves it is never CLEAR again")
        if time_stats(t, "gone_clear")[0] is None:
            s += " (with every modality missing I(T) keeps the prior, latched at the person's score)"
        s += ("; under the camera's false alarms it brakes in a share of %s of the steps; the steady cloud outweighs "
              "the noisy camera in a share of %s of the steps" % (f2(mean_of(t, "false_brake_share")),
                                                                   f2(mean_of(t, "steady_weight_share"))))
        if mean_of(t, "steady_weight_share") < 1:
            s += " (between its frames a modality is missing and has weight 0)"
        return s + (". Its first BRAKE: %s after the person appears; with q = %s: %s." % (
            seconds(time_stats(t, "onset")), fq(self.q_eval), seconds(time_stats(tq, "onset"))))

    def scenario_hand_fix(self, sc):
        f = sc["default noise"].get("thesis_fix")
        if not f:
            return None
        return ("**The thesis mode tuned by hand** (not detected = 0, q = 1e-4 per step, as tried in the robot-mode "
                "issue) has a CLEAR share of %s with nobody in view and is %s, but its first BRAKE comes %s after the "
                "person appears (target 0.5 s), and %s; it meets every target in %d of %d seeds." % (
                    f2(mean_of(f, "nobody_clear_share")),
                    timed(time_stats(f, "gone_clear"), "CLEAR for good %s after the person leaves",
                          "never CLEAR again after the person leaves"),
                    seconds(time_stats(f, "onset")),
                    timed(time_stats(f, "blind_not_clear"), "it is not CLEAR %s after every sensor dies",
                          "it stays CLEAR when every sensor dies (with every modality missing I(T) keeps the prior)"),
                    met(f), len(f)))

    def scenario_baselines(self, sc):
        d = sc["default noise"]
        a, m = d["average"], d["max"]
        return ("**The baselines** (the fresh modalities' newest scores, not detected = 0): first BRAKE %s (average) "
                "and %s (max) after the person appears, CLEAR for good %s and %s after the person leaves; with every "
                "sensor silent they have no value, which the graded levels read as CLEAR: %s; max brakes on the "
                "camera's false alarms in a share of %s of the steps (worst seed %s, target < 0.1), the average in "
                "%s; they have no reliability weights." % (
                    seconds(time_stats(a, "onset")), seconds(time_stats(m, "onset")),
                    seconds(time_stats(a, "gone_clear")), seconds(time_stats(m, "gone_clear")),
                    timed(time_stats(a, "blind_not_clear"), "not CLEAR %s after every sensor dies",
                          "they stay CLEAR when every sensor dies"),
                    f2(mean_of(m, "false_brake_share")), f2(max(r["false_brake_share"] for r in m)),
                    f2(mean_of(a, "false_brake_share"))))


if __name__ == "__main__":
    print(__doc__.strip() + "\n\n(a module of scripts/report_prose.py, not a command)")
