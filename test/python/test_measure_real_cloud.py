"""measure_real_cloud on KITTI layouts written here: a 64-beam LiDAR ray-cast over a person walking
ahead and a pole, scored by the built score_clouds. The labels say where the person is; the
script's figures must follow them."""
import math
import os

import numpy as np
import pytest

import helpers as h
import measure_real_cloud as m

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCORE_CLOUDS = os.path.join(os.environ.get("RF_WORKSPACE", os.path.join(ROOT, ".ws")), "devel", "lib", "reliability_fusion",
                            "score_clouds")
SENSOR_HEIGHT = 1.73  # m, KITTI's HDL-64 above the road

# velodyne (x forward, y left, z up) -> camera (x right, y down, z forward); rectification: none
TR_VELO_CAM = [0, -1, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0]
P2 = [700, 0, 600, 0, 0, 700, 180, 0, 0, 0, 1, 0]


def person(x, y):
    """Cylinders (x, y, radius, z0, z1) and spheres (x, y, z, radius) of a standing person, heights
    above the ground (as the project's synthetic scenes build one)."""
    cylinders = [(x, y - 0.1, 0.07, 0.0, 0.85), (x, y + 0.1, 0.07, 0.0, 0.85), (x, y, 0.19, 0.85, 1.45),
                 (x, y - 0.25, 0.045, 0.9, 1.45), (x, y + 0.25, 0.045, 0.9, 1.45), (x, y, 0.06, 1.45, 1.55)]
    return cylinders, [(x, y, 1.64, 0.11)]


def scan(cylinders, spheres):
    """A 64-beam scan (-24.8 to 2 degrees, 0.2-degree steps over +-60 degrees) of the ground and the
    primitives: float32 x, y, z, intensity in the sensor's frame."""
    elevation, azimuth = np.meshgrid(np.radians(np.linspace(-24.8, 2.0, 64)), np.radians(np.arange(-60, 60, 0.2)))
    e, a = elevation.ravel(), azimuth.ravel()
    hx, hy, slope = np.cos(a), np.sin(a), np.tan(e)
    best = np.where(e < 0, SENSOR_HEIGHT / np.maximum(-slope, 1e-9), np.inf)  # horizontal distance to a hit
    for cx, cy, r, z0, z1 in cylinders:
        b = hx * cx + hy * cy
        disc = b * b - (cx * cx + cy * cy - r * r)
        t = b - np.sqrt(np.maximum(disc, 0))
        z = SENSOR_HEIGHT + t * slope
        hit = (disc >= 0) & (t > 0) & (z >= z0) & (z <= z1)
        best = np.where(hit & (t < best), t, best)
    for cx, cy, cz, r in spheres:
        d = np.stack([np.cos(e) * hx, np.cos(e) * hy, np.sin(e)])
        c = np.array([cx, cy, cz - SENSOR_HEIGHT])
        b = c @ d
        disc = b * b - (c @ c - r * r)
        s = b - np.sqrt(np.maximum(disc, 0))
        t = s * np.cos(e)
        hit = (disc >= 0) & (s > 0)
        best = np.where(hit & (t < best), t, best)
    keep = np.isfinite(best) & (best < 60)
    t = best[keep]
    return np.stack([t * hx[keep], t * hy[keep], t * slope[keep], np.full(t.shape, 0.3)], 1).astype(np.float32)


def label(x, y):
    """A KITTI label's type ... h w l x y z ry for a pedestrian standing at velodyne (x, y)."""
    return "Pedestrian 0.00 0 0.00 500 100 560 300 1.75 0.80 0.80 %.2f %.2f %.2f %.2f" % (
        -y, SENSOR_HEIGHT, x, -math.pi / 2)


def walker(k):
    """The person the car drives towards: 1 m nearer per frame (10 m/s at 10 Hz), from 12 m."""
    return 12.0 - k, 1.0


def frame_number(k):
    """Frames are numbered from 10, with frame 13 missing: labels must follow the file's number."""
    return 10 + k + (k >= 3)


def write_tracking(folder, frames=6, labelled=walker, others=lambda k: []):
    """A KITTI tracking sequence 0000: the person (walker) and a 2.5 m pole at (6, -2) seen from a
    car driving towards them; labelled(k) is where frame k's label puts the person; others(k):
    more (x, y, type) people-shaped things in frame k, labelled with their type."""
    for sub in ("velodyne/0000", "label_02", "calib"):
        os.makedirs(os.path.join(folder, sub), exist_ok=True)
    lines = []
    for k in range(frames):
        cylinders, spheres = person(*walker(k))
        for x, y, _ in others(k):
            c, sp = person(x, y)
            cylinders, spheres = cylinders + c, spheres + sp
        scan(cylinders + [(6.0 - k, -2.0, 0.05, 0.0, 2.5)], spheres).tofile(
            os.path.join(folder, "velodyne", "0000", "%06d.bin" % frame_number(k)))
        lines.append("%d 1 %s" % (frame_number(k), label(*labelled(k))))
        lines += ["%d 2 %s%s" % (frame_number(k), kind, label(x, y)[len("Pedestrian"):]) for x, y, kind in others(k)]
        lines.append("%d -1 DontCare -1 -1 -10 0 0 10 10 -1000 -1000 -1000 -10 -1 -1 -1" % frame_number(k))
    with open(os.path.join(folder, "label_02", "0000.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(folder, "calib", "0000.txt"), "w") as f:
        f.write("P2: %s\nR_rect 1 0 0 0 1 0 0 0 1\nTr_velo_cam %s\n" % (" ".join(map(str, P2)),
                                                                    " ".join(map(str, TR_VELO_CAM))))


@pytest.fixture
def score_clouds():
    assert os.access(SCORE_CLOUDS, os.X_OK), "build the workspace first (scripts/build): %s" % SCORE_CLOUDS
    return SCORE_CLOUDS


def test_a_tracking_sequence_is_found_by_its_layout_and_its_person_tracked_in_every_frame(tmp_path, score_clouds):
    data = tmp_path / "my_recordings" / "drive_0001"
    write_tracking(str(data))
    sets = m.data_sets(str(tmp_path / "my_recordings"))
    assert [(os.path.basename(p), f) for p, f in sets] == [("drive_0001", m.kitti_tracking)]
    r = m.kitti_tracking(str(data), score_clouds, 45.0, 15.0, [])
    assert r.name == "drive_0001 (1 sequence)"
    assert r.frames == 6
    assert (r.found, r.people) == (6, 6)
    assert (r.tracked_hits, r.tracked_frames) == (6, 6)
    assert r.false_positives == 0
    assert any(p for _, p, _ in r.scores) and any(not p for _, p, _ in r.scores)  # the person and the pole


def test_a_frame_whose_label_is_elsewhere_counts_its_cluster_as_a_false_positive_and_its_track_as_a_miss(
        tmp_path, score_clouds):
    moved = lambda k: (walker(k)[0], 4.0) if k == 3 else walker(k)
    write_tracking(str(tmp_path), labelled=moved)
    r = m.kitti_tracking(str(tmp_path), score_clouds, 45.0, 15.0, [])
    # the box 3 m to the side holds no point on a body (the road under it does not count): no one
    # was seen there, so that label counts neither way
    assert (r.found, r.people) == (5, 5)
    assert r.false_positives == 1
    assert (r.tracked_hits, r.tracked_frames) == (5, 6)


def test_the_object_layout_scores_each_frame_alone_with_the_same_labels(tmp_path, score_clouds):
    for sub in ("velodyne", "label_2", "calib"):
        os.makedirs(str(tmp_path / sub))
    for k in range(2):
        cylinders, spheres = person(*walker(k))  # two snapshots, each alone
        scan(cylinders, spheres).tofile(str(tmp_path / "velodyne" / ("%06d.bin" % k)))
        (tmp_path / "label_2" / ("%06d.txt" % k)).write_text(label(*walker(k)) + "\n")
        (tmp_path / "calib" / ("%06d.txt" % k)).write_text(
            "P2: %s\nR0_rect: 1 0 0 0 1 0 0 0 1\nTr_velo_to_cam: %s\n" % (" ".join(map(str, P2)),
                                                                       " ".join(map(str, TR_VELO_CAM))))
    assert m.data_set(str(tmp_path)) == [m.kitti]
    r = m.kitti(str(tmp_path), score_clouds, 45.0, 15.0, [])
    assert (r.frames, r.found, r.people, r.tracked_hits, r.false_positives) == (2, 2, 2, 2, 0)


def test_both_calibration_layouts_give_the_same_transforms(tmp_path):
    (tmp_path / "object.txt").write_text("P2: %s\nR0_rect: 1 0 0 0 1 0 0 0 1\nTr_velo_to_cam: %s\n" % (
        " ".join(map(str, P2)), " ".join(map(str, TR_VELO_CAM))))
    (tmp_path / "tracking.txt").write_text("P2: %s\nR_rect 1 0 0 0 1 0 0 0 1\nTr_velo_cam %s\nTr_imu_velo %s\n" % (
        " ".join(map(str, P2)), " ".join(map(str, TR_VELO_CAM)), " ".join(["0"] * 12)))
    R0, Tr, P = m.kitti_calib(str(tmp_path / "object.txt"))
    R0t, Trt, Pt = m.kitti_calib(str(tmp_path / "tracking.txt"))
    assert np.array_equal(R0, R0t) and np.array_equal(Tr, Trt) and np.array_equal(P, Pt)
    # a point 8 m ahead and 1 m left is 8 m in front of the camera and 1 m to its left (x right)
    assert np.allclose((R0 @ Tr @ np.array([8.0, 1.0, 0.0, 1.0]))[:3], [-1.0, 0.0, 8.0])


def test_a_folder_of_no_known_layout_is_no_data_set(tmp_path):
    (tmp_path / "velodyne").mkdir()
    assert m.data_set(str(tmp_path)) == []
    assert m.data_sets(str(tmp_path)) == []


def test_data_sets_are_found_at_any_depth_and_not_searched_inside(tmp_path):
    for sub in ("velodyne/0000", "label_02", "calib"):
        os.makedirs(str(tmp_path / "robot" / "2026-12" / "seq" / sub))
    for sub in ("velodyne", "label_2", "calib"):
        os.makedirs(str(tmp_path / "robot" / "frames" / sub))
    for sub in ("velodyne", "label_2", "calib"):  # inside a data set: part of it, not a data set of its own
        os.makedirs(str(tmp_path / "robot" / "frames" / "copy" / sub))
    found = [(os.path.relpath(p, str(tmp_path)), f) for p, f in m.data_sets(str(tmp_path))]
    assert found == [("robot/2026-12/seq", m.kitti_tracking), ("robot/frames", m.kitti)]


def test_a_sequence_runs_the_tracker_across_its_frames(tmp_path, score_clouds):
    # from frame 3 on, a person-shaped thing labelled Misc (not a person) stands nearer, at 5 m: the
    # track on the person is given up for it only after switch_clouds (3) clouds in a row, so the
    # tracked cluster is the person in frames 0-4 and the Misc thing in 5-6; frames scored alone
    # would take the nearer thing at once (frames 3-6)
    write_tracking(str(tmp_path), frames=7, others=lambda k: [(5.0, -1.0, "Misc")] if k >= 3 else [])
    r = m.kitti_tracking(str(tmp_path), score_clouds, 45.0, 15.0, [])
    assert (r.tracked_hits, r.tracked_frames) == (5, 7)
    assert (r.found, r.people) == (7, 7) and r.false_positives == 0  # the Misc thing is no false positive


def test_a_sequence_without_any_label_line_is_not_labelled(tmp_path, score_clouds):
    write_tracking(str(tmp_path))
    (tmp_path / "label_02" / "0000.txt").write_text("")
    assert m.kitti_tracking(str(tmp_path), score_clouds, 45.0, 15.0, []).frames == 0


def test_object_and_tracking_layouts_may_share_a_folder_and_one_velodyne_folder_is_scored(tmp_path, score_clouds):
    write_tracking(str(tmp_path), frames=2)
    for sub in ("velodyne", "velodyne_reduced", "label_2", "calib"):
        os.makedirs(str(tmp_path / sub), exist_ok=True)
    cylinders, spheres = person(*walker(0))
    for sub in ("velodyne", "velodyne_reduced"):
        scan(cylinders, spheres).tofile(str(tmp_path / sub / "000001.bin"))
    scan(cylinders, spheres).tofile(str(tmp_path / "velodyne" / "000002.bin"))  # no label: left out
    (tmp_path / "label_2" / "000001.txt").write_text(label(*walker(0)) + "\n")
    (tmp_path / "calib" / "000001.txt").write_text("P2: %s\nR0_rect: 1 0 0 0 1 0 0 0 1\nTr_velo_to_cam: %s\n" % (
        " ".join(map(str, P2)), " ".join(map(str, TR_VELO_CAM))))
    assert [f for _, f in m.data_sets(str(tmp_path))] == [m.kitti, m.kitti_tracking]
    r = m.kitti(str(tmp_path), score_clouds, 45.0, 15.0, [])
    assert (r.frames, r.found, r.people) == (1, 1, 1)


def write_raw(drive, frames=6, first_frame=0, calib=True):
    """A KITTI raw drive (DATE/DATE_drive_0001_sync): the walker's scans and a tracklet of the
    pedestrian from first_frame on (the labels of frame f are pose f - first_frame)."""
    os.makedirs(os.path.join(drive, "velodyne_points", "data"))
    for k in range(frames):
        cylinders, spheres = person(*walker(k))
        scan(cylinders, spheres).tofile(os.path.join(drive, "velodyne_points", "data", "%010d.bin" % k))
    poses = "".join("<item><tx>%.3f</tx><ty>%.3f</ty><tz>%.3f</tz><rx>0</rx><ry>0</ry><rz>0</rz><state>1</state>"
                    "<occlusion>0</occlusion><truncation>0</truncation></item>" % (walker(k) + (-SENSOR_HEIGHT,))
                    for k in range(first_frame, frames))
    with open(os.path.join(drive, "tracklet_labels.xml"), "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8" standalone="yes" ?>\n<!DOCTYPE boost_serialization>\n'
                '<boost_serialization signature="serialization::archive" version="9"><tracklets>'
                "<count>1</count><item_version>1</item_version><item><objectType>Pedestrian</objectType>"
                "<h>1.75</h><w>0.8</w><l>0.8</l><first_frame>%d</first_frame><poses><count>%d</count>"
                "<item_version>2</item_version>%s</poses><finished>1</finished></item></tracklets>"
                "</boost_serialization>\n" % (first_frame, frames - first_frame, poses))
    if calib:
        date = os.path.dirname(drive)
        with open(os.path.join(date, "calib_cam_to_cam.txt"), "w") as f:
            f.write("calib_time: 09-Jan-2012 13:57:47\nR_rect_00: 1 0 0 0 1 0 0 0 1\nP_rect_02: %s\n" %
                    " ".join(map(str, P2)))
        r = [TR_VELO_CAM[i] for i in (0, 1, 2, 4, 5, 6, 8, 9, 10)]
        with open(os.path.join(date, "calib_velo_to_cam.txt"), "w") as f:
            f.write("calib_time: 15-Mar-2012 11:37:16\nR: %s\nT: 0 0 0\n" % " ".join(map(str, r)))


def test_a_kitti_raw_drive_is_scored_as_a_sequence_against_its_tracklets(tmp_path, score_clouds):
    drive = str(tmp_path / "2011_09_26" / "2011_09_26_drive_0001_sync")
    write_raw(drive)
    assert [(os.path.relpath(p, str(tmp_path)), f) for p, f in m.data_sets(str(tmp_path))] == [
        ("2011_09_26/2011_09_26_drive_0001_sync", m.kitti_raw)]
    r = m.kitti_raw(drive, score_clouds, 45.0, 15.0, [])
    assert (r.frames, r.found, r.people, r.tracked_hits, r.tracked_frames, r.false_positives) == (6, 6, 6, 6, 6, 0)
    assert m.kitti_raw_calib(drive) is not None


def test_a_tracklet_starting_later_labels_only_its_frames_and_without_calibration_the_field_of_view_crops(
        tmp_path, score_clouds):
    drive = str(tmp_path / "2011_09_26" / "2011_09_26_drive_0002_sync")
    write_raw(drive, first_frame=2, calib=False)
    assert m.kitti_raw_calib(drive) is None
    r = m.kitti_raw(drive, score_clouds, 45.0, 15.0, [])
    # frames 0 and 1: the person is there but not labelled: their cluster is a false positive
    assert (r.found, r.people, r.false_positives) == (4, 4, 2)
    assert (r.tracked_hits, r.tracked_frames) == (4, 6)


# ---- nuScenes' own layout ----------------------------------------------------------------------------
CAR_START, CAR_YAW = (100.0, 50.0), math.radians(30)  # the car's first pose in the global frame
LIDAR_YAW = -math.pi / 2  # LIDAR_TOP's x axis points to the car's right, as nuScenes' does
LIDAR_X = 0.9             # m ahead of the car's origin (on the ground)


def car_to_global(x, y):
    c, s = math.cos(CAR_YAW), math.sin(CAR_YAW)
    return CAR_START[0] + c * x - s * y, CAR_START[1] + s * x + c * y


def write_nuscenes_scene(root, clouds=7, keyframes=(0, 3, 6), others=lambda k: [], cyclist=False):
    """One scene: LIDAR_TOP clouds at 20 Hz from a car driving 0.5 m per cloud (10 m/s) towards the
    walker's person, standing 12 m ahead and 1 m left of the car's start, and past a 2.5 m pole;
    clouds in `keyframes` are keyframes with the person's annotation (global frame), the others
    sweeps. others(k): (x, y, category) person-shaped things in cloud k, in the start's car frame,
    annotated with their category. cyclist: a rider 1.8 m long on the bicycle along the car, the
    body 0.7 m ahead of the box's centre (inside the box only along its length and yaw)."""
    person_at = (12.0, 1.0)
    frames, annotations = [], []
    for k in range(clouds):
        sample = sum(1 for f in keyframes if f < k) if k not in keyframes else keyframes.index(k)
        frames.append(("LIDAR_TOP", 1000000 + 50000 * k, k in keyframes, min(sample, len(keyframes) - 1),
                       car_to_global(0.5 * k, 0.0) + (CAR_YAW,)))
        if k in keyframes:
            for x, y, category in [person_at + ("human.pedestrian.adult",)] + others(k):
                annotations.append((keyframes.index(k), category, car_to_global(x, y) + (0.875,), (0.7, 0.9, 1.75),
                                    CAR_YAW, [], "4"))
            if cyclist:
                annotations.append((keyframes.index(k), "vehicle.bicycle", car_to_global(9.0, -2.5) + (0.85,),
                                    (0.6, 1.8, 1.7), CAR_YAW, ["cycle.with_rider"], "4"))
    files = h.write_nuscenes(root, frames, {"LIDAR_TOP": ((LIDAR_X, 0.0, SENSOR_HEIGHT), h.yaw_quaternion(LIDAR_YAW), [])},
                             annotations, samples=len(keyframes))
    for k, path in enumerate(files):
        ahead = lambda x, y: (x - 0.5 * k - LIDAR_X, y)  # the start's car frame -> the LiDAR's position, car's axes
        cylinders, spheres = person(*ahead(*person_at))
        for x, y, _ in others(k) + ([(9.7, -2.5, "")] if cyclist else []):
            c, sp = person(*ahead(x, y))
            cylinders, spheres = cylinders + c, spheres + sp
        points = scan(cylinders + [ahead(6.0, -2.0) + (0.05, 0.0, 2.5)], spheres)
        lidar = np.zeros((len(points), 5), dtype=np.float32)  # x y z intensity ring, in the LiDAR's axes
        lidar[:, 0], lidar[:, 1], lidar[:, 2:4] = -points[:, 1], points[:, 0], points[:, 2:4]
        lidar.tofile(path)


def test_a_nuscenes_scene_is_scored_as_one_sequence_and_judged_at_its_keyframes(tmp_path, score_clouds):
    root = tmp_path / "datasets" / "nuscenes"
    write_nuscenes_scene(str(root), cyclist=True)
    assert [(os.path.relpath(p, str(tmp_path)), f) for p, f in m.data_sets(str(tmp_path))] == [
        ("datasets/nuscenes", m.nuscenes_tables)]
    r = m.nuscenes_tables(str(root), score_clouds, 45.0, 15.0, [])
    assert r.name == "nuscenes (1 scene)"
    # the global boxes land on the people only through the car's pose and the LiDAR's mounting, and
    # on the cyclist's body only with the box's length along its yaw
    assert (r.frames, r.found, r.people, r.tracked_hits, r.tracked_frames, r.false_positives) == (3, 6, 6, 3, 3, 0)


def test_a_nuscenes_scene_runs_the_tracker_over_its_sweeps_too(tmp_path, score_clouds):
    # from cloud 2 on, a person-shaped thing annotated as a stroller (ignored) stands 5 m nearer: the
    # track moves to it after switch_clouds (3) clouds in a row, at cloud 4; so keyframe 3 is still
    # on the person and keyframe 6 on the stroller. Keyframes alone would never switch (3 of 3),
    # snapshots would switch at once (1 of 3).
    write_nuscenes_scene(str(tmp_path), others=lambda k: [(7.0, -1.0, "human.pedestrian.stroller")] if k >= 2 else [])
    r = m.nuscenes_tables(str(tmp_path), score_clouds, 45.0, 15.0, [])
    assert (r.tracked_hits, r.tracked_frames) == (2, 3)
    assert (r.found, r.people) == (3, 3) and r.false_positives == 0  # the stroller is no false positive


def test_nuscenes_people_are_pedestrians_and_cyclists_and_a_parked_bicycle_is_not_one():
    kind = lambda category, attributes=(): m.nuscenes_kind({"category": category, "attributes": list(attributes)})
    assert kind("human.pedestrian.adult") == "person" and kind("human.pedestrian.police_officer") == "person"
    assert kind("vehicle.bicycle", ["cycle.with_rider"]) == "person"
    assert kind("vehicle.bicycle", ["cycle.without_rider"]) == "other"
    assert kind("human.pedestrian.wheelchair") == "ignore" and kind("movable_object.barrier") == "other"
    assert kind("human.pedestrian.personal_mobility") == "ignore" and kind("human.pedestrian.stroller") == "ignore"
    assert kind("vehicle.motorcycle", ["cycle.with_rider"]) == "ignore"  # a rider, not a cyclist
    assert kind("vehicle.motorcycle", ["cycle.without_rider"]) == "other"


def test_of_several_nuscenes_versions_side_by_side_the_one_with_the_most_annotations_is_read(tmp_path):
    frame = [("LIDAR_TOP", 1, True, 0, (0.0, 0.0, 0.0))]
    sensors = {"LIDAR_TOP": ((0.9, 0.0, 1.8), [1.0, 0.0, 0.0, 0.0], [])}
    person = (0, "human.pedestrian.adult", (10.0, 0.0, 0.9), (0.6, 0.8, 1.8), 0.0, [], "4")
    h.write_nuscenes(str(tmp_path), frame, sensors, [person], samples=1, version="v1.0-mini")
    h.write_nuscenes(str(tmp_path), frame, sensors, [person] * 3, samples=1, version="v1.0-trainval")
    os.makedirs(str(tmp_path / "v1.0-test"))
    (tmp_path / "v1.0-test" / "sample_annotation.json").write_text("[]")  # the test split has no annotations
    db = m.NuScenes(str(tmp_path))
    assert db.version == "v1.0-trainval" and len(db.annotations["sample0"]) == 3


def test_a_frame_counts_for_the_tracked_person_when_someone_is_tracked_or_a_person_is_seen_within_25_m():
    def frame(range_m, tracked=None, azimuth=10.0, points=30):
        r = m.Result("x")
        box = dict(x=range_m, y=0.0, z=0.0, l=0.8, w=0.8, h=1.7, yaw=0.0, points=points, range=range_m, azimuth=azimuth)
        m.evaluate_labelled(r, [], [box], [], 15.0, 45.0, tracked)
        return r.tracked_frames, r.tracked_hits
    assert frame(20.0) == (1, 0)                  # seen within 25 m and not tracked: a miss
    assert frame(40.0) == (0, 0)                  # beyond the scorer's range: no frame to judge
    assert frame(20.0, azimuth=60.0) == (0, 0)    # outside the field of view
    assert frame(20.0, points=0) == (0, 0)        # no LiDAR point on them
    assert frame(40.0, tracked=dict(x=40.0, y=0.0)) == (1, 1)
    assert frame(40.0, tracked=dict(x=10.0, y=0.0)) == (1, 0)
