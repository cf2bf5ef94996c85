#!/usr/bin/python3
"""The recorder of scripts/bench-pipeline: writes one CSV line per event, with the wall time it
arrived at (time.time(), seconds):

  clock,WALL,SIM            every /clock message (rosbag play's schedule: the sensor stamp S was
                            due at S + min(WALL - SIM), bench_pipeline.py)
  score,MODALITY,WALL,STAMP,DETECTED
  fused,WALL,STAMP,STEP,MODALITY:NEW_SCORES:AGE,...
  diag,WALL,NAME,KEY=VALUE;...    the camera scorer's diagnostics (full scans, processing max, ...)

and touches --ready once every score topic and /fused have a publisher connected.

usage: bench_recorder.py --events FILE --ready FILE [--modalities camera,cloud]  (a ROS node)"""
import argparse
import sys
import threading
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from rosgraph_msgs.msg import Clock
from reliability_fusion.msg import FusedScore, ModalityScore


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--events", required=True)
    parser.add_argument("--ready", required=True)
    parser.add_argument("--modalities", default="camera,cloud")
    args = parser.parse_args(rospy.myargv(sys.argv)[1:])
    out = open(args.events, "w", buffering=1)
    lock = threading.Lock()

    def write(line):
        with lock:
            out.write(line + "\n")

    def on_clock(msg):
        write("clock,%.6f,%.9f" % (time.time(), msg.clock.to_sec()))

    def on_score(msg):
        wall = time.time()
        write("score,%s,%.6f,%.9f,%d" % (msg.modality, wall, msg.header.stamp.to_sec(), int(msg.detected)))

    def on_fused(msg):
        wall = time.time()
        parts = ["%s:%d:%.9f" % (m.modality, m.new_scores, m.age) for m in msg.modalities]
        write("fused,%.6f,%.9f,%d,%s" % (wall, msg.header.stamp.to_sec(), msg.step, ",".join(parts)))

    def on_diagnostics(msg):
        wall = time.time()
        for status in msg.status:
            if status.name.endswith("camera scorer"):
                values = ";".join("%s=%s" % (v.key, v.value.replace(";", " ")) for v in status.values)
                write("diag,%.6f,%s,%s" % (wall, status.name.replace(",", " "), values.replace(",", " ")))

    rospy.init_node("bench_recorder", disable_signals=False)
    subs = [rospy.Subscriber("/clock", Clock, on_clock, queue_size=1000, tcp_nodelay=True),
            rospy.Subscriber("/fused", FusedScore, on_fused, queue_size=1000, tcp_nodelay=True)]
    subs.append(rospy.Subscriber("/diagnostics", DiagnosticArray, on_diagnostics, queue_size=100))
    for m in args.modalities.split(","):
        subs.append(rospy.Subscriber("/%s/score" % m, ModalityScore, on_score, queue_size=1000, tcp_nodelay=True))
    while not rospy.is_shutdown() and any(s.get_num_connections() == 0 for s in subs[1:2] + subs[3:]):
        time.sleep(0.1)
    open(args.ready, "w").write("ready\n")
    rospy.spin()
    out.close()


if __name__ == "__main__":
    main()
