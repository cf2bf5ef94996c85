"""scripts/measure-real finds the camera's labelled data sets by their layout, under any folder names."""
import importlib.machinery
import importlib.util
import json
import math
import os

import pytest

from helpers import write_nuscenes

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "measure-real")


@pytest.fixture(scope="module")
def mr():
    loader = importlib.machinery.SourceFileLoader("measure_real", SCRIPT)
    spec = importlib.util.spec_from_loader("measure_real", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def touch(path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    open(path, "wb").close()
    return path


def test_coco_json_is_found_anywhere_with_its_people_crowds_and_images_beside_it_or_in_images(tmp_path, mr):
    ann = tmp_path / "warehouse" / "annotations"
    ann.mkdir(parents=True)
    touch(str(tmp_path / "warehouse" / "images" / "a.jpg"))
    d = {"categories": [{"id": 3, "name": "person"}, {"id": 1, "name": "forklift"}],
         "images": [{"id": 7, "file_name": "a.jpg"}, {"id": 8, "file_name": "missing.jpg"}],
         "annotations": [{"image_id": 7, "category_id": 3, "bbox": [10, 20, 30, 100]},
                         {"image_id": 7, "category_id": 3, "bbox": [0, 0, 50, 50], "iscrowd": 1},
                         {"image_id": 7, "category_id": 1, "bbox": [200, 20, 90, 90]},
                         {"image_id": 8, "category_id": 3, "bbox": [1, 1, 2, 2]}]}
    (ann / "people.json").write_text(json.dumps(d))
    (ann / "detections.json").write_text(json.dumps([{"image_id": 7, "bbox": [1, 2, 3, 4]}]))  # not a label file
    sets = mr.coco_people(str(tmp_path))
    assert list(sets) == ["warehouse/annotations"]
    (image,) = sets["warehouse/annotations"]  # the image that is not on disk is left out
    assert os.path.basename(image.path) == "a.jpg"
    assert image.people == [[10, 20, 40, 120]]  # the forklift is no person
    assert image.ignore == [[0, 0, 50, 50]]     # a crowd region is neither found nor a false positive
    assert image.labelled and not image.sequence


def test_kitti_object_and_tracking_folders_are_found_under_any_name(tmp_path, mr):
    obj = tmp_path / "drive" / "frames"
    touch(str(obj / "image_2" / "000001.png"))
    touch(str(obj / "image_2" / "000002.png"))  # no label: not a labelled frame
    (obj / "label_2").mkdir()
    (obj / "label_2" / "000001.txt").write_text(
        "Pedestrian 0.00 0 0.1 100 50 140 200 1.7 0.6 0.8 1 1.5 10 0\n"
        "Cyclist 0.00 0 0.1 300 50 360 200 1.7 0.6 1.8 3 1.5 12 0\n"
        "Car 0.00 0 0.1 400 50 600 200 1.5 1.6 3.9 5 1.5 15 0\n")
    seq = tmp_path / "tracking"
    for k in range(3):
        touch(str(seq / "image_02" / "0004" / ("%06d.png" % k)))
    (seq / "label_02").mkdir()
    (seq / "label_02" / "0004.txt").write_text(
        "0 2 Person 0 0 0.1 10 10 50 150 1.2 0.6 0.8 1 1.5 6 0\n"
        "2 2 Pedestrian 0 0 0.1 20 10 60 160 1.7 0.6 0.8 1 1.5 6 0\n"
        "2 -1 DontCare -1 -1 -10 500 10 560 40 -1000 -1000 -1000 -10 -1 -1 -1\n")
    objects = mr.kitti_object(str(tmp_path))
    assert list(objects) == ["drive/frames"]
    (frame,) = objects["drive/frames"]
    assert frame.people == [[100.0, 50.0, 140.0, 200.0]] and frame.ignore == [[300.0, 50.0, 360.0, 200.0]]
    tracking = mr.kitti_tracking(str(tmp_path))
    assert list(tracking) == ["tracking/0004"]
    frames = tracking["tracking/0004"]
    assert [f.people for f in frames] == [[[10.0, 10.0, 50.0, 150.0]], [], [[20.0, 10.0, 60.0, 160.0]]]
    assert frames[2].ignore == [[500.0, 10.0, 560.0, 40.0]]
    assert all(f.sequence and f.labelled for f in frames)


def test_a_nuscenes_sample_is_found_by_its_annotation_file(tmp_path, mr):
    folder = tmp_path / "city"
    touch(str(folder / "x__CAM_FRONT__1.jpg"))
    sample = {"sample": {"cam_instances": {
        "CAM_FRONT": [{"bbox": [1, 2, 30, 90], "bbox_label": 7}, {"bbox": [40, 2, 90, 60], "bbox_label": 5}],
        "CAM_BACK": [{"bbox": [1, 2, 3, 4], "bbox_label": 7}]}}}  # no CAM_BACK image
    (folder / "annotations_from_pkl.json").write_text(json.dumps(sample))
    sets = mr.nuscenes_sample(str(tmp_path))
    (image,) = sets["city"]
    assert image.people == [[1, 2, 30, 90]] and image.ignore == [[40, 2, 90, 60]] and image.match_iou == 0.3


def test_the_data_folder_itself_may_be_the_data_set(tmp_path, mr):
    touch(str(tmp_path / "image_2" / "000005.png"))
    (tmp_path / "label_2").mkdir()
    (tmp_path / "label_2" / "000005.txt").write_text("Pedestrian 0.00 0 0.1 1 2 3 4 1.7 0.6 0.8 1 1.5 10 0\n")
    assert list(mr.kitti_object(str(tmp_path))) == [os.path.basename(str(tmp_path))]
    assert mr.coco_people(str(tmp_path)) == {} and mr.kitti_tracking(str(tmp_path)) == {}


def test_coco_files_without_person_boxes_are_skipped_and_an_image_is_scored_once(tmp_path, mr):
    folder = tmp_path / "coco"
    touch(str(folder / "a.jpg"))
    images = [{"id": 1, "file_name": "a.jpg"}]
    person = {"images": images, "categories": [{"id": 1, "name": "person"}],
              "annotations": [{"image_id": 1, "category_id": 1, "bbox": [0, 0, 10, 40]}]}
    (folder / "captions.json").write_text(json.dumps({"images": images, "annotations": [
        {"image_id": 1, "id": 5, "caption": "a man on a bench"}]}))
    (folder / "cars.json").write_text(json.dumps({"images": images, "categories": [{"id": 1, "name": "car"}],
                                                  "annotations": [{"image_id": 1, "category_id": 1,
                                                                   "bbox": [0, 0, 10, 10]}]}))
    (folder / "instances.json").write_text(json.dumps(person))
    (folder / "person_keypoints.json").write_text(json.dumps(person))  # the same people again
    sets = mr.coco_people(str(tmp_path))
    assert list(sets) == ["coco"]
    (image,) = sets["coco"]
    assert image.people == [[0, 0, 10, 40]]


def test_a_kitti_folder_s_own_subfolders_are_not_data_sets_of_their_own(tmp_path, mr):
    kitti = tmp_path / "kitti"
    touch(str(kitti / "image_2" / "000001.png"))
    (kitti / "label_2").mkdir()
    (kitti / "label_2" / "000001.txt").write_text("Pedestrian 0.00 0 0.1 1 2 3 4 1.7 0.6 0.8 1 1.5 10 0\n")
    inner = kitti / "image_2" / "backup"  # a KITTI layout inside it: part of it
    touch(str(inner / "image_2" / "000001.png"))
    (inner / "label_2").mkdir()
    (inner / "label_2" / "000001.txt").write_text("Pedestrian 0.00 0 0.1 1 2 3 4 1.7 0.6 0.8 1 1.5 10 0\n")
    assert list(mr.kitti_object(str(tmp_path))) == ["kitti"]


def test_a_tracking_sequence_without_label_lines_is_not_labelled(tmp_path, mr):
    touch(str(tmp_path / "image_02" / "0001" / "000000.png"))
    (tmp_path / "label_02").mkdir()
    (tmp_path / "label_02" / "0001.txt").write_text("")
    assert mr.kitti_tracking(str(tmp_path)) == {}


def test_nuscenes_own_tables_give_each_camera_keyframe_its_people_projected_and_clipped(tmp_path, mr):
    car, car_yaw = (100.0, 50.0), math.radians(30)

    def world(x, y):  # the car's frame -> the global frame
        return (car[0] + math.cos(car_yaw) * x - math.sin(car_yaw) * y,
                car[1] + math.sin(car_yaw) * x + math.cos(car_yaw) * y, 0.9)

    # the LiDAR's keyframe of the same sample was taken 2 m further back: each image has its own pose
    frames = [("CAM_FRONT", 1000, True, 0, car + (car_yaw,)), ("CAM_FRONT", 1083, False, 0, car + (car_yaw,)),
              ("LIDAR_TOP", 800, True, 0, world(-2.0, 0.0)[:2] + (car_yaw,))]
    # the camera 1.5 m ahead and up, looking forward: optical x right, y down, z forward
    sensors = {"CAM_FRONT": ((1.5, 0.0, 1.5), [0.5, -0.5, 0.5, -0.5], [[1000, 0, 800], [0, 1000, 450], [0, 0, 1]]),
               "LIDAR_TOP": ((0.9, 0.0, 1.8), [1.0, 0.0, 0.0, 0.0], [])}
    size = (0.6, 1.0, 1.8)  # w, l, h: 1 m long along the car's axis, 10 m ahead of the camera
    annotations = [(0, "human.pedestrian.adult", world(11.5, 0.0), size, car_yaw, [], "4"),
                   (0, "human.pedestrian.child", world(6.5, 4.0), size, car_yaw, [], "3"),    # cut by the image's edge
                   (0, "human.pedestrian.adult", world(20.0, 3.0), size, car_yaw, [], "1"),   # 0-40% visible
                   (0, "vehicle.bicycle", world(15.0, -3.0), size, car_yaw, ["cycle.with_rider"], "4"),
                   (0, "human.pedestrian.stroller", world(18.0, -1.0), size, car_yaw, [], "4"),
                   (0, "human.pedestrian.adult", world(-10.0, 0.0), size, car_yaw, [], "4"),  # behind the camera
                   (0, "vehicle.car", world(25.0, -6.0), (1.8, 4.5, 1.5), car_yaw, [], "4")]
    files = write_nuscenes(str(tmp_path / "nuscenes"), frames, sensors, annotations, samples=1)
    for f in files:
        touch(f)
    sets = mr.nuscenes_images(str(tmp_path))
    (image,) = sets["nuscenes"]  # the sweep is not a labelled image, the LiDAR's no image
    assert image.path == files[0] and image.match_iou == 0.3
    # corners 9.5-10.5 m deep, 0.3 m to either side, 0.3 m above to 1.5 m below the camera
    assert [round(v, 2) for v in image.people[0]] == [768.42, 418.42, 831.58, 607.89]
    # the child, 5 m ahead and 4 m left, cut by the image's left edge: the corners' hull clipped to
    # the image, then boxed (the corners' box clipped would reach 383.33-783.33)
    assert [round(v, 2) for v in image.people[1]] == [0.0, 385.14, 127.27, 774.32]
    assert len(image.people) == 2 and len(image.ignore) == 3  # the hidden pedestrian, the cyclist, the stroller
    assert mr.kitti_object(str(tmp_path)) == {}  # its subfolders are not searched


def test_coco_s_own_layout_finds_the_images_of_a_split_beside_the_annotations(tmp_path, mr):
    coco = tmp_path / "coco"
    touch(str(coco / "val2017" / "000000000139.jpg"))
    touch(str(coco / "images" / "train2017" / "000000000009.jpg"))
    (coco / "annotations").mkdir()
    for split, image in (("val2017", "000000000139.jpg"), ("train2017", "000000000009.jpg")):
        (coco / "annotations" / ("instances_%s.json" % split)).write_text(json.dumps({
            "categories": [{"id": 1, "name": "person"}], "images": [{"id": 1, "file_name": image}],
            "annotations": [{"image_id": 1, "category_id": 1, "bbox": [1, 2, 10, 40]}]}))
    sets = mr.coco_people(str(tmp_path))
    found = sorted(os.path.relpath(i.path, str(coco)) for images in sets.values() for i in images)
    assert found == ["images/train2017/000000000009.jpg", "val2017/000000000139.jpg"]


def test_a_kitti_raw_drive_gives_its_frames_the_tracklets_projected_into_image_02_as_one_sequence(tmp_path, mr):
    drive = tmp_path / "2011_09_26" / "2011_09_26_drive_0001_sync"
    for k in range(3):
        touch(str(drive / "image_02" / "data" / ("%010d.png" % k)))  # no PNG header: KITTI's 1242 x 375

    def tracklet(kind, poses, h=1.75, w=0.6, l=1.2, first=0):
        items = "".join("<item><tx>%g</tx><ty>%g</ty><tz>-1.73</tz><rx>0</rx><ry>0</ry><rz>%g</rz><state>1</state>"
                        "<occlusion>%d</occlusion><truncation>0</truncation></item>" % p for p in poses)
        return ("<item><objectType>%s</objectType><h>%g</h><w>%g</w><l>%g</l><first_frame>%d</first_frame>"
                "<poses><count>%d</count><item_version>2</item_version>%s</poses><finished>1</finished></item>"
                % (kind, h, w, l, first, len(poses), items))
    turned = math.pi / 2  # the pedestrian's 1.2 m length along the velodyne's y: across the camera's view
    (drive / "tracklet_labels.xml").write_text(
        '<?xml version="1.0" encoding="UTF-8" standalone="yes" ?><boost_serialization><tracklets><count>4</count>'
        + tracklet("Pedestrian", [(10, 1, turned, 0), (10, 1, turned, 0)])
        + tracklet("Pedestrian", [(12, -3, 0, 2)], first=1)      # fully occluded in frame 1
        + tracklet("Cyclist", [(15, 4, 0, 0)], l=1.8, first=1)
        + tracklet("Pedestrian", [(-8, 0, 0, 0)], first=2)       # behind the car: not in the image
        + "</tracklets></boost_serialization>\n")
    # the camera at the velodyne, looking along its x (velodyne x forward, y left, z up -> camera x
    # right, y down, z forward); fx = fy = 700, centre (600, 180)
    (drive.parent / "calib_cam_to_cam.txt").write_text(
        "calib_time: 09-Jan-2012 13:57:47\nR_rect_00: 1 0 0 0 1 0 0 0 1\nP_rect_02: 700 0 600 0 0 700 180 0 0 0 1 0\n")
    (drive.parent / "calib_velo_to_cam.txt").write_text("calib_time: 15-Mar-2012 11:37:16\nR: 0 -1 0 0 0 -1 1 0 0\nT: 0 0 0\n")
    sets = mr.kitti_raw_images(str(tmp_path))
    assert list(sets) == ["2011_09_26/2011_09_26_drive_0001_sync"]
    frames = sets["2011_09_26/2011_09_26_drive_0001_sync"]
    assert [os.path.basename(f.path) for f in frames] == ["%010d.png" % k for k in range(3)]
    assert all(f.sequence and f.labelled and f.match_iou == 0.3 for f in frames)  # projected 3-D boxes
    # 10 m ahead, 1 m left, 1.2 m across: x from -1.6 to -0.4 m at depths 9.7-10.3 m; from the road
    # (1.73 m below) to 1.75 m above it
    assert [round(v, 2) for v in frames[0].people[0]] == [484.54, 178.56, 572.82, 304.85]
    assert len(frames[0].people) == 1 and frames[0].ignore == []
    assert len(frames[1].people) == 1 and len(frames[1].ignore) == 2   # the hidden pedestrian, the cyclist
    assert frames[2].people == [] and frames[2].ignore == []            # the tracklets ended or behind
