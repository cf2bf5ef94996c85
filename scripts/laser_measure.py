# The laser scorer measured on the leg_tracker recordings (see scripts/measure-laser): score_scans
# with its defaults on every recording, and
#   - the demo (people walking around a stationary robot): how the reported person follows
#     someone walking, and a plot of the track over the scans;
#   - negative_2.bag (empty rooms, a moving robot): scans with a person reported above 0.5;
#   - the annotated positive_*_extracted.bag: the share of annotated scans whose reported person
#     is within 0.5 m of an annotated person (two legs within 0.8 m: their midpoint; a leg alone:
#     itself).
# The annotations cover leg_tracker's extraction arc (+-15 degrees, 5 m): the headline figures
# give the scorer that arc as its field of view (fov_min/max_deg, fov_range), as a robot's safety
# field would; figures with the default field (the forward half) and with the whole 270-degree
# scan are printed beside them.
import csv
import glob
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import laser_eval as le  # noqa: E402

ARC = ["--fov-min", str(-le.LABEL_FOV_DEG), "--fov-max", str(le.LABEL_FOV_DEG), "--fov-range", str(le.LABEL_RANGE)]
WHOLE = ["--fov-min", "-180", "--fov-max", "180"]



HELP = """The laser scorer measured on the leg_tracker recordings (see scripts/measure-laser): score_scans
with its defaults on every recording, and
  - the demo (people walking around a stationary robot): how the reported person follows
    someone walking, and a plot of the track over the scans;
  - negative_2.bag (empty rooms, a moving robot): scans with a person reported above 0.5;
  - the annotated positive_*_extracted.bag: the share of annotated scans whose reported person
    is within 0.5 m of an annotated person (two legs within 0.8 m: their midpoint; a leg alone:
    itself).
The annotations cover leg_tracker's extraction arc (+-15 degrees, 5 m): the headline figures
give the scorer that arc as its field of view (fov_min/max_deg, fov_range), as a robot's safety
field would; figures with the default field (the forward half) and with the whole 270-degree
scan are printed beside them.

usage: /usr/bin/python3 scripts/laser_measure.py SCORE_SCANS DATA OUT
       (scripts/measure-laser calls it)"""

def scores(tool, bag, topic, out, name, extra=()):
    rows, _, _ = le.run(tool, bag, topic, os.path.join(out, name), list(extra) + ["--tracks", os.path.join(out, name + "_tracks.csv")])
    return rows


def near_labelled(row, legs):
    if row["detected"] != "1":
        return False
    x, y = float(row["x"]), float(row["y"])
    return any(math.hypot(x - px, y - py) <= 0.5 for px, py, _ in le.label_people(legs))


def positive_bags(data):
    """(number, path) of every annotated positive_N_extracted.bag beside the known ones."""
    folder = os.path.dirname(os.path.join(data, le.POSITIVE))
    out = []
    for path in glob.glob(os.path.join(folder, "positive_*_extracted.bag")):
        k = os.path.basename(path)[len("positive_"):-len("_extracted.bag")]
        if k.isdigit():
            out.append((int(k), path))
    return sorted(out)


def split_of(k, path):
    if not le.in_split(path):
        return "new"
    return "training" if k in le.TRAIN_POSITIVES else "held out" if k in le.HELD_OUT_POSITIVES else "new"


def positives(tool, data, out, extra, tag):
    """Annotated scans whose reported person is near an annotated one, per bag and per split:
    training (the calibration saw it), held out, and new (a bag the split does not name)."""
    lines, totals = [], {}
    for k, bag in positive_bags(data):
        labels = le.read_labels(bag)
        if not labels:
            lines.append("  %s: no annotated /training_scan, skipped" % os.path.basename(bag))
            continue
        rows = scores(tool, bag, "/training_scan", out, "pos%d_%s" % (k, tag), extra)
        good = sum(near_labelled(r, legs) for r, legs in zip(rows, labels))
        split = split_of(k, bag)
        totals.setdefault(split, [0, 0])
        totals[split][0] += good
        totals[split][1] += len(labels)
        lines.append("  positive_%d_extracted.bag (%s): %d of %d annotated scans (%.1f%%)" %
                     (k, split, good, len(labels), 100.0 * good / len(labels)))
    for split in ("training", "held out", "new"):
        if split in totals:
            good, n = totals[split]
            lines.append("  -> %s: %d of %d (%.1f%%)" % (split, good, n, 100.0 * good / n))
    return lines, totals


def laser_topics(bag):
    import rosbag
    with rosbag.Bag(bag) as b:
        return sorted(t for t, info in b.get_type_and_topic_info().topics.items()
                      if info.msg_type == "sensor_msgs/LaserScan")


def negative_runs(data):
    """(bag, topic, split) of every empty-room recording: the split's negative_2.bag by its lasers,
    every laser topic of any other negative_N.bag as new."""
    runs = []
    for bag in sorted(glob.glob(os.path.join(os.path.dirname(os.path.join(data, le.NEGATIVE)), "negative_*.bag"))):
        if le.in_split(bag):
            runs += [(bag, t, "training") for t in le.TRAIN_NEGATIVE_TOPICS]
            runs += [(bag, t, "held out") for t in le.HELD_OUT_NEGATIVE_TOPICS]
        else:
            runs += [(bag, t, "new") for t in laser_topics(bag)]
    return runs


def negatives(tool, data, out, extra, tag):
    lines, total, n_all = [], 0, 0
    for bag, t, split in negative_runs(data):
        name = os.path.basename(bag)[:-4]
        rows = scores(tool, bag, t, out, "%s%s_%s" % (name, t.replace("/", "_"), tag), extra)
        above = [r for r in rows if r["detected"] == "1" and float(r["score"]) > 0.5]
        top = max([float(r["score"]) for r in rows if r["detected"] == "1"], default=0.0)
        lines.append("  %s.bag %s (%s): %d of %d scans with a person above 0.5 (highest score %.2f)" %
                     (name, t, split, len(above), len(rows), top))
        total += len(above)
        n_all += len(rows)
    lines.append("  -> %d of %d scans" % (total, n_all))
    return lines, total


def demo(tool, data, out):
    bag = os.path.join(data, le.DEMO)
    rows = scores(tool, bag, "/scan", out, "demo")
    tracks = le.by_scan(os.path.join(out, "demo_tracks.csv"))
    detected = [i for i, r in enumerate(rows) if r["detected"] == "1"]
    person = {}  # scan -> the person's track row
    for i, ts in tracks.items():
        for t in ts:
            if t["person"] == "1":
                person[i] = t
    ids = [person[i]["id"] for i in detected if i in person]
    runs, last = [], None
    for i in range(len(rows)):
        pid = person[i]["id"] if i in person else None
        if pid is not None and pid == last:
            runs[-1] += 1
        elif pid is not None:
            runs.append(1)
        last = pid
    stamps = np.array([float(r["stamp"]) for r in rows])
    dt = np.median(np.diff(stamps))
    walking = [i for i in detected if i in person and float(person[i]["moved"]) >= 0.2]
    s = np.array([float(rows[i]["score"]) for i in detected])
    lines = ["demo_stationary_simple_environment.bag /scan (%d scans, %.0f s, people walking around a stationary robot):" %
             (len(rows), stamps[-1] - stamps[0]),
             "  a person reported in %d scans (%.1f%%), %d of them walking (legs moved >= 0.2 m in 0.5 s: %.1f%%)" %
             (len(detected), 100.0 * len(detected) / len(rows), len(walking), 100.0 * len(walking) / max(1, len(detected))),
             "  %d different tracks were the person; %d stretches, median %.1f s, longest %.1f s" %
             (len(set(ids)), len(runs), np.median(runs) * dt if runs else 0.0, max(runs, default=0) * dt),
             "  score of the person reported: median %.2f, %.1f%% of the scans above 0.5" %
             (np.median(s) if len(s) else 0.0, 100.0 * (s > 0.5).mean() if len(s) else 0.0)]
    return lines, rows, person, bag


def plot(rows, person, bag, path, window=40.0):
    """Left: the scan points and the reported person's track (one line per track) over the first
    `window` seconds; right: its position and score over the whole recording."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import rosbag
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(15, 6.5), gridspec_kw={"width_ratios": [1.2, 1]})
    t0 = float(rows[0]["stamp"])
    with rosbag.Bag(bag) as b:
        scans = [m for _, m, _ in b.read_messages(topics=["/scan"]) if m.header.stamp.to_sec() - t0 <= window]
    for k, m in enumerate(scans[::10]):
        r = np.array(m.ranges)
        a = m.angle_min + np.arange(len(r)) * m.angle_increment
        ok = np.isfinite(r) & (r > m.range_min) & (r < m.range_max)
        ax.plot(r[ok] * np.cos(a[ok]), r[ok] * np.sin(a[ok]), ".", ms=1, color="0.7",
                label="scan points (every 10th scan)" if k == 0 else None)
    pts = [(float(r["stamp"]) - t0, float(r["x"]), float(r["y"]), float(r["score"]), person[i]["id"])
           for i, r in enumerate(rows) if r["detected"] == "1" and i in person]
    cmap = plt.get_cmap("tab10")
    ids = []
    for t, x, y, _, pid in pts:
        if t <= window and pid not in ids:
            ids.append(pid)
    for n, pid in enumerate(ids):
        xy = np.array([(x, y) for t, x, y, _, p in pts if p == pid and t <= window])
        ax.plot(xy[:, 0], xy[:, 1], "-", lw=1.5, color=cmap(n % 10))
        ax.plot(xy[0, 0], xy[0, 1], "o", ms=4, color=cmap(n % 10))
    ax.plot(0, 0, "k^", ms=9, label="laser")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, the laser's frame)")
    ax.set_ylabel("y (m)")
    ax.set_title("The reported person, first %.0f s (a colour per track, o: its start)" % window)
    ax.legend(loc="upper right", fontsize=8)
    if pts:
        t, x, y, sc, _ = map(np.array, zip(*pts))
        bx.plot(t, x, ".", ms=2, label="x (m)")
        bx.plot(t, y, ".", ms=2, label="y (m)")
        cx = bx.twinx()
        cx.plot(t, sc, ".", ms=2, color="C3", label="score")
        cx.set_ylim(0, 1)
        cx.set_ylabel("score", color="C3")
    bx.set_xlabel("time (s)")
    bx.set_ylabel("position (m)")
    bx.set_title("Position and score of the reported person")
    bx.legend(loc="upper left", fontsize=8)
    bx.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main():
    le.usage_or_exit(HELP, 3)
    tool, data, out = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(out, exist_ok=True)
    report = ["Laser scorer on the leg_tracker recordings (score_scans defaults; model fitted on positives %s and"
              " negative_2 %s)" % (",".join(map(str, le.TRAIN_POSITIVES)), " ".join(le.TRAIN_NEGATIVE_TOPICS)), ""]
    if os.path.exists(os.path.join(data, le.DEMO)):
        lines, rows, person, bag = demo(tool, data, out)
        png = os.path.join(out, "laser_demo_track.png")
        plot(rows, person, bag, png)
        report += lines + ["  plot: %s" % png, ""]
    for title, extra, tag in (("field of view = the annotated arc (+-15 degrees, 5 m)", ARC, "arc"),
                              ("field of view = the default (the forward half, +-90 degrees, 10 m)", [], "default"),
                              ("field of view = the whole scan", WHOLE, "full")):
        report.append("Empty rooms, %s:" % title)
        report += negatives(tool, data, out, extra, tag)[0]
        report.append("Annotated people (tracked person within 0.5 m of an annotated person), %s:" % title)
        report += positives(tool, data, out, extra, tag)[0]
        report.append("")
    text = "\n".join(report)
    print(text)
    open(os.path.join(out, "laser_measurements.txt"), "w").write(text + "\n")


if __name__ == "__main__":
    main()
