"""Helpers of the generated prose of docs/evaluation.md (scripts/report_prose.py): formatting, the
readers of evaluate's outputs (CSV, Markdown sections, traces) and the analyses the fragments share.
Every function here is pure (inputs in, text or numbers out) and tested in test/python/."""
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


if __name__ == "__main__":
    print(__doc__.strip() + "\n\n(a module of scripts/report_prose.py, not a command)")
