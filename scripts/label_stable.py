#!/usr/bin/python3
"""Labels the stable part of a real modality-1 trace (a score_video CSV) for `evaluate`.

Usage: /usr/bin/python3 scripts/label_stable.py [--rule RULE] [--frames N] CSV   prints the first stable frame
       /usr/bin/python3 scripts/label_stable.py --describe [--frames N] CSV      Markdown: every rule, the tracks

The CSV is score_video's output (frame,detected,score,x,y,width,height); only frames 0 .. N-1 are used
(N = 560, the experiment's length, as `evaluate` does). x_t is the score of frame t, 0 when nothing was
detected (detected = 0 or no row). `evaluate` labels one stable part, frames >= FRAME, so the rules
look for one change from unstable to stable:

  changepoint  (default, the one used) the least-squares single mean shift of x_t: the FRAME in 1 .. N-1
               minimising sum_{t < FRAME} (x_t - mean before)^2 + sum_{t >= FRAME} (x_t - mean after)^2
               (the earliest on ties). No parameter. Exit status 1 if the mean after is not higher than
               the mean before (the trace never becomes stable).
  detected     the same change point on the indicator "detected"
  high         the same change point on the indicator "detected and score >= 0.9"
  window30     the first frame from which >= 27 of the next 30 frames are detected with a mean score
               (over the detected ones) >= 0.9
  window60     the same with >= 54 of the next 60 frames
"""
import csv
import sys

THRESHOLD_HIGH = 0.9


def load(path, frames):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            t = int(r["frame"])
            if 0 <= t < frames and r["detected"].strip() == "1":
                rows[t] = (float(r["score"]), tuple(float(r[k]) for k in ("x", "y", "width", "height")))
    detected = [t in rows for t in range(frames)]
    score = [rows[t][0] if t in rows else 0.0 for t in range(frames)]
    boxes = [rows[t][1] if t in rows else None for t in range(frames)]
    return detected, score, boxes


def change_point(series):
    """(frame, mean before, mean after) of the least-squares single mean shift."""
    n = len(series)
    s = [0.0]
    s2 = [0.0]
    for v in series:
        s.append(s[-1] + v)
        s2.append(s2[-1] + v * v)
    best = None
    for tau in range(1, n):
        a, b = s[tau], s[n] - s[tau]
        sse = (s2[tau] - a * a / tau) + (s2[n] - s2[tau] - b * b / (n - tau))
        if best is None or sse < best[0] - 1e-12:
            best = (sse, tau, a / tau, b / (n - tau))
    return best[1], best[2], best[3]


def window_rule(detected, score, length, least_detected, level):
    for t in range(len(detected) - length + 1):
        d = sum(detected[t:t + length])
        if d >= least_detected and sum(score[t:t + length]) / d >= level:
            return t
    return None


def rules(detected, score):
    high = [1.0 if d and v >= THRESHOLD_HIGH else 0.0 for d, v in zip(detected, score)]
    return [
        ("changepoint", "least-squares mean shift of the score (0 when not detected) - **used**",
         change_point(score)),
        ("detected", "least-squares mean shift of the indicator 'detected'",
         change_point([1.0 if d else 0.0 for d in detected])),
        ("high", "least-squares mean shift of the indicator 'detected and score >= 0.9'", change_point(high)),
        ("window30", "first frame with >= 27 of the next 30 frames detected, mean score >= 0.9",
         (window_rule(detected, score, 30, 27, THRESHOLD_HIGH), None, None)),
        ("window60", "first frame with >= 54 of the next 60 frames detected, mean score >= 0.9",
         (window_rule(detected, score, 60, 54, THRESHOLD_HIGH), None, None)),
    ]


def iou(a, b):
    ix = max(0.0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    i = ix * iy
    return i / (a[2] * a[3] + b[2] * b[3] - i)


def tracks(detected, score, boxes, gap=11, least_iou=0.1):
    """Runs of detections whose boxes overlap (IoU >= 0.1) across gaps of at most 10 missing frames
    (score_video's --lost-frames): a proxy for the track the scorer follows. It cannot see identity
    switches where two pedestrians cross (their boxes overlap)."""
    out = []
    for t, d in enumerate(detected):
        if not d:
            continue
        if out and t - out[-1]["end"] <= gap and iou(boxes[t], boxes[out[-1]["end"]]) >= least_iou:
            out[-1]["end"] = t
            out[-1]["n"] += 1
            out[-1]["sum"] += score[t]
        else:
            out.append(dict(start=t, end=t, n=1, sum=score[t]))
    return out


def stats(detected, score, lo, hi):
    n = hi - lo
    if n <= 0:
        return "-", "-"
    return "%.2f" % (sum(detected[lo:hi]) / n), "%.2f" % (sum(score[lo:hi]) / n)


def describe(path, frames):
    detected, score, boxes = load(path, frames)
    print("| Rule | Stable from | Stable frames | Detected before / after | Mean score (0 if missing) before / after |")
    print("|---|---|---|---|---|")
    for name, text, (t, _, _) in rules(detected, score):
        if t is None:
            print("| `%s`: %s | never | 0 | - | - |" % (name, text))
            continue
        d0, m0 = stats(detected, score, 0, t)
        d1, m1 = stats(detected, score, t, frames)
        print("| `%s`: %s | %d | %d | %s / %s | %s / %s |" % (name, text, t, frames - t, d0, d1, m0, m1))
    print()
    print("Tracks of frames 0-%d (runs of detections whose boxes overlap, IoU >= 0.1, across at most 10 "
          "missing frames; box x, y, width, height in pixels of the 768x576 frame):" % (frames - 1))
    print()
    print("| Frames | Detected | Mean score | First box | Last box |")
    print("|---|---|---|---|---|")
    for k in tracks(detected, score, boxes):
        b0, b1 = boxes[k["start"]], boxes[k["end"]]
        print("| %d-%d | %d | %.2f | %s | %s |" % (k["start"], k["end"], k["n"], k["sum"] / k["n"],
                                                 ", ".join("%.0f" % v for v in b0), ", ".join("%.0f" % v for v in b1)))


def main():
    args = sys.argv[1:]
    rule, frames, describe_only = "changepoint", 560, False
    paths = []
    while args:
        a = args.pop(0)
        if a == "--rule" and args:
            rule = args.pop(0)
        elif a == "--frames" and args:
            frames = int(args.pop(0))
        elif a == "--describe":
            describe_only = True
        elif a in ("-h", "--help"):
            print(__doc__)
            return 0
        else:
            paths.append(a)
    if len(paths) != 1 or frames < 2:
        sys.stderr.write(__doc__)
        return 2
    if describe_only:
        describe(paths[0], frames)
        return 0
    detected, score, _ = load(paths[0], frames)
    found = dict((name, value) for name, _, value in rules(detected, score))
    if rule not in found:
        sys.stderr.write("label_stable: unknown rule '%s'\n" % rule)
        return 2
    t, before, after = found[rule]
    if t is None or (before is not None and after <= before):
        sys.stderr.write("label_stable: %s: the trace never becomes stable by rule '%s'\n" % (paths[0], rule))
        return 1
    print(t)
    return 0


if __name__ == "__main__":
    sys.exit(main())
