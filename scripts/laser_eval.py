# Shared by scripts/calibrate-laser and scripts/measure-laser: the leg_tracker recordings (BSD-3)
# in a data folder given on the command line, score_scans runs on them, their labels, and the
# matching of labelled legs to segments and people. Run with /usr/bin/python3 (rosbag).
import csv
import math
import os
import subprocess
import sys

POSITIVE = "training_scans_res0.33/positive_%d_extracted.bag"
NEGATIVE = "training_scans_res0.33/negative_2.bag"
DEMO = "demos/demo_stationary_simple_environment.bag"
# The split: the calibration sees the first group, the measurement reports the held-out group.
TRAIN_POSITIVES = [1, 2, 3, 6]
HELD_OUT_POSITIVES = [4, 7]
TRAIN_NEGATIVE_TOPICS = ["/left_scan", "/right_scan"]
HELD_OUT_NEGATIVE_TOPICS = ["/rear_scan"]
# The split's recordings by their content (the first 16 hex digits of the file's SHA-1): a bag of
# the same name but other content is a recording the split does not know ("new").
SPLIT_SHA1 = {"positive_1_extracted.bag": "87cd2baa61c6916f", "positive_2_extracted.bag": "06ef527a738bfbea",
              "positive_3_extracted.bag": "f5d58a3e4a5161f0", "positive_4_extracted.bag": "53780fe179fbbddb",
              "positive_6_extracted.bag": "17f17fd95d84449f", "positive_7_extracted.bag": "933ff366d477f06b",
              "negative_2.bag": "c1ffa93bb4a17317"}


def in_split(path):
    """Is this bag one of the split's recordings (same name and content)?"""
    import hashlib
    want = SPLIT_SHA1.get(os.path.basename(path))
    if want is None:
        return False
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:16] == want
# The extraction arc of the labels (leg_tracker's extract_positive_training_clusters launch file):
# every scan cluster within +-15 degrees and 5 m of the laser was labelled a leg.
LABEL_FOV_DEG = 15.0
LABEL_RANGE = 5.0
LEG_MATCH = 0.15   # m: a segment is a labelled leg when it is the nearest to the label and this close
PAIR_LEGS = 0.8    # m: two labelled legs this close are one person (the pairing's max_pair_distance)


def usage_or_exit(help_text, count):
    """--help prints help_text (what the script is for); a wrong number of arguments is exit status 2."""
    if any(a in ("-h", "--help") for a in sys.argv[1:]):
        print(help_text)
        sys.exit(0)
    if len(sys.argv) - 1 != count:
        print("%s: %d arguments expected (see --help)" % (os.path.basename(sys.argv[0]), count), file=sys.stderr)
        sys.exit(2)


def score_scans(workspace):
    return os.path.join(workspace, "devel", "lib", "reliability_fusion", "score_scans")


def run(tool, bag, topic, out_prefix, extra=()):
    """Runs score_scans; returns (rows, segments by scan, people by scan) as lists of dicts."""
    seg_file, people_file = out_prefix + "_segments.csv", out_prefix + "_people.csv"
    cmd = [tool, "--bag", bag, "--topic", topic, "--segments", seg_file, "--people", people_file] + list(extra)
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if res.returncode != 0:
        sys.exit("score_scans failed on %s %s: %s" % (bag, topic, res.stderr.strip()))
    rows = list(csv.DictReader(res.stdout.splitlines()))
    return rows, by_scan(seg_file), by_scan(people_file)


def by_scan(path):
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            out.setdefault(int(r["scan"]), []).append(r)
    return out


def read_labels(bag_path):
    """The labelled legs (x, y in the laser frame) of each /training_scan, in order: each scan's
    labels are the /leg_cluster_positions written just before it."""
    import rosbag
    labels, current = [], []
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/training_scan", "/leg_cluster_positions"]):
            if topic == "/leg_cluster_positions":
                current = [(p.position.x, p.position.y) for p in msg.poses]
            else:
                labels.append(current)
                current = []
    return labels


def label_people(legs):
    """Labelled legs -> people: the closest two legs within PAIR_LEGS are one person at their
    midpoint (greedily), a leg left alone is a person on its own. Returns [(x, y, [leg indices])]."""
    pairs = sorted((math.dist(legs[i], legs[j]), i, j) for i in range(len(legs)) for j in range(i + 1, len(legs)))
    used, people = set(), []
    for d, i, j in pairs:
        if d <= PAIR_LEGS and i not in used and j not in used:
            used.update((i, j))
            people.append(((legs[i][0] + legs[j][0]) / 2, (legs[i][1] + legs[j][1]) / 2, [i, j]))
    for i, leg in enumerate(legs):
        if i not in used:
            people.append((leg[0], leg[1], [i]))
    return people


def match_legs(segments, legs):
    """{segment index: leg index} for each labelled leg's nearest segment within LEG_MATCH."""
    out = {}
    for li, (lx, ly) in enumerate(legs):
        best, best_d = None, LEG_MATCH
        for s in segments:
            d = math.hypot(float(s["x"]) - lx, float(s["y"]) - ly)
            if d <= best_d:
                best, best_d = int(s["segment"]), d
        if best is not None:
            out[best] = li
    return out


def candidate_label(c, matched, people):
    """1 when a candidate is a labelled person (its segments are that person's labelled legs,
    all of them), None when it cannot be told (a positive scan's other segments)."""
    a, b = int(c["leg_a"]), int(c["leg_b"])
    legs = [matched.get(a)] + ([matched.get(b)] if b >= 0 else [])
    if any(leg is None for leg in legs):
        return None
    for _, _, person_legs in people:
        if sorted(person_legs) == sorted(legs):
            return 1
    return None


def in_label_arc(x, y):
    return abs(math.degrees(math.atan2(y, x))) <= LABEL_FOV_DEG and math.hypot(x, y) <= LABEL_RANGE


if __name__ == "__main__":
    print("laser_eval.py: the shared part of scripts/calibrate-laser and scripts/measure-laser (a module, not a\n"
          "command): the leg_tracker recordings, score_scans runs on them, their labels and the matching of\n"
          "labelled legs to segments and people.")
