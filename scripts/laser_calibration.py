# The laser scorer's leg model, fitted on the leg_tracker recordings (see scripts/calibrate-laser):
#   1. leg weights: a class-balanced, L2-regularised logistic regression of the segment terms
#      (score_scans --segments: legFeatureVector) of labelled legs against every segment of the
#      empty-room scans;
#   2. pair and single weights: the same regression of the person candidates (score_scans
#      --people, with the leg weights of step 1) that are labelled people against every candidate
#      of the empty rooms, so that a score is P(person | candidate) at equal priors;
#   3. track weights: a logistic regression, at the natural frequencies of the training
#      recordings, of the confirmed tracks (score_scans --tracks: smoothed candidate logit S,
#      distance moved M) that follow a labelled person against those of the empty rooms: the
#      score the scorer reports;
#   4. the reliability tables of the reported score and of the candidates, on the training and
#      the held-out recordings.
# Deterministic (Newton iterations from zero): the same data give the same numbers.
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import laser_eval as le  # noqa: E402

L2 = 1e-3  # ridge on the standardised weights (the bias is free)



HELP = """The laser scorer's leg model, fitted on the leg_tracker recordings (see scripts/calibrate-laser):
  1. leg weights: a class-balanced, L2-regularised logistic regression of the segment terms
     (score_scans --segments: legFeatureVector) of labelled legs against every segment of the
     empty-room scans;
  2. pair and single weights: the same regression of the person candidates (score_scans
     --people, with the leg weights of step 1) that are labelled people against every candidate
     of the empty rooms, so that a score is P(person | candidate) at equal priors;
  3. track weights: a logistic regression, at the natural frequencies of the training
     recordings, of the confirmed tracks (score_scans --tracks: smoothed candidate logit S,
     distance moved M) that follow a labelled person against those of the empty rooms: the
     score the scorer reports;
  4. the reliability tables of the reported score and of the candidates, on the training and
     the held-out recordings.
Deterministic (Newton iterations from zero): the same data give the same numbers.

usage: /usr/bin/python3 scripts/laser_calibration.py SCORE_SCANS DATA OUT REPO INSTALL(0|1)
       (scripts/calibrate-laser calls it)"""

def fit_logistic(X, y, standardise=True, balanced=True, iterations=60):
    """Logistic regression by Newton's method, classes weighted to equal priors when balanced;
    returns weights for X's columns."""
    X, y = np.asarray(X, float), np.asarray(y, float)
    n_pos, n_neg = y.sum(), (1 - y).sum()
    w = np.where(y > 0, 0.5 * len(y) / n_pos, 0.5 * len(y) / n_neg) if balanced else np.ones(len(y))
    mu, sd = X.mean(0), X.std(0)
    const = sd < 1e-9
    if not standardise:
        mu, sd = np.zeros_like(mu), np.ones_like(sd)
    mu[const], sd[const] = 0.0, 1.0
    Z = (X - mu) / sd
    free = const if standardise else np.zeros(X.shape[1], bool)
    ridge = np.where(free, 0.0, L2 * len(y))
    beta = np.zeros(X.shape[1])
    for _ in range(iterations):
        p = 1 / (1 + np.exp(-np.clip(Z @ beta, -30, 30)))
        g = Z.T @ (w * (y - p)) - ridge * beta
        H = (Z * (w * p * (1 - p))[:, None]).T @ Z + np.diag(ridge) + 1e-9 * np.eye(len(beta))
        step = np.linalg.solve(H, g)
        beta += step
        if np.abs(step).max() < 1e-10:
            break
    weights = beta / sd
    if standardise:
        bias = np.where(const)[0]
        weights[bias[0]] = beta[bias[0]] - np.sum((beta * mu / sd)[~const])
    return weights


def terms(segment):
    return [float(segment["term_%d" % i]) for i in range(14)]


def collect(tool, data, out, model, positives, negative_topics):
    """Scored scans of the given recordings: [(kind, segments, people, tracks, legs, labelled people)]."""
    scans = []
    extra = ["--model", model] if model else []
    runs = [("pos", os.path.join(data, le.POSITIVE % k), "/training_scan", "pos%d" % k) for k in positives]
    runs += [("neg", os.path.join(data, le.NEGATIVE), t, "neg" + t.replace("/", "_")) for t in negative_topics]
    for kind, bag, topic, name in runs:
        prefix = os.path.join(out, name)
        rows, segs, people = le.run(tool, bag, topic, prefix, extra + ["--tracks", prefix + "_tracks.csv"])
        tracks = le.by_scan(prefix + "_tracks.csv")
        labels = le.read_labels(bag) if kind == "pos" else [[]] * len(rows)
        for i, legs in enumerate(labels):
            scans.append((kind, segs.get(i, []), people.get(i, []), tracks.get(i, []), legs, le.label_people(legs)))
    return scans


def leg_samples(scans):
    X, y = [], []
    for kind, segs, _, _, legs, _ in scans:
        matched = le.match_legs(segs, legs) if kind == "pos" else {}
        for s in segs:
            if kind == "neg" or int(s["segment"]) in matched:
                X.append(terms(s))
                y.append(1 if kind == "pos" else 0)
    return np.array(X), np.array(y)


def person_samples(scans, selected_only=False):
    """Rows [pair, pair*meanL, pair*|dL|, pair*d, pair*d^2, single, single*L], labels, scores."""
    X, y, scores = [], [], []
    for kind, segs, people, _, legs, labelled in scans:
        logit = {int(s["segment"]): float(s["leg_logit"]) for s in segs}
        matched = le.match_legs(segs, legs) if kind == "pos" else {}
        for c in people:
            if selected_only and c["selected"] != "1":
                continue
            label = 0 if kind == "neg" else le.candidate_label(c, matched, labelled)
            if label is None:
                continue
            a, b, d = int(c["leg_a"]), int(c["leg_b"]), float(c["separation"])
            if b >= 0:
                la, lb = logit[a], logit[b]
                X.append([1, (la + lb) / 2, abs(la - lb), d, d * d, 0, 0])
            else:
                X.append([0, 0, 0, 0, 0, 1, logit[a]])
            y.append(label)
            scores.append(float(c["score"]))
    return np.array(X), np.array(y), np.array(scores)


def float_literal(x):
    text = "%.6g" % x
    return text + ("f" if "." in text or "e" in text else ".0f")


def track_samples(scans, confirm_scans=3):
    """Rows [1, S, M, S * M] of the confirmed tracks seen in a scan, labels, reported scores."""
    X, y, scores = [], [], []
    for kind, segs, people, tracks, legs, labelled in scans:
        matched = le.match_legs(segs, legs) if kind == "pos" else {}
        for t in tracks:
            if int(t["hits"]) < confirm_scans or int(t["candidate"]) < 0:
                continue
            c = people[int(t["candidate"])]
            label = 0 if kind == "neg" else le.candidate_label(c, matched, labelled)
            if label is None:
                continue
            shape, moved = float(t["shape_logit"]), float(t["moved"])
            X.append([1, shape, moved, shape * moved])
            y.append(label)
            scores.append(float(t["score"]))
    return np.array(X), np.array(y), np.array(scores)


def write_model(path_yaml, path_header, leg, pair, single, track, provenance):
    fmt = lambda v: ", ".join("%.6g" % x for x in v)  # noqa: E731
    with open(path_yaml, "w") as f:
        f.write("# Leg model of the laser scorer (LaserScorerNodelet ~model_file, score_scans --model).\n")
        f.write("# Written by scripts/calibrate-laser %s; rerun it rather than editing.\n" % provenance)
        f.write("# leg_weights multiply legFeatureVector (segment_features.h); a person's logit is\n")
        f.write("# pair: w0 + w1 (La + Lb) / 2 + w2 |La - Lb| + w3 d + w4 d^2, single: v0 + v1 L; a track's\n")
        f.write("# (the score reported): t0 + t1 S + t2 M + t3 S M (S smoothed candidate logit, M metres moved).\n")
        f.write("leg_weights: [%s]\npair_weights: [%s]\nsingle_weights: [%s]\ntrack_weights: [%s]\n" %
                (fmt(leg), fmt(pair), fmt(single), fmt(track)))
    cxx = lambda v: ", ".join(float_literal(x) for x in v)  # noqa: E731
    with open(path_header, "w") as f:
        f.write("// Written by scripts/calibrate-laser %s (the same numbers as config/laser_model.yaml).\n" % provenance)
        f.write("#pragma once\n\nnamespace reliability_fusion\n{\nnamespace leg_model_defaults\n{\n")
        f.write("constexpr float kLegWeights[] = { %s };\n" % cxx(leg))
        f.write("constexpr float kPairWeights[] = { %s };\n" % cxx(pair))
        f.write("constexpr float kSingleWeights[] = { %s };\n" % cxx(single))
        f.write("constexpr float kTrackWeights[] = { %s };\n" % cxx(track))
        f.write("}  // namespace leg_model_defaults\n}  // namespace reliability_fusion\n")


def reliability_table(y, s, title, balanced):
    """Markdown: per score bin, the samples, the labelled people among them, and the share of
    people (with the negatives weighted to equal priors when balanced): what a calibrated score
    should match."""
    n_pos, n_neg = max(1, (y == 1).sum()), max(1, (y == 0).sum())
    if not balanced:
        n_pos = n_neg = 1
    lines = ["%s: %d people, %d from the empty rooms" % (title, (y == 1).sum(), (y == 0).sum()), "",
             "| score | samples | people | empty room | share of people%s | mean score |" %
             (" (equal priors)" if balanced else ""), "|---|---|---|---|---|---|"]
    edges = np.linspace(0, 1, 11)
    for lo, hi in zip(edges[:-1], edges[1:]):
        m = (s >= lo) & ((s < hi) if hi < 1 else (s <= hi))
        pos, neg = ((y == 1) & m).sum(), ((y == 0) & m).sum()
        share = (pos / n_pos) / (pos / n_pos + neg / n_neg) if pos + neg else float("nan")
        lines.append("| %.1f-%.1f | %d | %d | %d | %s | %s |" % (lo, hi, m.sum(), pos, neg,
                     "%.2f" % share if pos + neg else "-", "%.2f" % s[m].mean() if m.any() else "-"))
    lines.append("")
    lines.append("Empty-room samples scored above 0.5: %d of %d; people at or below 0.5: %d of %d." %
                 (((y == 0) & (s > 0.5)).sum(), (y == 0).sum(), ((y == 1) & (s <= 0.5)).sum(), (y == 1).sum()))
    return "\n".join(lines)


def main():
    le.usage_or_exit(HELP, 5)
    tool, data, out, repo, install = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5] == "1"
    os.makedirs(out, exist_ok=True)
    print("1. leg weights from the segments (model-independent terms)")
    train = collect(tool, data, out, None, le.TRAIN_POSITIVES, le.TRAIN_NEGATIVE_TOPICS)
    X, y = leg_samples(train)
    leg = fit_logistic(X, y)
    print("   %d labelled legs, %d empty-room segments" % ((y == 1).sum(), (y == 0).sum()))
    step = os.path.join(out, "leg_model_step.yaml")
    write_model(step, os.path.join(out, "step.h"), leg, [0, 1, 0, 0, 0], [0, 1], [0, 1, 0, 0], "(step 1)")
    print("2. pair and single weights from the candidates (equal priors)")
    train = collect(tool, data, out, step, le.TRAIN_POSITIVES, le.TRAIN_NEGATIVE_TOPICS)
    X, y, _ = person_samples(train)
    w = fit_logistic(X, y, standardise=False)
    pair, single = w[:5], w[5:]
    print("   %d labelled people (%d on two legs), %d empty-room candidates" %
          ((y == 1).sum(), ((y == 1) & (X[:, 0] == 1)).sum(), (y == 0).sum()))
    write_model(step, os.path.join(out, "step.h"), leg, pair, single, [0, 1, 0, 0], "(step 2)")
    print("3. track weights from the confirmed tracks (natural frequencies)")
    train = collect(tool, data, out, step, le.TRAIN_POSITIVES, le.TRAIN_NEGATIVE_TOPICS)
    X, y, _ = track_samples(train)
    track = fit_logistic(X, y, standardise=False, balanced=False)
    print("   %d samples of tracks on labelled people, %d of empty-room tracks" % ((y == 1).sum(), (y == 0).sum()))
    provenance = "from %s: positives %s, negative_2 %s" % (
        "the leg_tracker recordings (BSD-3)", ",".join(map(str, le.TRAIN_POSITIVES)), " ".join(le.TRAIN_NEGATIVE_TOPICS))
    yaml, header = os.path.join(out, "laser_model.yaml"), os.path.join(out, "leg_model_defaults.h")
    write_model(yaml, header, leg, pair, single, track, provenance)
    print("4. reliability")
    report = ["# Laser scorer: calibration and reliability tables", "",
              "Written by `scripts/calibrate-laser DATA_DIR` (the leg_tracker recordings, BSD-3). The model is fitted",
              "on positive_%s_extracted.bag and negative_2.bag %s; positive_%s and negative_2.bag %s are held out." % (
                  ",".join(map(str, le.TRAIN_POSITIVES)), " ".join(le.TRAIN_NEGATIVE_TOPICS),
                  ",".join(map(str, le.HELD_OUT_POSITIVES)), " ".join(le.HELD_OUT_NEGATIVE_TOPICS)),
              "",
              "The score reported (ModalityScore.score, score_scans' `score`) is a track's: P(person | the track's",
              "smoothed candidate score, the distance it moved with the laser's own motion removed), calibrated at",
              "the natural frequencies of the training recordings (about one person track per %d empty-room" %
              max(1, round((y == 0).sum() / max(1, (y == 1).sum()))),
              "track), kept in [0.01, 0.99]. Samples: every scan of every confirmed track (seen at least 3 times)",
              "that follows a labelled person, and of every confirmed track of the empty rooms.",
              "Candidate scores (one scan's shape evidence, used to start and keep tracks) are calibrated at equal",
              "priors of people and empty-room candidates.", ""]
    for name, pos, neg in (("Training", le.TRAIN_POSITIVES, le.TRAIN_NEGATIVE_TOPICS),
                           ("Held out", le.HELD_OUT_POSITIVES, le.HELD_OUT_NEGATIVE_TOPICS)):
        scans = collect(tool, data, out, yaml, pos, neg)
        _, y, s = track_samples(scans)
        report += ["## %s: the reported (track) score" % name, "", reliability_table(y, s, name + ", tracks", False), ""]
        _, y, s = person_samples(scans, selected_only=True)
        report += ["## %s: candidate scores" % name, "", reliability_table(y, s, name + ", candidates", True), ""]
    report += ["## Model", "", "```", open(yaml).read().strip(), "```", ""]
    md = os.path.join(out, "laser_calibration.md")
    open(md, "w").write("\n".join(report))
    print("\n".join(report))
    targets = [(yaml, os.path.join(repo, "config", "laser_model.yaml")),
               (header, os.path.join(repo, "include", "reliability_fusion", "laser", "leg_model_defaults.h")),
               (md, os.path.join(repo, "docs", "laser_calibration.md"))]
    for new, committed in targets:
        same = os.path.exists(committed) and open(new).read() == open(committed).read()
        if install and not same:
            open(committed, "w").write(open(new).read())
            print("installed %s" % committed)
        else:
            print("%s: %s" % (committed, "identical" if same else "DIFFERS (rerun with --install to update)"))


if __name__ == "__main__":
    main()
