#!/usr/bin/python3
"""The prose of docs/evaluation.md that depends on the data: every number in it is computed here from
the run's outputs (evaluate's CSVs and Markdown, the real trace, its first-seed traces, the labelling
variants, score_video --help), so the text stays true when the data change.

Usage: /usr/bin/python3 scripts/report_prose.py choose-q MAIN_CSV
           prints the recommended process noise q (see recommend_q)
       /usr/bin/python3 scripts/report_prose.py fragments [--name value ...]
           prints Markdown fragments between <!-- begin NAME --> and <!-- end NAME --> lines:
           summary, real_intro, real_observed, real_stable, real_window, real_shows, robot_protocol,
           robot_scenarios, recommendation.
           Options (paths unless said otherwise): --main-md --main-csv --real-md --real-csv --trace
           --stable (first stable frame) --stable-ok (0/1) --traces (first-seed traces of the real run)
           --variants (list of real-trace variants) --sens-dir --stds (space-separated) --eps-runs
           (space-separated EPS=CSV of the main modality) --scorer-help (current score_video --help,
           may be empty) --scorer-recorded (the --help recorded when the trace was scored, may be
           missing) --observations (the by-eye observations, with the checksum they were made on)
           --video --video-version --root (the repository) --synthetic (0/1) --main-label
           --main-traces (first-seed traces of the main run, with the scenario suite's steps)
           --scenario-csv (evaluate --scenario-csv of the main run)
The fragments are methods of Report and its mixins: prose_real.py (the real trace),
prose_robot.py (the robot mode), prose_recommendation.py; the shared helpers are prose_common.py.
"""
import os
import re
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from prose_common import (HEADLINE_ROW, METRICS, claim_counts, claims, consistently_failures, f2, fq,  # noqa: E402
                          four, grid_mean, join_and, load_eval, md_rows, md_section, qs_of, read_trace,
                          recommend_q, thesis4, count_rows, first_seed_trace, wrap, label_stable)
from prose_real import RealTraceProse  # noqa: E402
from prose_recommendation import RecommendationProse  # noqa: E402
from prose_robot import RobotProse  # noqa: E402


# ---------------------------------------------------------------- the fragments

class Report(RealTraceProse, RecommendationProse, RobotProse):
    def __init__(self, a):
        self.a = a
        self.root = a["root"]
        self.main_grid, self.main_t2 = load_eval(a["main_csv"])
        self.real_grid, self.real_t2 = load_eval(a["real_csv"])
        self.synthetic = a.get("synthetic", "1") == "1"
        self.main_label = a.get("main_label", "synthetic")
        self.q = recommend_q(self.main_grid)
        self.qk = "fused:" + self.q
        # evaluate's own --process-noise (the 'Ours (q)' columns of the tables)
        self.q_eval = next(k for k in self.real_t2[HEADLINE_ROW] if k.startswith("fused:") and k != "fused:0")[6:]
        self.stable = int(a["stable"])
        self.stable_ok = a.get("stable_ok", "1") == "1"
        self.first_trace_row = self.real_t2[HEADLINE_ROW]["fused:0"]
        self.frames = len(first_seed_trace(a["traces"], self.first_trace_row))
        self.trace_rows = count_rows(a["trace"])
        self.detected, self.score, self.boxes = read_trace(a["trace"], self.frames)
        self.tracks = label_stable.tracks(self.detected, self.score, self.boxes)
        self.real_claims = claims(a["real_md"])
        self.main_claims = claims(a["main_md"])
        self.variants = self.load_variants(a["variants"])
        self.seeds = int(self.first_trace_row["seeds"])
        self.epsilon = self.config_value(a["real_md"], "Fusion", r"epsilon = ([0-9.e+-]+)")
        self.eps_runs = {}
        for item in a.get("eps_runs", "").split():
            e, path = item.split("=", 1)
            self.eps_runs[e] = load_eval(path)[0]

    # -- helpers
    @staticmethod
    def config_value(md, setting, pattern):
        for r in md_rows(md_section(md, "configuration")):
            if r[0] == setting:
                m = re.search(pattern, r[1])
                if m:
                    return m.group(1)
        return None

    @staticmethod
    def load_variants(path):
        out = []
        with open(path) as f:
            for line in f:
                if not line.strip():
                    continue
                rule, eps, start, p = line.strip().split(",")
                out.append(dict(rule=rule, eps=eps, start=start, data=load_eval(p)[1] if p else None))
        return out

    def claim(self, claims_, prefix):
        return next((c for c in claims_ if c[0].startswith(prefix)), None)

    def cell_desc(self, r):
        return "p = %s, mu_s = %s, sigma_s = %s, theta = %s, W = %s" % (
            r["pattern"], r["mu_s"], r["sigma_s"], r["theta"], r["window"])

    # -- summary
    def summary(self):
        parts = [self.summary_headline(), self.summary_consistently(), self.summary_sensitivity(),
                 self.summary_table_rows(), self.summary_process_noise(), self.real_summary(), self.robot_summary(),
                 self.summary_recommendation()]
        return "\n".join(p for p in parts if p)

    def summary_headline(self):
        t2 = self.main_t2[HEADLINE_ROW]
        mx, av, me = t2["max"], t2["average"], t2["fused:0"]
        dmax = max(abs(float(mx[k + "_mean"]) - float(mx["thesis_" + k])) for k in METRICS)
        dme = max(abs(float(me[k + "_mean"]) - float(me["thesis_" + k])) for k in ("prec", "spec"))
        verdict = "reproduces" if dmax < 0.015 and dme < 0.015 else "does not reproduce"
        how = (", exactly the thesis'" if dmax < 0.005 else ", within %s of the thesis'" % f2(dmax + 0.005)
               if dmax < 0.015 else " where the thesis has")
        spec_claim = self.claim(self.main_claims, "Specificity against max")
        prec_claim = self.claim(self.main_claims, "Precision against average")
        s = ("- **The headline cell %s** (Table 2 row %d: %s): the max baseline gives %s%s %s, the average "
             "%s (thesis %s), and the method (q = 0) has precision %s and specificity %s where the thesis has %s "
             "and %s." % (
                 verdict, HEADLINE_ROW, self.cell_desc(me), four(mx), how, thesis4(mx), four(av), thesis4(av),
                 f2(float(me["prec_mean"])), f2(float(me["spec_mean"])), me["thesis_prec"], me["thesis_spec"]))
        if spec_claim:
            s += " Specificity against max (%s): %s." % (spec_claim[2], spec_claim[4])
        if prec_claim:
            n = int(av["seeds"])
            pm, ps = float(av["prec_mean"]), float(av["prec_std"])
            k = round(pm * n)
            s += " Precision against average (%s): %s" % (prec_claim[2], prec_claim[4])
            if float(av["fp_mean"]) == 0 and 0 < k < n and abs(pm * n - k) < 1e-3:
                s += (": the average baseline has no false positive in any seed, and in %d of the %d seeds it "
                      "detects something in modality 1's stable part (a true positive), so that seed's precision "
                      "is 1 by the thesis' own convention (0 only when nothing is detected); the mean is "
                      "therefore %s ± %s, not %s." % (k, n, f2(pm), f2(ps), av["thesis_prec"] or "-"))
            else:
                s += "."
        return s

    def summary_consistently(self):
        c = self.claim(self.main_claims, "Higher precision and specificity")
        if c:
            b0, n = claim_counts(c[2])
            bq, _ = claim_counts(c[3])
            phrase = {"holds": "holds", "holds mostly": "holds mostly, not consistently"}.get(c[4], c[4])
            s = ("- **\"Higher precision and specificity than both baselines in high-variance conditions\" %s** "
                 "(%s): in %s of the %s evaluated configurations with an h in sigma_s in thesis mode (%s of %s "
                 "with process noise q = %s)." % (phrase, self.main_label, b0, n, bq, n, fq(self.q_eval)))
            fails = consistently_failures(self.main_grid, "fused:0")
            if fails and len(fails) == n - b0:
                by = defaultdict(list)
                for f in fails:
                    by[f[0][3]].append(f)
                theta, lst = max(by.items(), key=lambda kv: len(kv[1]))
                s += " Thesis mode fails mainly at theta = %s (%d of %d failures)" % (theta, len(lst), len(fails))
                if all(f[1] for f in lst) and all(float(f[3]["fp_mean"]) == 0 for f in lst):
                    s += (", always on precision and without a single false positive: its lagging fused score "
                          "never reaches the threshold in some seeds, so nothing is detected and that seed's "
                          "precision is 0 by the convention.")
                else:
                    s += "."
            return s

        return None

    def summary_sensitivity(self):
        if self.synthetic and self.a.get("stds"):
            stds = self.a["stds"].split()
            rec = []
            for sd in stds:
                _, t2s = load_eval(os.path.join(self.a["sens_dir"], "sens_%s.csv" % sd))
                rec.append(sum(float(v["fused:0"]["rec_mean"]) for v in t2s.values()) / len(t2s))
            th = [float(v["fused:0"]["thesis_rec"]) for v in self.main_t2.values() if v["fused:0"]["thesis_rec"]]
            tm = sum(th) / len(th)
            closest = min(range(len(stds)), key=lambda i: abs(rec[i] - tm))
            mono = all(rec[i] >= rec[i + 1] for i in range(len(rec) - 1))
            return (
                "- **The thesis-mode recall depends on what the thesis could not give us**: the lag of the "
                "cumulative prior after modality 1 becomes stable (docs/method.md section 3) is set by modality 1's "
                "spread in its stable part (see the sensitivity table). Over the Table 2 rows the method's mean "
                "recall in thesis mode is %s for a stable-part std of %s%s; the thesis' mean is %s (range "
                "%s-%s), closest to std %s." % (
                    join_and(f2(r) for r in rec), join_and(stds), " (falling as the std grows)" if mono else "",
                    f2(tm), f2(min(th)), f2(max(th)), stds[closest]))

        return None

    def summary_table_rows(self):
        nomatrix = [r[0] for r in md_rows(md_section(self.a["main_md"], "thesis_reading"))
                    if any(c == "no matrix" for c in r[-3:])]
        return (
            "- **Several rows of the thesis' Table 2 cannot come from the specification's experiment**: in rows "
            "with a medium-mean phase (rows 1, 2, 13, 15, 16) the baselines' numbers are incompatible with "
            "N(mu_m, sigma) scores (see \"Where the reproduction differs\"), and %d rows (%s) have no confusion "
            "matrix at all that gives their four printed metrics (reading table below)." % (
                len(nomatrix), ", ".join(nomatrix)))

    def summary_process_noise(self):
        g = self.main_grid
        m0 = {k: grid_mean(g, "fused:0", k) for k in METRICS}
        mq = {k: grid_mean(g, self.qk, k) for k in METRICS}
        avg, mxa = grid_mean(g, "average", "acc"), grid_mean(g, "max", "acc")
        better = mq["acc"] > max(avg, mxa)
        s = ("- **Process noise** q = %s per step (%s): over the grid, recall %s -> %s, specificity %s -> %s, "
             "precision %s -> %s, accuracy %s -> %s, %s both baselines' accuracy (average %s, max %s)." % (
                 fq(self.q), self.main_label, f2(m0["rec"]), f2(mq["rec"]), f2(m0["spec"]), f2(mq["spec"]),
                 f2(m0["prec"]), f2(mq["prec"]), f2(m0["acc"]), f2(mq["acc"]),
                 "above" if better else "not above", f2(avg), f2(mxa)))
        qp = self.prior_irrelevant_from(g)
        if qp:
            s += (" From q = %s on the initial prior no longer matters (the three priors' grid means differ by at "
                  "most %s in any metric)." % (fq(qp[0]), "%.3f" % qp[1]))
        return s

    def summary_recommendation(self):
        rec = self.recommendation_values()
        return ("- **Recommendation for a robot** (details at the end): the robot mode%s; in thesis mode q = %s per "
                "fusion step at the camera's frame rate, theta = %s, W = %s, prior (%s, %s), epsilon %s." % (
                    self.robot_recommendation_short(), fq(rec["q"]), rec["theta"], rec["window"], rec["prior"][0],
                    rec["prior"][1], fq(rec["epsilon"])))

    def prior_spread(self, grid, qkey):
        by = defaultdict(lambda: defaultdict(list))
        for key, c in grid.items():
            for k in METRICS:
                by[(key[4], key[5])][k].append(float(c[qkey][k + "_mean"]))
        means = {p: {k: sum(v) / len(v) for k, v in d.items()} for p, d in by.items()}
        return max(max(m[k] for m in means.values()) - min(m[k] for m in means.values()) for k in METRICS), means

    def prior_irrelevant_from(self, grid, limit=0.005):
        for q in qs_of(grid):
            if float(q) > 0 and all(self.prior_spread(grid, "fused:" + q2)[0] <= limit
                                    for q2 in qs_of(grid) if float(q2) >= float(q)):
                return q, self.prior_spread(grid, "fused:" + q)[0]
        return None


def main():
    args = sys.argv[1:]
    if len(args) == 2 and args[0] == "choose-q":
        print(recommend_q(load_eval(args[1])[0]))
        return 0
    if not args or args[0] != "fragments":
        sys.stderr.write(__doc__)
        return 2
    a = {}
    it = iter(args[1:])
    for k in it:
        if not k.startswith("--"):
            sys.stderr.write(__doc__)
            return 2
        a[k[2:].replace("-", "_")] = next(it)
    r = Report(a)
    for name in ("real_intro", "real_observed", "real_stable", "real_window", "real_shows", "robot_protocol",
                 "robot_scenarios", "summary", "recommendation"):
        print("<!-- begin %s -->" % name)
        print(wrap(getattr(r, name)()))
        print("<!-- end %s -->" % name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
