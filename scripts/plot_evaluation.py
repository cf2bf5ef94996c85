#!/usr/bin/python3
"""Score-transition figures like the thesis' Figures 5-8 from the traces of `evaluate --traces DIR`,
and the step response of every method on the robot scenario suite (docs/method.md sections 7-8).

Usage: /usr/bin/python3 scripts/plot_evaluation.py TRACES_DIR OUT_DIR
       /usr/bin/python3 scripts/plot_evaluation.py --real LABEL TRACES_DIR OUT_DIR

Reads TRACES_DIR/index.csv and the per-configuration CSVs (frame,modality1,simulated,truth,fused,
fused_q,average,max,robot; empty = missing) and writes to OUT_DIR:
  fig5_pattern1.png    pattern 1, theta 0.75, prior (0.5, 0.05), W 5: six conditions
  fig6_pattern2.png    pattern 2, same parameters: six conditions
  fig7_thresholds.png  theta 0.65 / 0.75 / 0.85 for two conditions
  fig8_windows.png     W 5 / 10 for two conditions
  fig10_step_response.png  (when TRACES_DIR has scenario_steps.csv, scenario_inputs.csv and
                       scenario_phases.csv) the fused score and the level of every method over the
                       robot scenario suite, one seed, with the sensors' scores on top
With --real LABEL (traces of a run on a real modality-1 trace, LABEL names it in the legend) only
  fig9_real_pattern1.png   the six conditions of fig5 on the real trace, with its stable part marked
Colours as in the thesis: simulated modality blue, modality 1 orange, average green, max dotted red,
the method (q = 0) solid red; the method with process noise dashed purple; the robot mode thin black.
Yellow: phases where the simulated modality is unreliable (sigma = h). Green strip under the axis:
ground-truth positive frames. Levels: CLEAR green, SLOW yellow, BRAKE red.
Uses Debian's matplotlib (run with /usr/bin/python3).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PHASE = 140


def load_index(directory):
    with open(os.path.join(directory, "index.csv")) as f:
        return list(csv.DictReader(f))


def find(index, pattern, means, stds, theta, window, prior):
    for row in index:
        if (int(row["pattern"]) == pattern and row["mu_s"] == means and row["sigma_s"] == stds
                and math.isclose(float(row["theta"]), theta) and int(row["window"]) == window
                and math.isclose(float(row["prior_mean"]), prior)):
            return row
    raise SystemExit("plot_evaluation: no trace for p=%d %s/%s theta=%.2f W=%d prior=%.2f (run evaluate "
                     "with the full grid)" % (pattern, means, stds, theta, window, prior))


def load_trace(directory, row):
    columns = {}
    with open(os.path.join(directory, row["file"])) as f:
        for r in csv.DictReader(f):
            for k, v in r.items():
                columns.setdefault(k, []).append(float(v) if v != "" else math.nan)
    return columns


def panel(ax, directory, row, letter, modality1_label="modality 1 (RGB-like)", mark_stable=False):
    t = load_trace(directory, row)
    frames = t["frame"]
    theta = float(row["theta"])
    for k, s in enumerate(row["sigma_s"]):
        if s == "h":
            ax.axvspan(k * PHASE, (k + 1) * PHASE, color="gold", alpha=0.25, lw=0)
    for k in range(1, 4):
        ax.axvline(k * PHASE, color="0.75", lw=0.6)
    positive = [f for f, v in zip(frames, t["truth"]) if v == 1]
    ax.vlines(positive, -0.07, -0.02, color="tab:green", lw=0.8, alpha=0.6)
    ax.plot(frames, t["simulated"], color="tab:blue", lw=0.7, label="simulated modality")
    if mark_stable:
        ax.axvline(int(row["stable_from"]), color="tab:orange", lw=1.0, ls="-.", label="modality 1 stable from (label)")
    ax.plot(frames, t["modality1"], color="tab:orange", lw=0.9, label=modality1_label)
    ax.plot(frames, t["average"], color="tab:green", lw=0.8, label="average")
    ax.plot(frames, t["max"], color="red", lw=0.8, ls=":", label="max")
    ax.plot(frames, t["fused"], color="red", lw=1.6, label="ours (q = 0)")
    ax.plot(frames, t["fused_q"], color="purple", lw=1.2, ls="--", label="ours (q = %s)" % row["process_noise"])
    if "robot" in t:
        ax.plot(frames, t["robot"], color="black", lw=0.8, label="robot mode")
    ax.axhline(theta, color="black", lw=0.8, ls="--", label="threshold")
    ax.set_xlim(0, len(frames) - 1)
    ax.set_ylim(-0.08, 1.05)
    ax.set_title("(%s) p = %s, mu_s = %s, sigma_s = %s, theta = %.2f, W = %s, mu_p = %s"
                 % (letter, row["pattern"], row["mu_s"], row["sigma_s"], theta, row["window"],
                    row["prior_mean"].rstrip("0").rstrip(".")), fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_xlabel("frame", fontsize=7)
    ax.set_ylabel("score", fontsize=7)


def figure(directory, rows, columns, title, path, **panel_options):
    nrows = (len(rows) + columns - 1) // columns
    fig, axes = plt.subplots(nrows, columns, figsize=(5.2 * columns, 2.5 * nrows + 0.7), squeeze=False)
    for i, row in enumerate(rows):
        panel(axes[i // columns][i % columns], directory, row, "abcdefgh"[i], **panel_options)
    for j in range(len(rows), nrows * columns):
        axes[j // columns][j % columns].axis("off")
    height = 2.5 * nrows + 0.7
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.suptitle(title, fontsize=9, y=1 - 0.08 / height, va="top")
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 1 - 0.3 / height), ncol=8, fontsize=7,
               frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.55 / height))
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print("plot_evaluation: wrote %s" % path)


# ---------------------------------------------------------------- the scenario suite

LEVEL_COLOURS = {"clear": "tab:green", "slow": "gold", "brake": "tab:red"}
SCENARIO_METHODS = [("robot", "robot mode"), ("thesis", "thesis mode (q = 0)"), ("thesis_q", "thesis mode (q = %s)"),
                    ("thesis_fix", "thesis mode, not detected = 0, q = 1e-4"), ("average", "average"),
                    ("max", "max")]


def load_scenario(directory):
    """(phases, steps, inputs): phases [(name, start, end)], steps {column: [values]} (scores as floats,
    NaN when empty; levels as text), inputs [(stamp, modality, detected, score or None)]."""
    with open(os.path.join(directory, "scenario_phases.csv")) as f:
        phases = [(r["name"], float(r["start"]), float(r["end"])) for r in csv.DictReader(f)]
    steps = {}
    with open(os.path.join(directory, "scenario_steps.csv")) as f:
        for r in csv.DictReader(f):
            for k, v in r.items():
                if k == "phase" or k.endswith("_level"):
                    steps.setdefault(k, []).append(v)
                else:
                    steps.setdefault(k, []).append(float(v) if v != "" else math.nan)
    with open(os.path.join(directory, "scenario_inputs.csv")) as f:
        inputs = [(float(r["stamp"]), r["modality"], r["detected"] == "1",
                   float(r["score"]) if r["score"] != "" else None) for r in csv.DictReader(f)]
    return phases, steps, inputs


def level_runs(stamps, levels, step):
    """Runs of equal levels as [(start, end, level)]; each step covers [stamp - step, stamp)."""
    runs = []
    for t, level in zip(stamps, levels):
        if runs and runs[-1][2] == level:
            runs[-1][1] = t
        else:
            runs.append([t - step, t, level])
    return [tuple(r) for r in runs]


def step_response(directory, path, q="q"):
    """The step-response figure; q: the process noise of the thesis mode with noise (for its title)."""
    phases, steps, inputs = load_scenario(directory)
    stamps = steps["stamp"]
    dt = stamps[1] - stamps[0] if len(stamps) > 1 else 1.0
    methods = [(k, label) for k, label in SCENARIO_METHODS if k in steps]
    fig, axes = plt.subplots(len(methods) + 1, 1, figsize=(11, 1.55 * (len(methods) + 1) + 0.8), sharex=True)
    top = axes[0]
    for modality, colour in (("camera", "tab:orange"), ("cloud", "tab:blue")):
        seen = [(t, s) for t, m, d, s in inputs if m == modality and d]
        blind = [t for t, m, d, s in inputs if m == modality and not d]
        top.plot([t for t, _ in seen], [s for _, s in seen], ".", ms=2.5, color=colour, label="%s score" % modality)
        top.plot(blind, [-0.06 if modality == "camera" else -0.12] * len(blind), "|", ms=3, color=colour,
                 label="%s: not detected" % modality)
    top.set_ylim(-0.18, 1.05)
    top.set_ylabel("sensors", fontsize=7)
    top.legend(loc="upper right", ncol=4, fontsize=6, frameon=False, bbox_to_anchor=(1.0, 1.32))
    for name, start, end in phases:
        top.text((start + end) / 2, 1.07, name, ha="center", va="bottom", fontsize=6.5)
    for ax, (key, label) in zip(axes[1:], methods):
        for start, end, level in level_runs(stamps, steps[key + "_level"], dt):
            ax.axvspan(start, end, ymin=0.0, ymax=0.07, color=LEVEL_COLOURS.get(level, "0.5"), lw=0)
        ax.plot(stamps, steps[key], color="black", lw=0.9)
        ax.set_ylim(-0.09, 1.05)
        ax.set_ylabel("score", fontsize=7)
        title = label % q if "%s" in label else label
        ax.set_title(title, fontsize=7.5, loc="left", pad=2)
    for ax in axes:
        for _, start, _ in phases[1:]:
            ax.axvline(start, color="0.6", lw=0.6)
        for y in (0.3, 0.7):
            if ax is not top:
                ax.axhline(y, color="0.4", lw=0.6, ls="--")
        ax.tick_params(labelsize=7)
    axes[-1].set_xlim(0, phases[-1][2] if phases else stamps[-1])
    axes[-1].set_xlabel("time (s); strip under each axis: the level (CLEAR green, SLOW yellow, BRAKE red); dashed: "
                        "slow 0.3 and brake 0.7", fontsize=7)
    fig.tight_layout(h_pad=0.6)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print("plot_evaluation: wrote %s" % path)


def main():
    args = sys.argv[1:]
    real = None
    if len(args) == 4 and args[0] == "--real":
        real = args[1]
        args = args[2:]
    if len(args) != 2:
        raise SystemExit(__doc__)
    directory, out = args
    os.makedirs(out, exist_ok=True)
    index = load_index(directory)
    base = dict(theta=0.75, window=5, prior=0.5)
    conditions = [("mhhh", "hhhh"), ("mhhh", "mmmm"), ("lmhh", "hmmm"), ("lmhh", "hmll"), ("llhh", "hhll"),
                  ("llll", "hhhh")]
    if real is not None:
        rows = [find(index, 1, m, s, **base) for m, s in conditions]
        figure(directory, rows, 2, "Pattern 1 (theta = 0.75, prior (0.5, 0.05), W = 5), first seed; modality 1: %s, "
               "stable from frame %s" % (real, rows[0]["stable_from"]), os.path.join(out, "fig9_real_pattern1.png"),
               modality1_label="modality 1 (%s)" % real, mark_stable=True)
        return
    figure(directory, [find(index, 1, m, s, **base) for m, s in conditions], 2,
           "Pattern 1 (theta = 0.75, prior (0.5, 0.05), W = 5), first seed", os.path.join(out, "fig5_pattern1.png"))
    conditions2 = [("mhhh", "hhhh"), ("mhhh", "mlll"), ("lmhh", "hmmm"), ("lmhh", "hmll"), ("llhh", "hhll"),
                   ("llmm", "mmmm")]
    figure(directory, [find(index, 2, m, s, **base) for m, s in conditions2], 2,
           "Pattern 2 (theta = 0.75, prior (0.5, 0.05), W = 5), first seed", os.path.join(out, "fig6_pattern2.png"))
    rows = [find(index, 2, "lmhh", "hmll", theta, 5, 0.5) for theta in (0.65, 0.75, 0.85)]
    rows += [find(index, 1, "llhh", "hhll", theta, 5, 0.5) for theta in (0.65, 0.75, 0.85)]
    figure(directory, rows, 3, "Thresholds 0.65 / 0.75 / 0.85 (prior (0.5, 0.05), W = 5), first seed",
           os.path.join(out, "fig7_thresholds.png"))
    rows = [find(index, 1, "lmhh", "hmmm", 0.75, w, 0.5) for w in (5, 10)]
    rows += [find(index, 1, "llhh", "hhll", 0.75, w, 0.5) for w in (5, 10)]
    figure(directory, rows, 2, "Windows W = 5 / 10 (theta = 0.75, prior (0.5, 0.05)), first seed",
           os.path.join(out, "fig8_windows.png"))
    if os.path.exists(os.path.join(directory, "scenario_steps.csv")):
        step_response(directory, os.path.join(out, "fig10_step_response.png"), index[0]["process_noise"])


if __name__ == "__main__":
    main()
