"""Small inputs in the formats evaluate writes, for the tests of the report scripts, and nuScenes'
tables for the tests of the measurement scripts."""
import json
import math
import os

EVAL_HEADER = ("section,row,pattern,mu_s,sigma_s,theta,prior_mean,prior_std,window,positives,method,process_noise,"
               "seeds,acc_mean,acc_std,prec_mean,prec_std,rec_mean,rec_std,spec_mean,spec_std,tp_mean,fp_mean,"
               "tn_mean,fn_mean,thesis_acc,thesis_prec,thesis_rec,thesis_spec")


def eval_row(section, row, method, q, acc, prec, rec, spec, config=("1", "llll", "hhhh", "0.75", "0.50", "0.05", "5"),
             positives=260, thesis=("", "", "", ""), fp=0.0):
    cells = [section, str(row) if row else ""] + list(config) + [str(positives), method, q, "20"]
    for v in (acc, prec, rec, spec):
        cells += ["%.4f" % v, "0.0100"]
    cells += ["1.00", "%.2f" % fp, "1.00", "1.00"] + list(thesis)
    return ",".join(cells)


def write(path, lines):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def yaw_quaternion(yaw):
    """[w, x, y, z] of a rotation by yaw (rad) about z."""
    return [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]


def write_nuscenes(root, frames, sensors, annotations, samples, version="v1.0-mini"):
    """nuScenes' own tables of one scene under root/version/ (the devkit's schema), and the file
    names of its sample_data; the caller writes the files.
    frames: [(channel, timestamp in us, is_key_frame, sample index, car pose (x, y, yaw) in the
    global frame)], a keyframe's file under samples/CHANNEL/, a sweep's under sweeps/CHANNEL/;
    sensors: {channel: (translation on the car, rotation [w, x, y, z], camera intrinsic or [])};
    annotations: [(sample index, category, centre (x, y, z) global, size [w, l, h], yaw, attributes,
    visibility '1'-'4')]; samples: how many keyframes the scene has."""
    tables = {name: [] for name in ("scene", "sample", "sample_data", "ego_pose", "calibrated_sensor", "category",
                                    "instance", "attribute", "sample_annotation")}
    tables["scene"].append({"token": "scene-token", "name": "scene-0001", "nbr_samples": samples})
    for k in range(samples):
        tables["sample"].append({"token": "sample%d" % k, "scene_token": "scene-token", "timestamp": k,
                                 "prev": "sample%d" % (k - 1) if k else "", "next": "sample%d" % (k + 1) if k + 1 < samples else ""})
    for channel, (translation, rotation, intrinsic) in sensors.items():
        tables["calibrated_sensor"].append({"token": "cs-" + channel, "sensor_token": "sensor-" + channel,
                                            "translation": list(translation), "rotation": list(rotation),
                                            "camera_intrinsic": intrinsic})
    files = []
    for n, (channel, stamp, key, sample, (x, y, yaw)) in enumerate(frames):
        name = "%s/%s/n000-2026-12-15__%s__%d.%s" % ("samples" if key else "sweeps", channel, channel, stamp,
                                                      "pcd.bin" if channel.startswith("LIDAR") else "jpg")
        tables["ego_pose"].append({"token": "ego%d" % n, "timestamp": stamp, "translation": [x, y, 0.0],
                                   "rotation": yaw_quaternion(yaw)})
        tables["sample_data"].append({"token": "sd%d" % n, "sample_token": "sample%d" % sample, "ego_pose_token": "ego%d" % n,
                                      "calibrated_sensor_token": "cs-" + channel, "timestamp": stamp,
                                      "is_key_frame": key, "filename": name, "width": 1600 if "CAM" in channel else 0,
                                      "height": 900 if "CAM" in channel else 0})
        files.append(os.path.join(root, name))
    categories = sorted({a[1] for a in annotations})
    attributes = sorted({t for a in annotations for t in a[5]})
    tables["category"] = [{"token": "cat-" + c, "name": c} for c in categories]
    tables["attribute"] = [{"token": "attr-" + t, "name": t} for t in attributes]
    for n, (sample, category, centre, size, yaw, attrs, visibility) in enumerate(annotations):
        tables["instance"].append({"token": "inst%d" % n, "category_token": "cat-" + category})
        tables["sample_annotation"].append({
            "token": "ann%d" % n, "sample_token": "sample%d" % sample, "instance_token": "inst%d" % n,
            "translation": list(centre), "size": list(size), "rotation": yaw_quaternion(yaw),
            "attribute_tokens": ["attr-" + t for t in attrs], "visibility_token": visibility,
            "num_lidar_pts": 40, "num_radar_pts": 0})
    os.makedirs(os.path.join(root, version), exist_ok=True)
    for name, rows in tables.items():
        with open(os.path.join(root, version, name + ".json"), "w") as f:
            json.dump(rows, f)
    for f in files:
        os.makedirs(os.path.dirname(f), exist_ok=True)
    return files
