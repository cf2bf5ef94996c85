#!/usr/bin/python3
"""Turns a FusedScore CSV (record_fused.py) into a PNG plot and a text summary.

usage: plot_demo.py FUSED.csv PLOT.png SUMMARY.txt [--phases A,B]
The plot: each modality's newest score, the fused score with its confidence band, the average and
max baselines, the thresholds, and the level (CLEAR / SLOW / BRAKE) as a strip below. With
--phases A,B (fractions of the run, the demo bag's layout is 0.25,0.75) the summary gives the
levels before A (nobody), between A and B (people in view) and after B (nobody again)."""
import csv
import math
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

LEVELS = ["CLEAR", "SLOW", "BRAKE"]
LEVEL_COLOURS = ["tab:green", "gold", "tab:red"]


def number(v):
    return float(v) if v not in ("", "nan") else math.nan


def main(argv):
    if len(argv) > 1 and argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    src, png, summary_path = argv[1], argv[2], argv[3]
    phases = None
    if len(argv) > 5 and argv[4] == "--phases":
        phases = [float(x) for x in argv[5].split(",")]
    rows = list(csv.DictReader(open(src)))
    if not rows:
        print("plot_demo: no FusedScore recorded in %s" % src, file=sys.stderr)
        return 1
    plot(rows, png)
    text = summary(rows, phases)
    with open(summary_path, "w") as s:
        s.write(text)
    print(text, end="")
    return 0


def plot(rows, png):
    names = [h[len("present_"):] for h in rows[0] if h.startswith("present_")]
    t0 = float(rows[0]["stamp"])
    t = [float(r["stamp"]) - t0 for r in rows]
    fig, (ax, lv) = plt.subplots(2, 1, figsize=(11, 5.5), sharex=True, gridspec_kw={"height_ratios": [5, 1]})
    colours = {"camera": "tab:orange", "cloud": "tab:blue", "laser": "tab:purple"}
    for n in names:
        ax.plot(t, [number(r["latest_" + n]) for r in rows], ".", ms=3, color=colours.get(n),
                label=n + " (newest score)")
    fused = [number(r["score"]) for r in rows]
    post = [number(r.get("posterior_variance", r["variance"])) for r in rows]
    lo = [max(0.0, f - 2.0 * math.sqrt(max(v, 0.0))) for f, v in zip(fused, post)]
    hi = [min(1.0, f + 2.0 * math.sqrt(max(v, 0.0))) for f, v in zip(fused, post)]
    ax.fill_between(t, lo, hi, color="tab:red", alpha=0.12, lw=0, label="fused +- 2 std")
    ax.plot(t, fused, "-", color="tab:red", lw=2, label="fused (%s mode)" % rows[0].get("mode", "thesis"))
    ax.plot(t, [number(r["average"]) for r in rows], "-", color="tab:green", lw=1, label="average")
    ax.plot(t, [number(r["maximum"]) for r in rows], ":", color="darkred", lw=1, label="max")
    ax.axhline(0.7, color="k", ls="--", lw=0.8, label="brake / slow thresholds")
    ax.axhline(0.3, color="k", ls="--", lw=0.8)
    ax.set_ylabel("score")
    ax.set_ylim(-0.02, 1.02)
    ax.set_title("reliability_fusion: scores, fused estimate and the level it gives the robot")
    ax.legend(loc="center left", fontsize=8, ncol=2)
    for i in range(len(rows) - 1):
        lv.axvspan(t[i], t[i + 1], color=LEVEL_COLOURS[int(rows[i]["level"])], lw=0)
    lv.set_yticks([])
    lv.set_ylabel("level")
    lv.set_xlabel("time (s)   level: green CLEAR, yellow SLOW, red BRAKE")
    fig.tight_layout()
    fig.savefig(png, dpi=100)


def counts(rows):
    c = [sum(1 for r in rows if int(r["level"]) == k) for k in range(3)]
    n = max(1, len(rows))
    return ", ".join("%s %.0f%%" % (LEVELS[k], 100.0 * c[k] / n) for k in range(3))


def summary(rows, phases):
    names = [h[len("present_"):] for h in rows[0] if h.startswith("present_")]
    t0 = float(rows[0]["stamp"])
    duration = float(rows[-1]["stamp"]) - t0
    out = ["reliability_fusion: %d fusion steps over %.1f s (%s mode)" % (len(rows), duration,
                                                                                rows[0].get("mode", "thesis"))]
    out.append("  levels: " + counts(rows))
    if phases:
        a, b = phases[0] * duration, phases[1] * duration
        parts = [("nobody", 0.0, a), ("people in view", a, b), ("nobody again", b, duration + 1.0)]
        for name, start, end in parts:
            part = [r for r in rows if start <= float(r["stamp"]) - t0 < end]
            if part:
                out.append("  %-15s %5.1f-%5.1f s: %s" % (name, start, min(end, duration), counts(part)))
    out.append("  detected (score >= threshold): %d steps" % sum(1 for r in rows if r["detected"] == "1"))
    for n in names:
        out.append("  %s present in %d steps" % (n, sum(1 for r in rows if r["present_" + n] == "1")))
    latencies = []
    for r in rows:
        ages = [number(r["age_" + n]) for n in names if r["present_" + n] == "1"]
        ages = [x for x in ages if not math.isnan(x) and x >= 0]
        if ages:
            latencies.append(min(ages))
    if latencies:
        out.append("  mean age of the freshest score at a fusion step: %.1f ms (%d steps)"
                   % (1000.0 * sum(latencies) / len(latencies), len(latencies)))
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    sys.exit(main(sys.argv))
