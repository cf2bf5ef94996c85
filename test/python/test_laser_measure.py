"""scripts/laser_measure.py measures every leg_tracker bag it finds, not only the ones it was split on."""
import os

import laser_eval as le
import laser_measure as lm


def touch(path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    open(path, "wb").close()
    return path


def test_every_annotated_positive_bag_is_measured_and_an_unknown_one_is_new(tmp_path):
    for name in ("positive_7_extracted.bag", "positive_1_extracted.bag", "positive_12_extracted.bag",
                 "positive_5.bag", "positive_x_extracted.bag"):
        touch(str(tmp_path / "training_scans_res0.33" / name))
    bags = lm.positive_bags(str(tmp_path))
    assert [(k, os.path.basename(p)) for k, p in bags] == [
        (1, "positive_1_extracted.bag"), (7, "positive_7_extracted.bag"), (12, "positive_12_extracted.bag")]
    assert [lm.split_of(k) for k, _ in bags] == ["training", "held out", "new"]


def test_the_known_empty_rooms_keep_their_split_by_laser(tmp_path):
    touch(str(tmp_path / le.NEGATIVE))
    runs = lm.negative_runs(str(tmp_path))
    assert [(os.path.basename(b), t, s) for b, t, s in runs] == [
        ("negative_2.bag", "/left_scan", "training"), ("negative_2.bag", "/right_scan", "training"),
        ("negative_2.bag", "/rear_scan", "held out")]


def test_a_folder_without_recordings_has_nothing_to_measure(tmp_path):
    assert lm.positive_bags(str(tmp_path)) == [] and lm.negative_runs(str(tmp_path)) == []
