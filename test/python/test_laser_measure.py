"""scripts/laser_measure.py measures every leg_tracker bag it finds, not only the ones it was split on;
a bag belongs to the split by its content, not its name."""
import hashlib
import os
import subprocess

import laser_eval as le
import laser_measure as lm

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
MAKE_DEMO_BAG = os.path.join(os.environ.get("RF_WORKSPACE", os.path.join(ROOT, ".ws")), "devel", "lib", "reliability_fusion",
                             "make_demo_bag")


def write(path, content=b""):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(content)
    return path


def test_every_annotated_positive_bag_is_measured_and_one_the_split_does_not_hold_is_new(tmp_path, monkeypatch):
    folder = tmp_path / "training_scans_res0.33"
    for name in ("positive_7_extracted.bag", "positive_1_extracted.bag", "positive_12_extracted.bag",
                 "positive_5.bag", "positive_x_extracted.bag"):
        write(str(folder / name), name.encode())
    bags = lm.positive_bags(str(tmp_path))
    assert [(k, os.path.basename(p)) for k, p in bags] == [
        (1, "positive_1_extracted.bag"), (7, "positive_7_extracted.bag"), (12, "positive_12_extracted.bag")]
    # same names as the split's bags, other content: new
    assert [lm.split_of(k, p) for k, p in bags] == ["new", "new", "new"]
    # the split's own content: its split
    sha = {n: hashlib.sha1(n.encode()).hexdigest()[:16] for n in ("positive_1_extracted.bag", "positive_7_extracted.bag")}
    monkeypatch.setattr(le, "SPLIT_SHA1", sha)
    assert [lm.split_of(k, p) for k, p in bags] == ["training", "held out", "new"]


def test_the_split_s_empty_rooms_keep_their_lasers_and_another_empty_room_bag_is_measured_on_its_own(
        tmp_path, monkeypatch):
    write(str(tmp_path / le.NEGATIVE), b"the split's empty rooms")
    monkeypatch.setattr(le, "SPLIT_SHA1", {"negative_2.bag": hashlib.sha1(b"the split's empty rooms").hexdigest()[:16]})
    # a real bag with a 2-D laser on /scan, made by the project's demo-bag tool
    other = str(tmp_path / "training_scans_res0.33" / "negative_5.bag")
    subprocess.run([MAKE_DEMO_BAG, other, "--seconds", "1", "--camera-rate", "1", "--lidar-rate", "1",
                    "--laser-rate", "5"], check=True, stdout=subprocess.DEVNULL)
    runs = [(os.path.basename(b), t, s) for b, t, s in lm.negative_runs(str(tmp_path))]
    assert runs == [("negative_2.bag", "/left_scan", "training"), ("negative_2.bag", "/right_scan", "training"),
                    ("negative_2.bag", "/rear_scan", "held out"), ("negative_5.bag", "/scan", "new")]


def test_a_folder_without_recordings_has_nothing_to_measure(tmp_path):
    assert lm.positive_bags(str(tmp_path)) == [] and lm.negative_runs(str(tmp_path)) == []
