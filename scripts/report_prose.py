#!/usr/bin/python3
"""The prose of docs/evaluation.md that depends on the data: every number in it is computed here from
the run's outputs (evaluate's CSVs and Markdown, the real trace, its first-seed traces, the labelling
variants, score_video --help), so the text stays true when the data change.

Usage: /usr/bin/python3 scripts/report_prose.py choose-q MAIN_CSV
           prints the recommended process noise q (see recommend_q)
       /usr/bin/python3 scripts/report_prose.py fragments [--name value ...]
           prints Markdown fragments between <!-- begin NAME --> and <!-- end NAME --> lines:
           summary, real_intro, real_observed, real_stable, real_window, real_shows, recommendation.
           Options (paths unless said otherwise): --main-md --main-csv --real-md --real-csv --trace
           --stable (first stable frame) --stable-ok (0/1) --traces (first-seed traces of the real run)
           --variants (list of real-trace variants) --sens-dir --stds (space-separated) --eps-runs
           (space-separated EPS=CSV of the main modality) --scorer-help (current score_video --help,
           may be empty) --scorer-recorded (the --help recorded when the trace was scored, may be
           missing) --observations (the by-eye observations, with the checksum they were made on)
           --video --video-version --root (the repository) --synthetic (0/1) --main-label
"""
import csv
import hashlib
import math
import os
import re
import struct
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import label_stable  # noqa: E402

METRICS = ["acc", "prec", "rec", "spec"]
NAMES = {"acc": "accuracy", "prec": "precision", "rec": "recall", "spec": "specificity"}
HEADLINE_ROW = 7          # the thesis' headline example: Table 2 row 7
TIE = 0.005               # evaluate's tie for "higher precision and specificity"


# ---------------------------------------------------------------- formatting

def f2(v):
    return "%.2f" % v


def fq(q):
    """'1e-06' -> '1e-6', '0.0001' -> '1e-4', '0' -> '0'."""
    v = float(q)
    if v == 0:
        return "0"
    e = int(math.floor(math.log10(v) + 1e-9))
    m = v / 10 ** e
    return ("%ge%d" % (m, e)) if abs(m - 1) > 1e-9 else "1e%d" % e


def four(r):
    return " / ".join(f2(float(r[k + "_mean"])) for k in METRICS)


def thesis4(r):
    return " / ".join(r["thesis_" + k] or "-" for k in METRICS)


def rows_list(rows):
    rows = list(rows)
    if not rows:
        return "none"
    if len(rows) == 1:
        return "row %s" % rows[0]
    return "rows " + ", ".join(str(r) for r in rows[:-1]) + " and " + str(rows[-1])


def join_and(items):
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def span(lo, hi):
    """'0.86-0.88', or '0.90' when both round alike."""
    return f2(lo) if f2(lo) == f2(hi) else "%s-%s" % (f2(lo), f2(hi))


def frames_range(a, b):
    return "frame %d" % a if a == b else "frames %d-%d" % (a, b)


def change(a, b, what="", eps=0.005):
    """'rises from a to b' / 'falls from a to b' / 'stays at a'."""
    if abs(a - b) < eps:
        return "stays at %s%s" % (f2(a), what)
    return "%s from %s to %s%s" % ("rises" if b > a else "falls", f2(a), f2(b), what)


# ---------------------------------------------------------------- inputs

def load_eval(path):
    """(grid, table2): grid {config: {method: row}}, table2 {row: {method: row}}; method 'fused:Q',
    'average', 'max'."""
    grid, table2 = defaultdict(dict), defaultdict(dict)
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["section"] not in ("grid", "table2"):
                continue
            k = "fused:" + r["process_noise"] if r["method"] == "fused" else r["method"]
            if r["section"] == "grid":
                key = (r["pattern"], r["mu_s"], r["sigma_s"], r["theta"], r["prior_mean"], r["prior_std"],
                       r["window"])
                grid[key][k] = r
            else:
                table2[int(r["row"])][k] = r
    return grid, table2


def qs_of(grid):
    qs = {k for c in grid.values() for k in c if k.startswith("fused:")}
    return sorted((k[6:] for k in qs), key=float)


def grid_mean(grid, method, metric, where=None):
    vals = [float(c[method][metric + "_mean"]) for key, c in grid.items()
            if method in c and (where is None or where(key))]
    return sum(vals) / len(vals) if vals else float("nan")


def md_section(path, name):
    out, inside = [], False
    with open(path) as f:
        for line in f:
            if line.startswith("<!-- begin %s -->" % name):
                inside = True
            elif line.startswith("<!-- end %s -->" % name):
                inside = False
            elif inside:
                out.append(line.rstrip("\n"))
    return out


def md_rows(lines):
    rows = []
    for line in lines:
        if line.startswith("|") and not line.startswith("|---"):
            rows.append([c.strip() for c in line.strip().strip("|").split("|")])
    return rows[1:] if rows else []


def claims(path):
    """[(claim, thesis, reproduced q0, reproduced q, verdict q0, verdict q)]"""
    return [r for r in md_rows(md_section(path, "claims")) if len(r) >= 6]


def claim_counts(text):
    m = re.search(r"both (\d+) of (\d+)", text)
    return (int(m.group(1)), int(m.group(2))) if m else (None, None)


def holds(verdict):
    return verdict.startswith("holds")


def read_trace(path, frames):
    detected, score, boxes = label_stable.load(path, frames)
    return detected, score, boxes


def count_rows(path):
    with open(path) as f:
        return sum(1 for _ in f) - 1


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        h.update(f.read())
    return h.hexdigest()


def avi_info(path):
    """(frames, width, height, fps) from the AVI main header, or None."""
    try:
        with open(path, "rb") as f:
            d = f.read(65536)
        p = d.find(b"avih")
        if p < 0:
            return None
        us, _, _, _, frames, _, _, _, w, h = struct.unpack("<10I", d[p + 8:p + 48])
        return frames, w, h, (1e6 / us if us else float("nan"))
    except OSError:
        return None


def help_defaults(text):
    """[(option, default, meaning)] of the lines of score_video --help that end with '(default)'."""
    out = []
    for line in text.splitlines():
        m = re.match(r"^\s+(--[a-z0-9-]+)(?: [A-Z]+)?(?:\s+(--[a-z0-9-]+) [A-Z]+)?\s{2,}(.*?)\s*\(([^()]*)\)\s*$",
                     line)
        if not m:
            continue
        opts = [o for o in (m.group(1), m.group(2)) if o]
        default = m.group(4)
        meaning = m.group(3)
        if default.startswith("default "):
            default = default[len("default "):]
        values = [v.strip() for v in default.split(",")] if len(opts) > 1 else [default]
        if len(values) != len(opts) or any(" " in v or not v for v in values):
            continue  # a remark in parentheses, not a default
        for o, v in zip(opts, values):
            out.append((o, v, meaning))
    return out


def header_default(path, name):
    try:
        with open(path) as f:
            m = re.search(r"\b%s\s*=\s*([-0-9.eE]+)\s*;" % re.escape(name), f.read())
        return m.group(1) if m else None
    except OSError:
        return None


def blocks(path):
    """{name: text} of <!-- begin NAME --> ... <!-- end NAME --> blocks, and the checksum line."""
    out, name, buf, checksum = {}, None, [], None
    with open(path) as f:
        for line in f:
            m = re.match(r"^<!-- trace sha256: ([0-9a-f]{64}) -->", line)
            if m:
                checksum = m.group(1)
                continue
            m = re.match(r"^<!-- begin (\w+) -->", line)
            if m:
                name, buf = m.group(1), []
                continue
            if re.match(r"^<!-- end (\w+) -->", line):
                out[name] = " ".join(line.strip() for line in buf if line.strip())
                name = None
                continue
            if name:
                buf.append(line)
    return out, checksum


def first_seed_trace(traces_dir, r):
    """The first-seed trace of the configuration of Table 2 row r (a CSV row of evaluate --csv)."""
    with open(os.path.join(traces_dir, "index.csv")) as f:
        for i in csv.DictReader(f):
            if all(i[k] == r[k] for k in ("pattern", "mu_s", "sigma_s", "theta", "window", "prior_mean",
                                          "prior_std")):
                with open(os.path.join(traces_dir, i["file"])) as g:
                    return list(csv.DictReader(g))
    return None


# ---------------------------------------------------------------- analysis

def recommend_q(grid):
    """The smallest q > 0 of the sweep whose grid accuracy is within TIE of the best q > 0."""
    qs = [q for q in qs_of(grid) if float(q) > 0]
    acc = {q: grid_mean(grid, "fused:" + q, "acc") for q in qs}
    best = max(acc.values())
    return next(q for q in qs if acc[q] >= best - TIE)


def consistently_failures(grid, qkey):
    """Configurations with an h in sigma_s where the method's precision or specificity is below a
    baseline's (ties within TIE): [(config, fails precision, fails specificity)]."""
    out = []
    for key, c in sorted(grid.items()):
        if "h" not in key[2]:
            continue
        o, a, m = c[qkey], c["average"], c["max"]
        p = float(o["prec_mean"]) >= max(float(a["prec_mean"]), float(m["prec_mean"])) - TIE
        s = float(o["spec_mean"]) >= max(float(a["spec_mean"]), float(m["spec_mean"])) - TIE
        if not (p and s):
            out.append((key, not p, not s, o))
    return out


def track_of(tracks, t):
    for k in tracks:
        if k["start"] <= t <= k["end"]:
            return k
    return None


def where_in_tracks(tracks, t):
    k = track_of(tracks, t)
    if k:
        return "inside the track %d-%d" % (k["start"], k["end"])
    nxt = [k for k in tracks if k["start"] > t]
    if nxt:
        return "%d frames before the track %d-%d" % (nxt[0]["start"] - t, nxt[0]["start"], nxt[0]["end"])
    return "after the last track"


def low_variance_windows(detected, score, window, epsilon, frames):
    """Frames t at which the last `window` detected scores have an unbiased variance below epsilon
    (evaluate's windows hold the last W delivered scores; missing frames deliver none)."""
    buf, out = [], []
    for t in range(frames):
        if not detected[t]:
            continue
        buf = (buf + [score[t]])[-window:]
        if len(buf) == window:
            m = sum(buf) / window
            if sum((v - m) ** 2 for v in buf) / (window - 1) < epsilon:
                out.append(t)
    return out


def fp_runs(trace, theta, key="fused"):
    """The false positives of a first-seed trace: (count, [[first, last], ...])."""
    runs, n = [], 0
    for t, x in enumerate(trace):
        if x["truth"] == "0" and float(x[key]) >= theta:
            n += 1
            if runs and t == runs[-1][1] + 1:
                runs[-1][1] = t
            else:
                runs.append([t, t])
    return n, runs


def rise_frame(trace, theta, key="fused"):
    """First frame from which the score stays >= theta to the end (None if the last frame is below)."""
    last = -1
    for t, x in enumerate(trace):
        if float(x[key]) < theta:
            last = t
    return None if last == len(trace) - 1 else last + 1


# ---------------------------------------------------------------- the fragments

class Report:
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
        out = []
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
        out.append(s)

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
            out.append(s)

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
            out.append(
                "- **The thesis-mode recall depends on what the thesis could not give us**: the lag of the "
                "cumulative prior after modality 1 becomes stable (method.md section 3) is set by modality 1's "
                "spread in its stable part (see the sensitivity table). Over the Table 2 rows the method's mean "
                "recall in thesis mode is %s for a stable-part std of %s%s; the thesis' mean is %s (range "
                "%s-%s), closest to std %s." % (
                    join_and(f2(r) for r in rec), join_and(stds), " (falling as the std grows)" if mono else "",
                    f2(tm), f2(min(th)), f2(max(th)), stds[closest]))

        nomatrix = [r[0] for r in md_rows(md_section(self.a["main_md"], "thesis_reading"))
                    if any(c == "no matrix" for c in r[-3:])]
        out.append(
            "- **Several rows of the thesis' Table 2 cannot come from the specification's experiment**: in rows "
            "with a medium-mean phase (rows 1, 2, 13, 15, 16) the baselines' numbers are incompatible with "
            "N(mu_m, sigma) scores (see \"Where the reproduction differs\"), and %d rows (%s) have no confusion "
            "matrix at all that gives their four printed metrics (reading table below)." % (
                len(nomatrix), ", ".join(nomatrix)))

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
        out.append(s)

        out.append(self.real_summary())
        rec = self.recommendation_values()
        out.append("- **Recommendation for a robot** (details at the end): q = %s per fusion step at the camera's "
                   "frame rate, theta = %s, W = %s, prior (%s, %s), epsilon %s." % (
                       fq(rec["q"]), rec["theta"], rec["window"], rec["prior"][0], rec["prior"][1],
                       fq(rec["epsilon"])))
        return "\n".join(out)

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

    def real_summary(self):
        t2 = self.real_t2[HEADLINE_ROW]
        me, mx, av = t2["fused:0"], t2["max"], t2["average"]
        syn = self.main_t2[HEADLINE_ROW]["fused:0"]
        n_hold = sum(holds(c[4]) for c in self.real_claims)
        n_hold_main = sum(holds(c[4]) for c in self.main_claims)
        c3 = self.claim(self.real_claims, "Higher precision and specificity")
        c3m = self.claim(self.main_claims, "Higher precision and specificity")
        spec = self.claim(self.real_claims, "Specificity against max")
        best = max((("the method", me), ("max", mx), ("the average", av)), key=lambda x: float(x[1]["acc_mean"]))
        s = ("- **On a real modality-1 trace %d of the thesis' %d checked claims hold, at least in direction or "
             "partly, in thesis mode (%s trace: %d)** (section \"A real modality-1 trace\"): with the camera scorer's scores "
             "for vtest.avi (frames 0-%d, stable part from frame %d by a least-squares change point), the method "
             "in thesis mode has Acc / Prec / Rec / Spec %s in the headline cell, against max's %s and the "
             "average's %s (thesis %s, %s trace %s); the best accuracy there is %s's." % (
                 n_hold, len(self.real_claims), self.main_label, n_hold_main, self.frames - 1, self.stable,
                 four(me), four(mx), four(av), thesis4(me), self.main_label, four(syn), best[0]))
        if spec:
            s += " Specificity against max: %s (%s; thesis %s)." % (spec[2], spec[4], spec[1])
        if c3:
            b, n = claim_counts(c3[2])
            bm, _ = claim_counts(c3m[2]) if c3m else (None, None)
            s += (" \"Higher precision and specificity than both baselines in high-variance conditions\" holds in "
                  "%s of %s configurations (%s: %s)." % (b, n, self.main_label, bm))
        mech = self.mechanism()
        if mech:
            nfp, runs = fp_runs(mech["trace"], float(me["theta"]))
            s += (" The method's false positives in that cell (first seed): %s" % (
                "%d, %s" % (nfp, join_and(frames_range(a, b) for a, b in runs)) if nfp else "none"))
            if mech["rise"] is not None and runs and runs[-1][0] == mech["rise"]:
                s += "; its fused score rises over theta at frame %d" % mech["rise"]
                if mech["lowvar"] == mech["rise"]:
                    s += (", where the first window of W = %s consecutive scores with a variance below epsilon "
                          "(saturated scores) ends," % me["window"])
                s += " and with q = 0 the accumulated precision keeps it there to the end"
            s += "."
        acc = self.variant_accuracies()
        if acc:
            lo, hi = min(a[1] for a in acc), max(a[1] for a in acc)
            s += (" Over the labellings of the stable part compared below, the method's mean accuracy over the "
                  "Table 2 rows is %s (max's: %s)." % (span(lo, hi), span(min(a[4] for a in acc),
                                                                           max(a[4] for a in acc))))
        return s

    # -- the real trace
    def mechanism(self):
        """Row 7, first seed, thesis mode: where the fused score rises for good, and the first
        low-variance window of modality 1."""
        r = self.real_t2[HEADLINE_ROW]["fused:0"]
        tr = first_seed_trace(self.a["traces"], r)
        if tr is None:
            return None
        theta, w = float(r["theta"]), int(r["window"])
        low = low_variance_windows(self.detected, self.score, w, float(self.epsilon or 1e-6), self.frames)
        return dict(rise=rise_frame(tr, theta), lowvar=low[0] if low else None, trace=tr)

    def simulated_means(self):
        """{(pattern, level): mu} from evaluate's configuration table ('p = 1: mu (l, m, h) = (...)')."""
        for r in md_rows(md_section(self.a["real_md"], "configuration")):
            if r[0] == "Simulated modality":
                out = {}
                for p, vals in re.findall(r"p = (\d): mu(?: \(l, m, h\))? = \(([^)]*)\)", r[1]):
                    for level, v in zip("lmh", vals.split(",")):
                        out[(p, level)] = float(v)
                return out
        return {}

    def variant_accuracies(self):
        """[(rule, ours q0, ours q, average, max, start)] of the variants with epsilon = the run's."""
        out = []
        for v in self.variants:
            if v["data"] is None or float(v["eps"]) != float(self.epsilon or 1e-6):
                continue
            d = v["data"]
            qk = next(k for k in d[HEADLINE_ROW] if k.startswith("fused:") and k != "fused:0")

            def mean(k):
                return sum(float(x[k]["acc_mean"]) for x in d.values()) / len(d)

            out.append((v["rule"], mean("fused:0"), mean(qk), mean("average"), mean("max"), v["start"]))
        return out

    def real_intro(self):
        a = self.a
        recorded = a.get("scorer_recorded")
        rec_text = open(recorded).read() if recorded and os.path.exists(recorded) else ""
        cur_text = open(a["scorer_help"]).read() if a.get("scorer_help") and os.path.exists(a["scorer_help"]) else ""
        settings = help_defaults(rec_text or cur_text)
        out = []
        info = avi_info(a["video"])
        vid = ("%d frames of %dx%d at %g frames/s (AVI header)" % info) if info else "(video not readable here)"
        out.append(
            "The same experiment with modality 1 replaced by a real trace: `score_video` (the project's camera "
            "scorer, with its default options, table below) on Debian's `%s` (%s): %s from a fixed camera "
            "looking down on a paved path between lawns, with pedestrians walking both ways (an outdoor scene, "
            "not a hall). Its CSV, %d rows (sha256 `%s`), is cached in [real_trace_vtest.csv](real_trace_vtest.csv) "
            "(`RESCORE=1 scripts/evaluate-report` reruns the scorer); `evaluate` uses frames 0-%d, the first %d "
            "frames, as it does with any trace; every other option is the default (%d seeds of the simulated "
            "modality, so the spreads come from the simulated modality only). All results: "
            "[evaluation_real.csv](evaluation_real.csv)." % (
                a["video"], a.get("video_version", "?"), vid, self.trace_rows, sha256(a["trace"])[:12],
                self.frames - 1, self.frames, self.seeds))
        out.append("")
        if settings:
            src = ("recorded in [real_trace_vtest.scorer.txt](real_trace_vtest.scorer.txt) when the trace was "
                   "scored" if rec_text else "printed by the current `score_video --help`; the settings the cached "
                   "trace was scored with were not recorded")
            out.append("The scorer's defaults (%s):" % src)
            out.append("")
            out.append("| Option | Default | Meaning (`score_video --help`) |")
            out.append("|---|---|---|")
            for o, v, m in settings:
                out.append("| `%s` | %s | %s |" % (o, v, m))
            hdr = os.path.join(self.root, "include/reliability_fusion/camera/person_detector.h")
            whole, region = header_default(hdr, "hit_threshold"), header_default(hdr, "region_hit_threshold")
            if whole is not None and region is not None:
                out.append("| (not an option) | %s / %s | HOG SVM margin floor on the whole frame / inside the "
                           "search region around the tracked person (`person_detector.h` at generation time) |"
                           % (whole, region))
            if rec_text and cur_text and help_defaults(cur_text) != settings:
                cur = dict((o, v) for o, v, _ in help_defaults(cur_text))
                diff = ["`%s` %s -> %s" % (o, v, cur.get(o, "(gone)")) for o, v, _ in settings if cur.get(o) != v]
                out.append("")
                out.append("> **Warning: the current `score_video` has other defaults than the one that scored "
                           "the cached trace** (%s): rerun with `RESCORE=1`." % (", ".join(diff) or "options changed"))
        else:
            out.append("(The scorer's settings are not available: neither a recorded nor a current "
                       "`score_video --help`.)")
        return "\n".join(out)

    def real_observed(self):
        path = self.a["observations"]
        rel = os.path.relpath(path, os.path.join(self.root, "docs"))
        try:
            b, checksum = blocks(path)
        except OSError:
            return "(No observations of the trace by eye: `%s` is missing.)" % rel
        cur = sha256(self.a["trace"])
        out = []
        if checksum != cur:
            out.append("> **Warning: the observations below were made on another version of the trace** (sha256 "
                       "`%s`; the cached trace's is `%s`). They are probably stale: look at the frames with the "
                       "trace's boxes drawn again and update [%s](%s)." % ((checksum or "none")[:12], cur[:12], rel,
                                                                          rel))
            out.append("")
        out.append("Observed by eye on frames with the trace's boxes drawn (trace sha256 `%s`, kept in "
                   "[%s](%s); not generated): %s" % ((checksum or "none")[:12], rel, rel, b.get("tracks", "")))
        self.scene = b.get("scene", "")
        self.scene_ok = checksum == cur
        return "\n".join(out)

    def real_stable(self):
        rules = dict((name, t) for name, _, (t, _, _) in label_stable.rules(self.detected, self.score))
        used = rules["changepoint"]
        out = ["**The stable part.** `evaluate` takes one stable part, frames >= FRAME (the thesis' shape: "
               "unstable, then stable). `scripts/label_stable.py` sets FRAME to the least-squares single mean "
               "shift of x_t (the score, 0 when nothing is detected) over frames 0-%d: the frame that splits the "
               "trace into the two segments with the smallest sum of squared deviations from their own means. "
               "The rule has no parameter; it gives frame %s." % (self.frames - 1, used)]
        parts = []
        for name in ("detected", "high"):
            t = rules.get(name)
            if t is None or used is None:
                parts.append("`%s` finds none" % name)
            elif t == used:
                parts.append("`%s` gives the same frame" % name)
            else:
                parts.append("`%s` gives frame %d (%d %s)" % (name, t, abs(t - used),
                                                             "earlier" if t < used else "later"))
        out.append("The same change point on an indicator instead of the score: %s." % "; ".join(parts))
        parts = []
        for name in ("window30", "window60"):
            t = rules.get(name)
            parts.append("`%s` picks %s" % (name, "no frame" if t is None else "frame %d, %s" % (
                t, where_in_tracks(self.tracks, t))))
        out.append("Window rules are listed for comparison: %s." % "; ".join(parts))
        return " ".join(out)

    def real_window(self):
        total = self.trace_rows
        n = self.frames
        d, s, _ = label_stable.load(self.a["trace"], total)
        starts = list(range(0, total - n + 1, 50))
        if starts and starts[-1] != total - n:
            starts.append(total - n)
        res = []
        for st in starts:
            t, before, after = label_stable.change_point(s[st:st + n])
            res.append((st, st + t, after > before))
        rises = [r for r in res if r[2]]
        later = [k for k in label_stable.tracks(d, s, label_stable.load(self.a["trace"], total)[2]) if k["end"] >= n]
        out = ("The window is frames 0-%d, the first %d frames, as `evaluate` takes them from any trace; the trace "
               "has %d frames. " % (n - 1, n, total))
        if later:
            out += ("After frame %d the trace goes on with %s (`label_stable.py --describe --frames %d`). " % (
                n - 1, join_and("the track %d-%d (%d detections)" % (k["start"], k["end"], k["n"]) for k in later),
                total))
        out += ("Of the %d-frame windows starting at %s, the change point is a rise in %d (%s)" % (
            n, join_and(str(r[0]) for r in res), len(rises),
            ", ".join("start %d: frame %d" % (r[0], r[1]) for r in rises) or "none"))
        drops = [r for r in res if not r[2]]
        if drops:
            out += " and a drop in %d (%s)" % (len(drops), ", ".join("start %d" % r[0] for r in drops))
        return out + "."

    def real_shows(self):
        out = []
        t2 = self.real_t2
        me, mq, mx, av = (t2[HEADLINE_ROW][k] for k in ("fused:0", "fused:" + self.q_eval, "max", "average"))
        syn = self.main_t2[HEADLINE_ROW]
        spec = self.claim(self.real_claims, "Specificity against max")
        prec = self.claim(self.real_claims, "Precision against average")
        c3 = self.claim(self.real_claims, "Higher precision and specificity")
        c3m = self.claim(self.main_claims, "Higher precision and specificity")
        best = max((("the method in thesis mode", me), ("max", mx), ("the average", av)),
                   key=lambda x: float(x[1]["acc_mean"]))
        s = ("1. **The headline cell (row %d).** Acc / Prec / Rec / Spec: the method in thesis mode %s, with q = %s "
             "%s, max %s, average %s; the thesis has %s for the method and %s for max, the %s trace %s and %s. "
             "The best accuracy in the cell: %s." % (
                 HEADLINE_ROW, four(me), fq(self.q_eval), four(mq), four(mx), four(av), thesis4(me), thesis4(mx),
                 self.main_label, four(syn["fused:0"]), four(syn["max"]), best[0]))
        if spec and prec:
            s += (" The two headline claims: specificity against max (%s: %s; thesis %s), precision against "
                  "average (%s: %s; thesis %s)." % (spec[2], spec[4], spec[1], prec[2], prec[4], prec[1]))
        if c3:
            b, n = claim_counts(c3[2])
            bq, _ = claim_counts(c3[3])
            bm, _ = claim_counts(c3m[2]) if c3m else (None, None)
            s += (" \"Higher precision and specificity than both baselines in high-variance conditions\" holds in "
                  "%s of %s configurations in thesis mode and %s with q = %s (%s trace: %s of %s)." % (
                      b, n, bq, fq(self.q_eval), self.main_label, bm, n))
            fails = consistently_failures(self.real_grid, "fused:0")
            if fails and len(fails) == n - b:
                nspec = sum(1 for f in fails if f[2])
                nprec = sum(1 for f in fails if f[1])
                lose_to_avg = sum(1 for f in fails if f[2] and float(f[3]["spec_mean"]) <
                                  float(self.real_grid[f[0]]["average"]["spec_mean"]) - TIE)
                s += (" Of the %d failures, %s on specificity (%s against the average baseline, "
                      "whose mean specificity over the failures is %s against the method's %s) and %d on "
                      "precision." % (
                          len(fails), "all are" if nspec == len(fails) else "%d are" % nspec,
                          "all" if lose_to_avg == nspec else "%d of them" % lose_to_avg,
                          f2(sum(float(self.real_grid[f[0]]["average"]["spec_mean"]) for f in fails) / len(fails)),
                          f2(sum(float(f[3]["spec_mean"]) for f in fails) / len(fails)), nprec))
        out.append(s)

        # 2: where the method's decisions change (first seed), by row
        groups = defaultdict(list)
        for row, v in sorted(t2.items()):
            tr = first_seed_trace(self.a["traces"], v["fused:0"])
            rf = rise_frame(tr, float(v["fused:0"]["theta"]))
            groups[rf].append(row)
        recs = [float(v["fused:0"]["rec_mean"]) for v in t2.values()]
        specs = [(float(v["fused:0"]["spec_mean"]), row) for row, v in t2.items()]
        n_rec1 = sum(1 for r in recs if r >= 0.995)
        parts = []
        for rf, rows in sorted(groups.items(), key=lambda kv: (kv[0] is None, kv[0] or 0)):
            if rf is None:
                parts.append("%s end below theta" % rows_list(rows))
            elif rf <= 1:
                parts.append("in %s it is at or above theta from the first frames on" % rows_list(rows))
            else:
                parts.append("in %s from frame %d (%s)" % (rows_list(rows), rf, where_in_tracks(self.tracks, rf)))
        lead = ("the fused score of every readable row stays at or above theta from some frame to the end of "
                "the run" if None not in groups else "the fused score of a row either stays at or above theta from "
                "some frame to the end of the run or ends below theta")
        s = ("2. **When the method decides \"person\" (Fig. 9).** In thesis mode (first seed) %s: %s. Over the "
             "seeds its recall is 1.00 in %d of the %d rows (lowest %s) and its specificity %s-%s (%s in row %d)." % (
                 lead, "; ".join(parts), n_rec1, len(recs), f2(min(recs)), f2(min(specs)[0]), f2(max(specs)[0]),
                 f2(float(me["spec_mean"])), HEADLINE_ROW))
        early = sorted(groups.get(0, []) + groups.get(1, []))
        mu = self.simulated_means()
        if early and mu:
            first = [(r, mu.get((t2[r]["fused:0"]["pattern"], t2[r]["fused:0"]["mu_s"][0])),
                      float(t2[r]["fused:0"]["theta"])) for r in early]
            if all(m is not None and m >= th for _, m, th in first):
                bymu = defaultdict(set)
                for _, m, th in first:
                    bymu[m].add(th)
                s += (" In the rows that are high from the start (%s) the simulated modality's first phase, "
                      "negative in the ground truth, alone has a mean at or above theta (%s)." % (
                          rows_list(early), "; ".join("mu = %g, theta %s" % (m, " or ".join(
                              "%g" % t for t in sorted(ths))) for m, ths in sorted(bymu.items()))))
        out.append(s)

        # 3: why: saturation and the part before the stable part
        mech = self.mechanism()
        n = self.frames
        sat = [t for t in range(n) if self.detected[t] and self.score[t] > 0.9999]
        sat_before = [t for t in sat if t < self.stable]
        ws = sorted({int(v["fused:0"]["window"]) for v in t2.values()})
        low = [(w, low_variance_windows(self.detected, self.score, w, float(self.epsilon or 1e-6), n)) for w in ws]
        prior_prec = 1.0 / float(me["prior_std"]) ** 2
        eps = float(self.epsilon or 1e-6)
        before = range(self.stable)
        det = sum(1 for t in before if self.detected[t])
        high = sum(1 for t in before if self.detected[t] and self.score[t] >= float(me["theta"]))
        mean_det = sum(self.score[t] for t in before if self.detected[t]) / det if det else 0.0
        saturated = bool(sat) and any(lst for _, lst in low)
        not_low = high >= 0.1 * max(1, self.stable)
        s = ("3. **Why: the real scores %s, and they are %s before the stable part.** (a) %d scores of frames "
             "0-%d are above 0.9999 (%d before frame %d%s)." % (
                 "saturate" if saturated else "hardly saturate", "not low" if not_low else "low",
                 len(sat), n - 1, len(sat_before), self.stable,
                 (": " + ", ".join(str(t) for t in sat_before)) if 0 < len(sat_before) <= 8 else ""))
        if saturated:
            s += (" A window of W such scores has a variance below epsilon = %s, so its precision is about "
                  "1 / epsilon, %g times the prior's (%g). The first window of W consecutive detected scores with a "
                  "variance below epsilon ends %s." % (
                      fq(eps), 1.0 / eps / prior_prec, prior_prec,
                      join_and("%s with W = %d (%d such windows in frames 0-%d)" % (
                          "at frame %d" % lst[0] if lst else "nowhere", w, len(lst), n - 1) for w, lst in low)))
        if mech and mech["rise"] is not None and mech["rise"] < self.stable:
            gap_end = next((t for t in range(mech["rise"], n) if t >= self.stable), None)
            gap = [t for t in range(mech["rise"], self.stable) if not self.detected[t]]
            s += (" In row %d the thesis-mode fused score rises over theta at frame %d%s and, with q = 0, the "
                  "accumulated precision keeps it there to the end%s." % (
                      HEADLINE_ROW, mech["rise"],
                      " (the end of that first W = %s window)" % me["window"] if mech["lowvar"] == mech["rise"]
                      else "",
                      ", through the %d frames without a detection between it and the stable part" % len(gap)
                      if gap and gap_end is not None else ""))
        s += (" (b) Modality 1 is detected in %d%% of frames 0-%d with a mean score of %s when detected, %d of "
              "those frames at or above theta = %s. Max decides \"person\" in all of them: its mean of %.1f false "
              "positives in row %d (of %d negative frames) %s." % (
                  round(100.0 * det / max(1, self.stable)), self.stable - 1, f2(mean_det), high, me["theta"],
                  float(mx["fp_mean"]), HEADLINE_ROW, float(mx["fp_mean"]) + float(mx["tn_mean"]),
                  "are those frames" if abs(float(mx["fp_mean"]) - high) <= 0.05 * max(1, high) + 1 else
                  "compare with these %d frames" % high))
        s += " The method in thesis mode has %.1f" % float(me["fp_mean"])
        if mech:
            nfp, runs = fp_runs(mech["trace"], float(me["theta"]))
            s += (" (first seed: %d, %s)" % (nfp, join_and(frames_range(a, b) for a, b in runs))
                  if nfp else " (first seed: none)")
        s += "."
        out.append(s)

        # 4: the ground truth and the labelling
        acc = self.variant_accuracies()
        s = ("4. **The ground truth decides part of the comparison.** The specification's ground truth makes "
             "every frame before the stable part negative.")
        if getattr(self, "scene", ""):
            s += (" " if self.scene_ok else " (**Observed on another version of the trace**, see the warning "
                  "above:) ") + self.scene
        if acc:
            cells = []
            for rule, o0, oq, a, m, start in acc:
                d = next(v["data"] for v in self.variants if v["rule"] == rule and float(v["eps"]) ==
                         float(self.epsilon or 1e-6))
                cells.append("`%s` (from frame %s): %s in row %d and %s over the rows (max %s and %s)" % (
                    rule, start, f2(float(d[HEADLINE_ROW]["fused:0"]["acc_mean"])), HEADLINE_ROW, f2(o0),
                    f2(float(d[HEADLINE_ROW]["max"]["acc_mean"])), f2(m)))
            spread = max(a[1] for a in acc) - min(a[1] for a in acc)
            margin = min(a[1] - max(a[3], a[4]) for a in acc)
            s += (" The method's accuracy in thesis mode by labelling rule: %s. The labelling moves its mean "
                  "accuracy by %s; %s." % (
                      "; ".join(cells), f2(spread),
                      "its margin over the better baseline is at least %s for every rule" % f2(margin)
                      if margin >= 0 else "for at least one rule it is %s below the better baseline" % f2(-margin)))
            if margin >= 0:
                s += (" With this trace the comparison of the methods does not depend on where the stable part "
                      "is taken to begin%s." % (", only the numbers do" if spread >= 0.01 else ""))
            else:
                s += " With this trace where the stable part begins decides which method looks better."
        out.append(s)

        # 5: process noise and epsilon on the real trace
        g = self.real_grid
        qs = qs_of(g)
        acc_q = [(q, grid_mean(g, "fused:" + q, "acc"), grid_mean(g, "fused:" + q, "rec"),
                  grid_mean(g, "fused:" + q, "spec")) for q in qs]
        bestq = max(acc_q, key=lambda x: x[1])
        mxa, mxs = grid_mean(g, "max", "acc"), grid_mean(g, "max", "spec")
        ava = grid_mean(g, "average", "acc")
        first, last = acc_q[0], acc_q[-1]
        rq = next(x for x in acc_q if x[0] == self.q)
        above = [x[0] for x in acc_q if x[1] > mxa]
        vs_max = ("above max's at every q" if len(above) == len(acc_q) else "below max's at every q" if not above
                  else "above max's only at q = %s" % join_and(fq(x) for x in above))
        s = ("5. **Process noise and epsilon on the real trace.** Over its grid, from q = 0 to q = %s the "
             "method's specificity %s, its recall %s and its accuracy %s; the best accuracy is at q = %s (%s), "
             "the recommended q = %s (from the %s grid) gives %s; max has %s (specificity %s), the average %s. "
             "The method's grid accuracy is %s." % (
                 fq(last[0]), change(first[3], last[3]), change(first[2], last[2]), change(first[1], last[1]),
                 fq(bestq[0]), f2(bestq[1]), fq(self.q), self.main_label, f2(rq[1]), f2(mxa), f2(mxs), f2(ava),
                 vs_max))
        base = next((v for v in self.variants if v["rule"] == "changepoint" and
                     float(v["eps"]) == float(self.epsilon or 1e-6) and v["data"]), None)
        bigger = [v for v in self.variants if v["rule"] == "changepoint" and v["data"] and
                  float(v["eps"]) > float(self.epsilon or 1e-6)]
        if base and bigger:
            def meanacc(d):
                return sum(float(x["fused:0"]["acc_mean"]) for x in d.values()) / len(d)

            bits = []
            for v in bigger:
                d = v["data"]
                drop = [row for row in sorted(d) if float(d[row]["fused:0"]["acc_mean"]) <
                        float(base["data"][row]["fused:0"]["acc_mean"]) - 0.05]
                bits.append("epsilon = %s: row %d %s, mean accuracy over the rows %s%s" % (
                    fq(v["eps"]), HEADLINE_ROW, four(d[HEADLINE_ROW]["fused:0"]),
                    change(meanacc(base["data"]), meanacc(d)),
                    "; accuracy down by more than 0.05 in %s (sigma_s %s)" % (
                        rows_list(drop), join_and(sorted({d[r]["fused:0"]["sigma_s"] for r in drop})))
                    if drop else ""))
            s += (" A larger epsilon caps the weight of a saturated window (thesis mode, stable part by the "
                  "change point, Acc / Prec / Rec / Spec; epsilon = %s: row %d %s): %s." % (
                      fq(base["eps"]), HEADLINE_ROW, four(base["data"][HEADLINE_ROW]["fused:0"]), "; ".join(bits)))
        out.append(s)
        return "\n".join(out)

    # -- recommendation
    def recommendation_values(self):
        if hasattr(self, "_rec"):
            return self._rec
        g = self.main_grid
        q = self.q
        qk = "fused:" + q
        by_theta = {t: grid_mean(g, qk, "acc", lambda k, t=t: k[3] == t) for t in sorted({k[3] for k in g})}
        theta = max(by_theta, key=by_theta.get)
        by_w = {w: grid_mean(g, qk, "acc", lambda k, w=w: k[6] == w) for w in sorted({k[6] for k in g}, key=int)}
        ws = sorted(by_w, key=int)
        window = ws[0] if all(by_w[ws[0]] >= by_w[w] - 0.01 for w in ws) else max(by_w, key=by_w.get)
        spread, means = self.prior_spread(g, qk)
        hdr = os.path.join(self.root, "include/reliability_fusion/fusion_parameters.h")
        default_prior = (header_default(hdr, "prior_mean"), header_default(hdr, "prior_std"))
        prior_key = next((p for p in means if default_prior[0] and default_prior[1] and
                          float(p[0]) == float(default_prior[0]) and float(p[1]) == float(default_prior[1])), None)
        if prior_key is None or spread > 0.01:
            prior_key = max(means, key=lambda p: means[p]["acc"])
        eps_main = float(self.epsilon or 1e-6)
        eps_acc = {eps_main: grid_mean(g, qk, "acc")}
        for e, eg in self.eps_runs.items():
            if qk in next(iter(eg.values())):
                eps_acc[float(e)] = grid_mean(eg, qk, "acc")
        best = max(eps_acc.values())
        epsilon = eps_main if eps_acc[eps_main] >= best - TIE else max(eps_acc, key=eps_acc.get)
        self._rec = dict(q=q, theta=theta, by_theta=by_theta, window=window, by_w=by_w, prior=prior_key,
                         prior_spread=spread, epsilon=epsilon, eps_acc=eps_acc)
        return self._rec

    def recommendation(self):
        rec = self.recommendation_values()
        g, rg = self.main_grid, self.real_grid
        q, qk = rec["q"], "fused:" + rec["q"]
        out = []
        qs = [x for x in qs_of(g) if float(x) > 0]
        acc = {x: grid_mean(g, "fused:" + x, "acc") for x in qs}
        racc = {x: grid_mean(rg, "fused:" + x, "acc") for x in qs_of(rg)}
        rspec = {x: grid_mean(rg, "fused:" + x, "spec") for x in qs_of(rg)}
        rbest = max((x for x in racc if float(x) > 0), key=racc.get)
        s = ("- **process_noise q = %s per fusion step** (at one step per camera frame, as here): the smallest q "
             "of the sweep whose %s grid accuracy is within %s of the best q > 0 (%s at q = %s; thesis mode %s). "
             "On the real vtest.avi trace its grid accuracy is %s (specificity %s) against %s (%s) in thesis mode "
             "and %s for max; the best q > 0 there is %s (%s)." % (
                 fq(q), self.main_label, TIE, f2(acc[q]), fq(q), f2(grid_mean(g, "fused:0", "acc")),
                 f2(racc[q]), f2(rspec[q]), f2(racc["0"]), f2(rspec["0"]), f2(grid_mean(rg, "max", "acc")),
                 fq(rbest), f2(racc[rbest])))
        if racc["0"] > racc[q] + TIE:
            s += (" Thesis mode (q = 0) is %s ahead in accuracy on this %d-frame trace, but it" % (
                f2(racc["0"] - racc[q]), self.frames))
        else:
            s += " Thesis mode (q = 0)"
        s += (" is not suitable for a robot that runs for minutes: its fused score becomes a "
              "cumulative average and reacts to a person appearing only after many seconds. q is per step: when "
              "the fusion timer runs much faster or slower than the camera, re-tune it with `evaluate`/`replay` on "
              "recorded scores, aiming at a prior memory of roughly 1-2 s (1 / sqrt(q P) steps).")
        out.append(s)

        bt = rec["by_theta"]
        others = [t for t in bt if t != rec["theta"]]
        rt = {t: grid_mean(rg, qk, "acc", lambda k, t=t: k[3] == t) for t in bt}
        fmt = f2 if len({f2(v) for v in bt.values()}) == len(bt) else (lambda v: "%.3f" % v)
        s = ("- **threshold theta = %s**: the best %s grid accuracy with q = %s (%s, against %s)" % (
            rec["theta"], self.main_label, fq(q), fmt(bt[rec["theta"]]),
            join_and("%s at %s" % (fmt(bt[t]), t) for t in others)))
        rbest_t = max(rt, key=rt.get)
        s += ("; on the real trace %s (%s)" % (
            "it is the best too" if rbest_t == rec["theta"] else "theta = %s is better" % rbest_t,
            join_and("%s at %s" % (f2(rt[t]), t) for t in rt)))
        lo = [t for t in others if float(t) < float(rec["theta"])]
        hi = [t for t in others if float(t) > float(rec["theta"])]

        def m(t, k):
            return grid_mean(g, qk, k, lambda key, t=t: key[3] == t)

        trade = []
        for t in lo:
            if m(t, "rec") > m(rec["theta"], "rec") and m(t, "spec") < m(rec["theta"], "spec"):
                trade.append("%s trades specificity for recall" % t)
        for t in hi:
            if m(t, "rec") < m(rec["theta"], "rec") and m(t, "spec") > m(rec["theta"], "spec"):
                trade.append("%s recall for specificity" % t)
        if trade:
            s += "; " + ", ".join(trade)
        hdr = os.path.join(self.root, "include/reliability_fusion/fusion_parameters.h")
        slow, brake = header_default(hdr, "slow_threshold"), header_default(hdr, "brake_threshold")
        if slow and brake:
            s += (". For braking, the graded levels of thesis section 4.4 (the fusion's defaults slow %s, brake %s) "
                  "sit below theta and react earlier" % (slow, brake))
        out.append(s + ".")

        bw = rec["by_w"]
        ws = sorted(bw, key=int)
        if len(ws) > 1:
            w0, w1 = ws[0], ws[-1]

            def mw(w, k):
                return grid_mean(g, qk, k, lambda key, w=w: key[6] == w)

            s = ("- **window W = %s**: W = %s changes the %s grid's accuracy by %+.3f (recall %s -> %s, "
                 "specificity %s -> %s) and %s the window's delay; at 15-30 Hz W = %s is %.2f-%.2f s." % (
                     rec["window"], w1, self.main_label, mw(w1, "acc") - mw(w0, "acc"), f2(mw(w0, "rec")),
                     f2(mw(w1, "rec")), f2(mw(w0, "spec")), f2(mw(w1, "spec")),
                     "doubles" if int(w1) == 2 * int(w0) else "multiplies by %g" % (int(w1) / int(w0)),
                     rec["window"], int(rec["window"]) / 30.0, int(rec["window"]) / 15.0))
            out.append(s)

        out.append("- **prior (%s, %s)**: with q = %s the initial prior matters only for the first frames (the "
                   "three priors' %s grid means differ by at most %.3f in any metric)." % (
                       rec["prior"][0], rec["prior"][1], fq(q), self.main_label, rec["prior_spread"]))

        ea = rec["eps_acc"]
        eps_main = float(self.epsilon or 1e-6)
        s = "- **epsilon %s**" % fq(rec["epsilon"])
        if len(ea) > 1:
            def me(e, k):
                if e == eps_main:
                    return grid_mean(g, qk, k)
                eg = self.eps_runs[next(x for x in self.eps_runs if float(x) == e)]
                return grid_mean(eg, qk, k)

            bits = []
            for e in sorted(ea):
                if e == eps_main:
                    continue
                if abs(me(e, "acc") - me(eps_main, "acc")) < TIE and abs(me(e, "rec") - me(eps_main, "rec")) < TIE:
                    bits.append("%s gives the same (accuracy %s)" % (fq(e), f2(me(e, "acc"))))
                else:
                    bits.append("%s: accuracy %s, recall %s, specificity %s" % (
                        fq(e), f2(me(e, "acc")), f2(me(e, "rec")), f2(me(e, "spec"))))
            s += (": on the %s grid with q = %s epsilon = %s has accuracy %s, recall %s, specificity %s; %s." % (
                self.main_label, fq(q), fq(eps_main), f2(me(eps_main, "acc")), f2(me(eps_main, "rec")),
                f2(me(eps_main, "spec")), "; ".join(bits)))
        s += (" Keep it small, and remember that a sensor stuck at a constant score (variance epsilon) gets a "
              "weight near 1, as the camera scorer's scores saturated at 1.0 do")
        base = next((v for v in self.variants if v["rule"] == "changepoint" and float(v["eps"]) == eps_main and
                     v["data"]), None)
        big = [v for v in self.variants if v["rule"] == "changepoint" and v["data"] and float(v["eps"]) > eps_main]
        if base and big:
            v = max(big, key=lambda v: float(v["eps"]))
            d0, d1 = base["data"], v["data"]
            qk0 = next(k for k in d0[HEADLINE_ROW] if k.startswith("fused:") and k != "fused:0")

            def mean(d, k):
                return sum(float(x[k]["acc_mean"]) for x in d.values()) / len(d)

            s += (": on the real trace epsilon = %s gives the headline cell %s (thesis mode; epsilon = %s: %s) "
                  "and the Table 2 rows a mean accuracy of %s with q = 0 and %s with q = %s (epsilon = %s: %s and "
                  "%s); see the real-trace section" % (
                      fq(v["eps"]), four(d1[HEADLINE_ROW]["fused:0"]), fq(base["eps"]),
                      four(d0[HEADLINE_ROW]["fused:0"]), f2(mean(d1, "fused:0")), f2(mean(d1, qk0)), fq(qk0[6:]),
                      fq(base["eps"]), f2(mean(d0, "fused:0")), f2(mean(d0, qk0))))
        out.append(s + ".")
        out.append("- Check these on the robot's own scores: run the camera scorer on a real recording and pass it "
                   "with `--modality1` (as done here for vtest.avi; label its stable part with "
                   "`scripts/label_stable.py`), and use `replay` on recorded multi-modality scores.")
        return "\n".join(out)


def wrap(text, width=104):
    """Wraps Markdown prose (not table lines) at width, keeping list indentation."""
    out = []
    for para in text.split("\n"):
        if para.startswith("|") or para.startswith(">") or not para.strip():
            out.append(para)
            continue
        m = re.match(r"^(\s*(?:- |\d+\. )?)", para)
        lead = m.group(1)
        indent = " " * len(lead)
        words = para[len(lead):].split(" ")
        line = lead
        for w in words:
            if len(line) + len(w) + 1 > width and line.strip() and line != lead:
                out.append(line.rstrip())
                line = indent + w
            else:
                line = line + ("" if line in (lead, indent) else " ") + w
        out.append(line.rstrip())
    return "\n".join(out)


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
    for name in ("real_intro", "real_observed", "real_stable", "real_window", "real_shows", "summary",
                 "recommendation"):
        print("<!-- begin %s -->" % name)
        print(wrap(getattr(r, name)()))
        print("<!-- end %s -->" % name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
