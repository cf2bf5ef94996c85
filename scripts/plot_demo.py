#!/usr/bin/python3
"""Turns the demo's FusedScore CSV (record_fused.py) into a PNG plot and a text summary.

usage: plot_demo.py FUSED.csv PLOT.png SUMMARY.txt
The plot: each modality's newest score, the fused score, the average and max baselines, the
threshold; shaded where a modality was unreliable (present with a window std above 0.05)."""
import csv
import math
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

src, png, summary_path = sys.argv[1], sys.argv[2], sys.argv[3]
rows = list(csv.DictReader(open(src)))
if not rows:
    sys.exit("plot_demo: no FusedScore recorded in %s" % src)
names = [h[len("present_"):] for h in rows[0] if h.startswith("present_")]
t0 = float(rows[0]["stamp"])
t = [float(r["stamp"]) - t0 for r in rows]
f = lambda v: float(v) if v not in ("", "nan") else math.nan
fig, ax = plt.subplots(figsize=(11, 5))
colours = {"camera": "tab:orange", "cloud": "tab:blue"}
for n in names:
    ax.plot(t, [f(r["latest_" + n]) for r in rows], ".", ms=3, color=colours.get(n), label=n + " (newest score)")
    # shade where this modality was unreliable
    for i, r in enumerate(rows[:-1]):
        v = f(r["variance_" + n])
        if r["present_" + n] == "1" and not math.isnan(v) and math.sqrt(v) > 0.05:
            ax.axvspan(t[i], t[i + 1], color=colours.get(n, "grey"), alpha=0.12, lw=0)
ax.plot(t, [f(r["score"]) for r in rows], "-", color="tab:red", lw=2, label="fused I(T)")
ax.plot(t, [f(r["average"]) for r in rows], "-", color="tab:green", lw=1, label="average")
ax.plot(t, [f(r["maximum"]) for r in rows], ":", color="darkred", lw=1, label="max")
ax.axhline(float(rows[0]["threshold"]), color="k", ls="--", lw=1, label="threshold")
ax.set_xlabel("time (s)")
ax.set_ylabel("score")
ax.set_ylim(-0.02, 1.02)
ax.set_title("reliability_fusion demo: shaded = a modality present but unsteady (window std > 0.05)")
ax.legend(loc="lower right", fontsize=8, ncol=2)
fig.tight_layout()
fig.savefig(png, dpi=100)

levels = ["CLEAR", "SLOW", "BRAKE"]
counts = [sum(1 for r in rows if int(r["level"]) == k) for k in range(3)]
latencies = []
for r in rows:
    ages = [f(r["age_" + n]) for n in names if r["present_" + n] == "1"]
    ages = [a for a in ages if not math.isnan(a) and a >= 0]
    if ages:
        latencies.append(min(ages))
with open(summary_path, "w") as s:
    s.write("reliability_fusion demo: %d fusion steps over %.1f s\n" % (len(rows), t[-1]))
    for k in range(3):
        s.write("  %-5s %4d steps (%.0f%%)\n" % (levels[k], counts[k], 100.0 * counts[k] / len(rows)))
    s.write("  detected (I >= threshold): %d steps\n" % sum(1 for r in rows if r["detected"] == "1"))
    for n in names:
        s.write("  %s present in %d steps\n" % (n, sum(1 for r in rows if r["present_" + n] == "1")))
    if latencies:
        s.write("  mean latency from sensor stamp to fused output: %.1f ms (newest present score, %d steps)\n"
                % (1000.0 * sum(latencies) / len(latencies), len(latencies)))
print(open(summary_path).read(), end="")
