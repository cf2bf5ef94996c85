#!/usr/bin/python3
"""Helpers of scripts/bench-pipeline.

  bench_pipeline.py snapshot PID...        CPU ticks of PID and all its descendants (JSON on stdout),
                                           from /proc/PID/stat: found by parent id, never by name
  bench_pipeline.py report --bag BAG RUN_DIR...
                                           the table per layout (runs of one layout are pooled)

A run directory holds events.csv (scripts/bench_recorder.py), cpu_before.json, cpu_after.json,
load_before, load_after (copies of /proc/loadavg) and layout (manager or nodes)."""
import argparse
import collections
import json
import os
import re
import sys

TOPICS = {"camera": "/camera/image_raw", "cloud": "/lidar/points", "laser": "/scan"}
# what runs the pipeline (the rest is the benchmark's own: master, rosout, recorder)
OVERHEAD = ("master", "rosmaster", "roslaunch", "rosout", "bench_recorder")


def process_name(pid, cmdline):
    """The ROS name roslaunch gave the process (from its __log argument), else its program."""
    for arg in cmdline:
        if arg.startswith("__log:="):
            base = re.sub(r"(-\d+)?\.log$", "", os.path.basename(arg[len("__log:="):]))
            return base.replace("-", "/")
    for arg in cmdline[:3]:
        b = os.path.basename(arg)
        if b in ("rosmaster", "roslaunch"):
            return b
    return os.path.basename(cmdline[0]) if cmdline else str(pid)


def snapshot(roots):
    parents, stats = {}, {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                stat = f.read()
            with open("/proc/%s/cmdline" % entry, "rb") as f:
                cmdline = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()  # after "pid (comm) ": state, ppid, ...
        pid = int(entry)
        parents[pid] = int(fields[1])
        stats[pid] = {"ticks": int(fields[11]) + int(fields[12]), "start": int(fields[19]),
                      "name": process_name(pid, cmdline), "program": os.path.basename(cmdline[0]) if cmdline else ""}
    keep = set(roots)
    changed = True
    while changed:
        changed = False
        for pid, parent in parents.items():
            if parent in keep and pid not in keep:
                keep.add(pid)
                changed = True
    return {"clock_ticks": os.sysconf("SC_CLK_TCK"),
            "processes": {str(p): stats[p] for p in sorted(keep) if p in stats}}


def percentile(values, q):
    if not values:
        return float("nan")
    v = sorted(values)
    k = (len(v) - 1) * q / 100.0
    lo = int(k)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def read_events(path):
    """The events, and rosbag play's schedule: wall = sim + offset, the smallest WALL - SIM of the
    /clock messages after the first half second (play publishes its first clock before it starts
    its schedule), and how late each clock message was against it (ms)."""
    clocks = []
    scores = collections.defaultdict(list)  # modality -> [(stamp, wall, detected)]
    fused = []  # (wall, stamp, {modality: (new, age)})
    diagnostics = {}  # the camera scorer's newest values
    for line in open(path):
        p = line.rstrip("\n").split(",")
        if p[0] == "clock":
            clocks.append((float(p[2]), float(p[1]) - float(p[2])))
        elif p[0] == "score":
            scores[p[1]].append((float(p[3]), float(p[2]), p[4] == "1"))
        elif p[0] == "fused":
            states = {}
            for s in p[4:]:
                name, new, age = s.split(":")
                states[name] = (int(new), float(age))
            fused.append((float(p[1]), float(p[2]), states))
        elif p[0] == "diag":
            diagnostics = dict(kv.split("=", 1) for kv in ",".join(p[3:]).split(";") if "=" in kv)
    steady = [o for sim, o in clocks if sim > clocks[0][0] + 0.5] if clocks else []
    offset = min(steady) if steady else float("nan")
    return offset, scores, fused, [1e3 * (o - offset) for o in steady], diagnostics


def latencies(offset, scores, fused):
    """Sensor stamp -> score, and sensor stamp -> the FusedScore whose step fused it (the step whose
    ModalityState.new_scores > 0 and whose newest stamp, stamp - age, covers the score's)."""
    out = {}
    fused = sorted(fused, key=lambda f: f[1])
    for m, items in scores.items():
        items = sorted(items)
        to_score = [1e3 * (wall - (offset + stamp)) for stamp, wall, _ in items]
        to_fused, mismatched, i = [], 0, 0
        for wall, step_stamp, states in fused:
            if m not in states or states[m][0] == 0:
                continue
            newest = step_stamp - states[m][1]
            taken = 0
            while i < len(items) and items[i][0] <= newest + 1e-4:
                to_fused.append(1e3 * (wall - (offset + items[i][0])))
                i += 1
                taken += 1
            mismatched += taken != states[m][0]
        out[m] = {"to_score": to_score, "to_fused": to_fused, "unfused": len(items) - i, "mismatched": mismatched}
    return out


def people_phase(items, start, seconds):
    """make_demo_bag's person is in view from 1/4 to 3/4 of the bag: how soon after 1/4 the first
    detected score is stamped (s), and the share of detected scores in that half."""
    begin, end = start + 0.25 * seconds, start + 0.75 * seconds
    inside = [d for stamp, _, d in items if begin <= stamp < end]
    first = min((stamp for stamp, _, d in items if d and stamp >= begin), default=float("nan"))
    return first - begin, (sum(inside) / len(inside) if inside else float("nan"))


def cpu(run):
    before = json.load(open(os.path.join(run, "cpu_before.json")))
    after = json.load(open(os.path.join(run, "cpu_after.json")))
    seconds = float(open(os.path.join(run, "seconds")).read())
    hz = after["clock_ticks"]
    out = {}
    for pid, a in after["processes"].items():
        b = before["processes"].get(pid)
        if b and b["start"] == a["start"]:
            out[a["name"]] = 100.0 * (a["ticks"] - b["ticks"]) / hz / seconds
    return out


def bag_counts(bag):
    import rosbag  # Debian's python3-rosbag
    with rosbag.Bag(bag) as b:
        info = b.get_type_and_topic_info().topics
        start = b.get_start_time()
    return {m: info[t].message_count for m, t in TOPICS.items() if t in info}, start


def fmt(values):
    return " / ".join("%.1f" % percentile(values, q) for q in (50, 95, 99)) + " / %.1f" % (max(values) if values else float("nan"))


def report(args):
    counts, start = bag_counts(args.bag)
    layouts = collections.OrderedDict()
    for run in args.runs:
        layout = open(os.path.join(run, "layout")).read().strip()
        layouts.setdefault(layout, []).append(run)
    summary = {}
    for layout, runs in layouts.items():
        pooled = collections.defaultdict(lambda: collections.defaultdict(list))
        cpus = collections.defaultdict(list)
        loads, steps, play_lag = [], [], []
        found = collections.defaultdict(list)
        camera_diag = []
        for run in runs:
            offset, scores, fused, lag, diagnostics = read_events(os.path.join(run, "events.csv"))
            camera_diag.append(diagnostics)
            steps.append(len(fused))
            play_lag += lag
            seconds = float(open(os.path.join(run, "seconds")).read())
            for m, items in scores.items():
                found[m].append(people_phase(items, start, seconds))
            for m, r in latencies(offset, scores, fused).items():
                for k, v in r.items():
                    pooled[m][k] += v if isinstance(v, list) else [v]
            for name, c in cpu(run).items():
                cpus[name].append(c)
            loads.append(open(os.path.join(run, "load_before")).read().split()[0] + " -> " +
                         open(os.path.join(run, "load_after")).read().split()[0])
        n = len(runs)
        title = {"manager": "one shared manager (launch/pipeline.launch)",
                 "nodes": "separate nodes (bench/pipeline_nodes.launch)",
                 "sync": "one shared manager, the camera's whole-frame pass in the image callback (before issue 15)"}
        print("\n%s (%d run%s; load average 1 min before -> after each run: %s)" %
              (title.get(layout, layout), n, "s" if n > 1 else "", ", ".join(loads)))
        print("| modality | frames in | scores out | dropped | sensor -> score ms p50 / p95 / p99 / max "
              "| sensor -> FusedScore ms p50 / p95 / p99 / max | person found after (s) | detected while in view |")
        print("|---|---|---|---|---|---|---|---|")
        for m in sorted(pooled, key=lambda x: list(TOPICS).index(x) if x in TOPICS else 9):
            frames = counts.get(m, 0) * n
            out = len(pooled[m]["to_score"])
            after = " / ".join("%.2f" % f[0] for f in found[m])
            share = sum(f[1] for f in found[m]) / len(found[m])
            print("| %s | %d | %d | %.1f%% | %s | %s | %s | %.0f%% |" %
                  (m, frames, out, 100.0 * (1 - out / frames) if frames else 0.0, fmt(pooled[m]["to_score"]),
                   fmt(pooled[m]["to_fused"]), after, 100.0 * share))
            summary.setdefault(layout, {})[m] = (percentile(pooled[m]["to_score"], 99), percentile(pooled[m]["to_fused"], 99))
            if sum(pooled[m]["mismatched"]) or sum(pooled[m]["unfused"]) > n:
                print("|   (%s: %d scores never fused, %d steps whose new_scores disagreed) | | | | | | | |" %
                      (m, sum(pooled[m]["unfused"]), sum(pooled[m]["mismatched"])))
        print("camera scorer (diagnostics at the end of each run): whole-frame scans %s, longest image callback %s ms, "
              "newest scan %s ms" % (" / ".join(d.get("full scans", "?") for d in camera_diag),
                                     " / ".join(d.get("processing max (ms)", "?") for d in camera_diag),
                                     " / ".join(d.get("full scan (ms)", "?") for d in camera_diag)))
        print("FusedScore messages per run: %s; rosbag play's clock behind its schedule p50 / p99 / max: "
              "%.1f / %.1f / %.1f ms" % (", ".join(str(s) for s in steps), percentile(play_lag, 50),
                                         percentile(play_lag, 99), max(play_lag) if play_lag else float("nan")))
        total = 0.0
        print("| process | CPU (% of one core, mean of the runs) |")
        print("|---|---|")
        for name in sorted(cpus, key=lambda k: -sum(cpus[k])):
            c = sum(cpus[name]) / len(cpus[name])
            if name not in OVERHEAD:
                total += c
            print("| %s | %.1f |" % (name, c))
        print("| **pipeline total** (without roslaunch, master, rosout, recorder) | **%.1f** |" % total)
        summary.setdefault(layout, {})["cpu"] = total
    if "manager" in summary and "nodes" in summary:
        a, b = summary["manager"], summary["nodes"]
        print("\nseparate nodes / shared manager: CPU %.2fx" % (b["cpu"] / a["cpu"] if a["cpu"] else float("nan")), end="")
        for m in a:
            if m != "cpu" and m in b:
                print(", %s p99 to score %.2fx, to FusedScore %.2fx" % (m, b[m][0] / a[m][0], b[m][1] / a[m][1]), end="")
        print()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    s = sub.add_parser("snapshot")
    s.add_argument("pids", type=int, nargs="+")
    r = sub.add_parser("report")
    r.add_argument("--bag", required=True)
    r.add_argument("runs", nargs="+")
    args = parser.parse_args()
    if args.command == "snapshot":
        json.dump(snapshot(args.pids), sys.stdout)
    else:
        report(args)


if __name__ == "__main__":
    main()
