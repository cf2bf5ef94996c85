#!/usr/bin/python3
"""Writes every reliability_fusion/FusedScore on /fused to a CSV (one row per fusion step).

usage: record_fused.py OUT.csv   (a ROS node: run it under roslaunch or with a master)"""
import csv
import sys

if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help"):
    print(__doc__)
    sys.exit(0)

import rospy  # noqa: E402 (after --help: it needs the workspace's environment)
from reliability_fusion.msg import FusedScore  # noqa: E402
out = open(sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("__") else "fused.csv", "w", newline="")
writer = csv.writer(out)
names = None


def callback(msg):
    global names
    if names is None:
        names = [m.modality for m in msg.modalities]
        header = ["stamp", "mode", "score", "variance", "posterior_variance", "upper_bound", "detected", "level",
                  "blind", "threshold", "average", "maximum", "num_present"]
        for n in names:
            header += ["present_" + n, "latest_" + n, "mean_" + n, "variance_" + n, "weight_" + n, "age_" + n,
                       "new_" + n]
        header += ["prior_weight", "has_position", "x", "y", "z", "frame"]
        writer.writerow(header)
    row = ["%.6f" % msg.header.stamp.to_sec(), msg.mode, msg.score, msg.variance, msg.posterior_variance,
           msg.upper_bound, int(msg.detected), msg.level, int(msg.blind), msg.threshold, msg.average, msg.maximum,
           msg.num_present]
    for m in msg.modalities:
        row += [int(m.present), m.latest_score, m.mean, m.variance, m.weight, m.age, m.new_scores]
    row += [msg.prior_weight, int(msg.has_position), msg.position.x, msg.position.y, msg.position.z,
            msg.header.frame_id]
    writer.writerow(row)
    out.flush()


rospy.init_node("record_fused")
rospy.Subscriber("/fused", FusedScore, callback, queue_size=100)
rospy.spin()
out.close()
