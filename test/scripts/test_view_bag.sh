#!/bin/bash
# scripts/view-bag on bags this test writes: camera + cloud with tf, and the same without tf (once
# with the floor frame view-bag fits, once with --no-ground-frame). Both modalities must be present in
# the FusedScores; with tf the fused position is in base_link; without tf in view_bag_ground (the
# LiDAR 1.0 m above the fitted floor, the positions those of base_link within 0.3 m), or with
# --no-ground-frame in the cloud's frame (lidar). Prints "view-bag test: ok" or FAILED lines.
set -euo pipefail
source "$(dirname "$0")/../../scripts/common.sh"
rf_source
dir="$RF_WS/view_bag_test"
rm -rf "$dir"
mkdir -p "$dir"
bin="$RF_WS/devel/lib/reliability_fusion"
"$bin/make_demo_bag" "$dir/tf.bag" --seconds 6 > /dev/null
"$bin/make_demo_bag" "$dir/no_tf.bag" --seconds 6 --no-tf > /dev/null
status=0
for case in tf no_tf no_tf_sensor; do
  bag="$dir/$case.bag"
  options=""
  [ "$case" = no_tf_sensor ] && { bag="$dir/no_tf.bag"; options="--no-ground-frame"; }
  # shellcheck disable=SC2086
  if ! "$RF_ROOT/scripts/view-bag" --no-rviz $options --out "$dir/$case" "$bag" > "$dir/$case.log" 2>&1; then
    echo "view-bag test: FAILED: view-bag on $case.bag (see $dir/$case.log)" >&2
    tail -5 "$dir/$case.log" >&2
    status=1
    continue
  fi
  case "$case" in tf) expected_frame=base_link ;; no_tf) expected_frame=view_bag_ground ;; *) expected_frame=lidar ;; esac
  if ! /usr/bin/python3 - "$dir/$case" "$expected_frame" "$dir/$case.log" "$dir/tf/fused.csv" <<'PY'
import csv, os, re, sys
out, frame, log = sys.argv[1], sys.argv[2], open(sys.argv[3]).read()
rows = list(csv.DictReader(open(os.path.join(out, "fused.csv"))))
assert len(rows) >= 40, "too few FusedScores: %d" % len(rows)
for m in ("camera", "cloud"):
    assert any(r["present_" + m] == "1" for r in rows), m + " never present"
assert "camera: /camera/image_raw" in log and "cloud:  /lidar/points" in log, "the choice was not printed"
if frame != "base_link":
    assert "has no /tf" in log, "no warning about the missing tf"
if frame == "view_bag_ground":
    height = float(re.search(r"the sensor ([0-9.]+) m above the floor", log).group(1))
    assert 0.9 <= height <= 1.1, "the LiDAR is 1.0 m above the floor, view-bag says %.2f" % height
    def positions(rows):
        return [(float(r["x"]), float(r["y"]), float(r["z"])) for r in rows if r["has_position"] == "1"]
    with_tf = positions(list(csv.DictReader(open(sys.argv[4]))))
    mine = positions(rows)
    assert with_tf and mine, "no positions to compare"
    mean = lambda ps, k: sum(p[k] for p in ps) / len(ps)
    for k in range(3):
        assert abs(mean(mine, k) - mean(with_tf, k)) < 0.3, "axis %d: %.2f in view_bag_ground, %.2f in base_link" % (
            k, mean(mine, k), mean(with_tf, k))
assert all(r["frame"] == frame for r in rows), "fused position not in " + frame
assert any(r["has_position"] == "1" for r in rows), "never a fused position"
assert os.path.getsize(os.path.join(out, "plot.png")) > 10000
assert "fusion steps" in open(os.path.join(out, "summary.txt")).read()
PY
  then
    echo "view-bag test: FAILED on $case.bag (see $dir/$case.log)" >&2
    status=1
  fi
done
# a bag without a usable topic: exit status 2 and a clear message
/usr/bin/python3 - "$dir/empty.bag" <<'PY'
import sys, rosbag
from std_msgs.msg import String
with rosbag.Bag(sys.argv[1], "w") as b:
    b.write("/chatter", String(data="hello"))
PY
set +e
msg=$("$RF_ROOT/scripts/view-bag" --no-rviz --out "$dir/empty" "$dir/empty.bag" 2>&1)
code=$?
set -e
if [ "$code" -ne 2 ] || ! echo "$msg" | grep -q "has no usable topic"; then
  echo "view-bag test: FAILED: a bag without sensors gave status $code: $msg" >&2
  status=1
fi
[ "$status" -eq 0 ] && echo "view-bag test: ok (with tf, without tf: a fitted floor frame and the sensor's frame, and a bag without sensors)"
exit $status
