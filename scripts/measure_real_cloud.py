"""The point-cloud scorer on real labelled recordings: one function per data set (scripts/measure-real-cloud).

Each data-set function runs score_clouds on the set's clouds and returns a Result: the people
(labelled pedestrians and cyclists) within the evaluation range and how many of them a cluster
scoring >= 0.5 matched, the clusters scoring >= 0.5 that matched nobody (false positives), the
frames whose tracked cluster (field of view: the camera's, +-fov degrees around forward) was a
labelled person (of the frames where something is tracked or a labelled person with LiDAR points
is within FAR_RANGE in the field of view), and (score, is_person) for every cluster whose truth
is known (the reliability table). A cluster matches a labelled 3-D box when its centroid lies
within the box's footprint grown by MARGIN metres.
"""
import argparse
import csv
import glob
import json
import math
import os
import struct
import subprocess
import sys
import tempfile

import numpy as np

MARGIN = 0.3  # m around a labelled box's footprint
FOUND = 0.5   # score of a found person
FAR_RANGE = 25.0  # m: the far people (street pedestrians and cyclists) are counted apart
EGO_RADIUS = 2.5  # m: nuScenes clouds hold the car's own roof and body within this of the LiDAR


class Result:
    def __init__(self, name):
        self.name = name
        self.frames = 0
        self.people = 0          # labelled people within range (None: not labelled)
        self.found = 0
        self.far_people = 0      # labelled people within FAR_RANGE (None: not labelled)
        self.far_found = 0
        self.far_false_positives = 0
        self.false_positives = 0  # None: the set has unlabelled people
        self.tracked_frames = 0   # frames where the tracked-person check applies
        self.tracked_hits = 0
        self.scores = []          # (score, is_person)
        self.note = ''


def run_score_clouds(tool, args, extra):
    clouds = sum(1 for x in args if os.path.isfile(x))
    if clouds >= 100:  # a long sequence: about 10-30 ms a cloud
        print('measure-real-cloud:   %d clouds in one sequence' % clouds, file=sys.stderr)
    with tempfile.TemporaryDirectory() as tmp:
        clusters = os.path.join(tmp, 'clusters.csv')
        cmd = [tool] + args + ['--clusters', clusters] + extra
        out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True).stdout
        tracks = list(csv.DictReader(out.splitlines()))
        rows = list(csv.DictReader(open(clusters)))
    frames = {}
    for r in rows:
        for k in r:
            r[k] = float(r[k])
        frames.setdefault(int(r['cloud']), []).append(r)
    return tracks, [frames.get(i, []) for i in range(len(tracks))]


def in_box(x, y, box, margin=MARGIN):
    """box: dict with centre (x, y), l, w, yaw; is (x, y) within its footprint grown by margin?"""
    dx, dy = x - box['x'], y - box['y']
    c, s = math.cos(box['yaw']), math.sin(box['yaw'])
    u, v = dx * c + dy * s, -dx * s + dy * c
    return abs(u) <= box['l'] / 2 + margin and abs(v) <= box['w'] / 2 + margin


def evaluate_labelled(result, clusters, people, ignore, range_limit, fov, tracked_row):
    """One labelled frame. people / ignore: boxes in the cloud's frame with 'range' and 'azimuth'
    (degrees from the field of view's forward axis) and 'points' (LiDAR points in the box)."""
    result.frames += 1
    for box in people:
        found = any(c['score'] >= FOUND and in_box(c['x'], c['y'], box) for c in clusters)
        if box['range'] <= range_limit and box['points'] > 0:
            result.people += 1
            result.found += found
        if box['range'] <= FAR_RANGE and box['points'] > 0:
            result.far_people += 1
            result.far_found += found
    for c in clusters:
        person = any(in_box(c['x'], c['y'], b) for b in people)
        if not person and any(in_box(c['x'], c['y'], b) for b in ignore):
            continue
        result.scores.append((c['score'], person, c['likeness']))
        if c['score'] >= FOUND and not person and c['range'] <= range_limit:
            result.false_positives += 1
        if c['score'] >= FOUND and not person and c['range'] <= FAR_RANGE:
            result.far_false_positives += 1
    # the check applies where a labelled person is seen within FAR_RANGE in the field of view (the
    # scorer's own max_range is 30 m: a person 60 m away is not one to track), or something is tracked
    visible = [b for b in people if abs(b['azimuth']) <= fov and b['points'] > 0 and b['range'] <= FAR_RANGE]
    if visible or tracked_row is not None:
        result.tracked_frames += 1
        if tracked_row is not None and any(in_box(tracked_row['x'], tracked_row['y'], b) for b in people):
            result.tracked_hits += 1


PEOPLE_CLASSES = ('Pedestrian', 'Cyclist', 'Person_sitting', 'Person')  # 'Person': KITTI tracking's sitting person


def kitti_tracking_labels(path):
    """{frame: [label fields in the object format]} of a KITTI tracking label file (frame track_id
    type ...: the first two fields dropped)."""
    by_frame = {}
    for line in open(path):
        f = line.split()
        if len(f) >= 17:
            by_frame.setdefault(int(f[0]), []).append(f[2:])
    return by_frame


def image_point(cluster, calib, width, height):
    """The cluster's centroid in the camera image (u, v), or None when it is outside it."""
    R0, Tr, P2 = calib
    u = project(P2, R0, Tr, (cluster['x'], cluster['y'], cluster['z']))
    return u if u is not None and 0 <= u[0] < width and 0 <= u[1] < height else None


def kitti_frame(result, velodyne, clusters, calib, labels, image, range_limit, fov):
    """One labelled KITTI frame: its velodyne file, the clusters score_clouds wrote for it, its calib
    (R0, Tr, P2), its label lines in the object format (type ... h w l x y z ry) and its image (for
    the camera's view: clusters outside it are unlabelled)."""
    boxes, dontcare = kitti_boxes(labels, calib[0], calib[1])
    points = np.fromfile(velodyne, dtype=np.float32).reshape(-1, 4)[:, :3]
    width, height = image_size(image)
    for box in boxes:
        box['points'] = points_in_box(points, box)
    people = [x for x in boxes if x['cls'] in PEOPLE_CLASSES]
    ignore = [x for x in boxes if x not in people and x['cls'] in ('Misc', 'DontCare')]
    seen = []
    for c in clusters:
        u = image_point(c, calib, width, height)
        if u is None:
            continue
        if any(d[0] <= u[0] <= d[2] and d[1] <= u[1] <= d[3] for d in dontcare) and \
                not any(in_box(c['x'], c['y'], p) for p in people):
            continue
        seen.append(c)
    tracked = next((c for c in clusters if c['tracked'] == 1), None)
    evaluate_labelled(result, seen, people, ignore, range_limit, fov, tracked)


def kitti(path, tool, fov, range_limit, extra):
    """KITTI object layout: velodyne*/NAME.bin (HDL-64, float32 x y z i), label_2/NAME.txt, calib/NAME.txt
    (3-D boxes h w l x y z ry in the rectified camera frame -> velodyne with R0_rect, Tr_velo_to_cam).
    Frames are independent snapshots; DontCare regions and boxes of other classes are ignored when
    a cluster falls in them; clusters outside the image are unlabelled. One velodyne folder is
    scored: velodyne/ (KITTI's own) if it holds frames, else velodyne_reduced/ (cropped to the
    camera's view, as mmdetection3d writes it), else the first velodyne*/; a frame without its
    label or calib file is left out."""
    result = Result(os.path.basename(path.rstrip('/')))
    folders = sorted(glob.glob(os.path.join(path, 'velodyne*')), key=lambda f: (
        os.path.basename(f) != 'velodyne', os.path.basename(f) != 'velodyne_reduced', f))
    folders = [f for f in folders if glob.glob(os.path.join(f, '*.bin'))]
    bins = [b for b in sorted(glob.glob(os.path.join(folders[0], '*.bin'))) if all(
        os.path.isfile(os.path.join(path, sub, os.path.basename(b)[:-4] + '.txt')) for sub in ('label_2', 'calib'))] \
        if folders else []
    if not bins:
        return None
    tracks, frames = run_score_clouds(tool, bins + ['--each', '--fov-min', str(-fov), '--fov-max', str(fov)], extra)
    for b, clusters in zip(bins, frames):
        name = os.path.splitext(os.path.basename(b))[0]
        calib = kitti_calib(os.path.join(path, 'calib', name + '.txt'))
        labels = [line.split() for line in open(os.path.join(path, 'label_2', name + '.txt'))]
        kitti_frame(result, b, clusters, calib, labels, os.path.join(path, 'image_2', name + '.png'), range_limit, fov)
    return result


def kitti_tracking(path, tool, fov, range_limit, extra):
    """KITTI tracking layout: velodyne/SEQ/FRAME.bin, label_02/SEQ.txt (one line per box: frame
    track_id type ... h w l x y z ry), calib/SEQ.txt (R_rect, Tr_velo_cam) and, for the camera's
    view, image_02/SEQ/FRAME.png. Each sequence is scored as one sequence (the tracker runs across
    its frames, as on a robot); every frame is then judged as a KITTI object frame, matched to its
    label lines by the frame number of its file name. Frames without a label line are frames
    without a labelled object; a sequence without any label line (KITTI's own have DontCare lines)
    is not labelled and is left out."""
    sequences = []
    for folder in sorted(glob.glob(os.path.join(path, 'velodyne', '*'))):
        seq = os.path.basename(folder)
        bins = sorted(glob.glob(os.path.join(folder, '*.bin')))
        labels = os.path.join(path, 'label_02', seq + '.txt')
        calib = os.path.join(path, 'calib', seq + '.txt')
        if bins and os.path.exists(labels) and os.path.exists(calib):
            sequences.append((seq, bins, labels, calib))
    if not sequences:
        return None
    result = Result('%s (%d sequence%s)' % (os.path.basename(path.rstrip('/')), len(sequences),
                                            's' if len(sequences) > 1 else ''))
    for seq, bins, labels, calib in sequences:
        by_frame = kitti_tracking_labels(labels)
        if not by_frame:
            continue
        tracks, frames = run_score_clouds(tool, bins + ['--fov-min', str(-fov), '--fov-max', str(fov)], extra)
        calibration = kitti_calib(calib)
        for b, clusters in zip(bins, frames):
            name = os.path.splitext(os.path.basename(b))[0]
            kitti_frame(result, b, clusters, calibration, by_frame.get(int(name), []),
                        os.path.join(path, 'image_02', seq, name + '.png'), range_limit, fov)
    return result


def kitti_raw_tracklets(xml_path):
    """{frame: [box]} from a KITTI raw tracklet_labels.xml: every tracklet's pose at each frame it
    spans (first_frame + k), boxes in the velodyne frame (tx, ty, tz the bottom centre, rz the yaw)."""
    import xml.etree.ElementTree as ET
    frames = {}
    root = ET.parse(xml_path).getroot()
    tracklets = root.find('tracklets') if root.tag != 'tracklets' else root
    for item in tracklets.findall('item'):
        cls = item.findtext('objectType', '').strip()
        h, w, l = (float(item.findtext(k, '0')) for k in ('h', 'w', 'l'))
        first = int(item.findtext('first_frame', '0'))
        poses = item.find('poses')
        for k, pose in enumerate(poses.findall('item') if poses is not None else []):
            tx, ty, tz, rz = (float(pose.findtext(n, '0')) for n in ('tx', 'ty', 'tz', 'rz'))
            frames.setdefault(first + k, []).append(dict(
                cls=cls, x=tx, y=ty, z=tz + h / 2, l=l, w=w, h=h, yaw=rz, range=math.hypot(tx, ty),
                azimuth=math.degrees(math.atan2(ty, tx)), truncation=int(float(pose.findtext('truncation', '0'))),
                occlusion=int(float(pose.findtext('occlusion', '0')))))
    return frames


def kitti_raw_calib(drive):
    """(R0, Tr, P2) from the date folder's calib_cam_to_cam.txt (R_rect_00, P_rect_02) and
    calib_velo_to_cam.txt (R, T), beside the drive folder; None when they are not there."""
    date = os.path.dirname(os.path.abspath(drive))
    c = {}
    for name in ('calib_cam_to_cam.txt', 'calib_velo_to_cam.txt'):
        path = os.path.join(date, name)
        if not os.path.isfile(path):
            return None
        for line in open(path):
            if ':' in line:
                k, v = line.split(':', 1)
                try:
                    c[k.strip()] = np.array([float(x) for x in v.split()])
                except ValueError:
                    pass  # calib_time: a date
    if not all(k in c for k in ('R_rect_00', 'P_rect_02', 'R', 'T')):
        return None
    R0 = np.eye(4)
    R0[:3, :3] = c['R_rect_00'].reshape(3, 3)
    Tr = np.eye(4)
    Tr[:3, :3] = c['R'].reshape(3, 3)
    Tr[:3, 3] = c['T']
    return R0, Tr, c['P_rect_02'].reshape(3, 4)


PEOPLE_TRACKLETS = ('Pedestrian', 'Person (sitting)', 'Person_sitting', 'Cyclist')


def kitti_raw(path, tool, fov, range_limit, extra):
    """KITTI raw drive: velodyne_points/data/FRAME.bin, tracklet_labels.xml (the labelled objects in
    the camera's view, in the velodyne frame) and, for the camera's view, the date folder's
    calibration and image_02/data/. Scored as one sequence (the tracker runs across the frames).
    Clusters outside the camera's image are unlabelled (without the calibration: outside the field
    of view); Misc boxes are ignored."""
    bins = sorted(glob.glob(os.path.join(path, 'velodyne_points', 'data', '*.bin')))
    xml_path = os.path.join(path, 'tracklet_labels.xml')
    if not bins or not os.path.isfile(xml_path):
        return None
    boxes = kitti_raw_tracklets(xml_path)
    calib = kitti_raw_calib(path)
    result = Result(os.path.basename(path.rstrip('/')))
    tracks, frames = run_score_clouds(tool, bins + ['--fov-min', str(-fov), '--fov-max', str(fov)], extra)
    for b, clusters in zip(bins, frames):
        name = os.path.splitext(os.path.basename(b))[0]
        here = boxes.get(int(name), [])
        points = np.fromfile(b, dtype=np.float32).reshape(-1, 4)[:, :3]
        for box in here:
            box['points'] = points_in_box(points, box)
        people = [x for x in here if x['cls'] in PEOPLE_TRACKLETS and x['truncation'] != 2]
        ignore = [x for x in here if x not in people]
        if calib is not None:
            width, height = image_size(os.path.join(path, 'image_02', 'data', name + '.png'))
            seen = [c for c in clusters if image_point(c, calib, width, height) is not None]
        else:
            seen = [c for c in clusters if abs(c['azimuth']) <= fov]
        tracked = next((c for c in clusters if c['tracked'] == 1), None)
        evaluate_labelled(result, seen, people, ignore, range_limit, fov, tracked)
    return result


def kitti_calib(path):
    """R0 (rectification), Tr (velodyne -> camera) and P2 from a KITTI calib file: the object
    layout's 'R0_rect:' and 'Tr_velo_to_cam:', or the tracking layout's 'R_rect' and 'Tr_velo_cam'."""
    c = {}
    for line in open(path):
        f = line.replace(':', ' ', 1).split()
        if len(f) > 1:
            c[f[0]] = np.array([float(x) for x in f[1:]])
    R0 = np.eye(4)
    R0[:3, :3] = c['R0_rect' if 'R0_rect' in c else 'R_rect'].reshape(3, 3)
    Tr = np.eye(4)
    Tr[:3, :4] = c['Tr_velo_to_cam' if 'Tr_velo_to_cam' in c else 'Tr_velo_cam'][:12].reshape(3, 4)
    return R0, Tr, c['P2'].reshape(3, 4)


def kitti_boxes(labels, R0, Tr):
    """labels: the split lines of a KITTI object label file (type truncated occluded alpha x1 y1 x2 y2
    h w l x y z ry)."""
    velo_from_rect = np.linalg.inv(R0 @ Tr)
    boxes, dontcare = [], []
    for f in labels:
        if len(f) < 15:
            continue
        if f[0] == 'DontCare':
            dontcare.append([float(v) for v in f[4:8]])
            continue
        h, w, l, x, y, z, ry = map(float, f[8:15])
        centre = velo_from_rect @ np.array([x, y - h / 2, z, 1.0])  # KITTI's y is the box bottom, down
        boxes.append(dict(cls=f[0], x=centre[0], y=centre[1], z=centre[2], l=l, w=w, h=h, yaw=-ry - math.pi / 2,
                          range=math.hypot(centre[0], centre[1]),
                          azimuth=math.degrees(math.atan2(centre[1], centre[0]))))
    return boxes, dontcare


def project(P2, R0, Tr, xyz):
    u = P2 @ (R0 @ Tr @ np.array([xyz[0], xyz[1], xyz[2], 1.0]))
    return None if u[2] <= 0.1 else (u[0] / u[2], u[1] / u[2])


def image_size(png):
    try:
        with open(png, 'rb') as f:
            head = f.read(24)
        return struct.unpack('>II', head[16:24])
    except (OSError, struct.error):
        return 1242, 375


GROUND_CLEARANCE = 0.1  # m: points this close above a box's bottom are the ground it stands on


def points_in_box(points, box, margin=0.0):
    """LiDAR points on the labelled object: inside its box and more than GROUND_CLEARANCE above its
    bottom (a box stands on the road: the road under it is no sight of the person)."""
    d = points[:, :2] - np.array([box['x'], box['y']])
    c, s = math.cos(box['yaw']), math.sin(box['yaw'])
    u, v = d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c
    bottom = box['z'] - box['h'] / 2
    inside = (np.abs(u) <= box['l'] / 2 + margin) & (np.abs(v) <= box['w'] / 2 + margin) & \
             (points[:, 2] > bottom + GROUND_CLEARANCE) & (points[:, 2] <= bottom + box['h'])
    return int(inside.sum())


def nuscenes(path, tool, fov, range_limit, extra):
    """nuScenes keyframe: *LIDAR_TOP*.pcd.bin (32 beams, float32 x y z i ring) and
    annotations_from_pkl.json (mmdetection3d: instances[].bbox_3d [x y z l w h yaw] in the LiDAR
    frame, z the centre; label 7 pedestrian, 5 bicycle (every one: the form has no rider attribute);
    -1 ignored). The cloud is scored in the ego frame (lidar2ego) so that the field of view is about
    the car's forward axis, the front camera's, and without the points within EGO_RADIUS (the car
    itself)."""
    bins = sorted(glob.glob(os.path.join(path, '*LIDAR_TOP*.pcd.bin')))
    ann = os.path.join(path, 'annotations_from_pkl.json')
    if not bins or not os.path.exists(ann):
        return None
    result = Result(os.path.basename(path.rstrip('/')))
    sample = json.load(open(ann))['sample']
    T = np.array(sample['lidar_points']['lidar2ego'])
    tracks, frames = run_score_clouds(tool, bins[:1] + ego_frame_options(T, fov), extra)
    people, ignore = [], []
    for inst in sample['instances']:
        x, y, z, l, w, h, yaw_box = inst['bbox_3d']
        box = ego_box(x, y, z, l, w, h, yaw_box, inst.get('num_lidar_pts', 1), T)
        label = inst['bbox_label_3d']
        (people if label in (7, 5) else ignore if label == -1 else []).append(box)
    clusters = frames[0]
    tracked = next((c for c in clusters if c['tracked'] == 1), None)
    evaluate_labelled(result, clusters, people, ignore, range_limit, fov, tracked)
    return result


def ego_frame_options(T, fov):
    """score_clouds options for a LiDAR whose pose on the car is T (4x4, LiDAR -> ego): the cloud is
    scored in the ego frame (its forward axis the field of view's), without the points within
    EGO_RADIUS (the car itself)."""
    yaw = math.degrees(math.atan2(T[1, 0], T[0, 0]))
    pitch = math.degrees(-math.asin(max(-1.0, min(1.0, T[2, 0]))))
    roll = math.degrees(math.atan2(T[2, 1], T[2, 2]))
    transform = ','.join('%.6f' % v for v in (T[0, 3], T[1, 3], T[2, 3], yaw, pitch, roll))
    return ['--transform', transform, '--fov-min', str(-fov), '--fov-max', str(fov), '--min-range', str(EGO_RADIUS)]


def ego_box(x, y, z, l, w, h, yaw, points, T):
    """A labelled box in the LiDAR frame (centre x y z, length along yaw, width, height) with its
    range from the LiDAR and its azimuth about the LiDAR from the car's forward axis (T: LiDAR -> ego)."""
    e = T[:3, :3] @ np.array([x, y, z])
    return dict(x=x, y=y, z=z, l=l, w=w, h=h, yaw=yaw, points=points, range=math.hypot(x, y),
                azimuth=math.degrees(math.atan2(e[1], e[0])))


# ---- nuScenes' own tables (v1.0-mini, v1.0-trainval, ...), as its devkit reads them -----------------
NUSCENES_PEOPLE = ('human.pedestrian.adult', 'human.pedestrian.child', 'human.pedestrian.construction_worker',
                   'human.pedestrian.police_officer')
# a person on or with something: a detection there is neither found nor a false positive
NUSCENES_IGNORE = ('human.pedestrian.personal_mobility', 'human.pedestrian.stroller', 'human.pedestrian.wheelchair')


def quaternion_matrix(q):
    """The rotation matrix of a quaternion [w, x, y, z] (nuScenes' order)."""
    w, x, y, z = np.asarray(q, dtype=float) / (np.linalg.norm(q) or 1.0)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def pose_matrix(record):
    """4x4 of a nuScenes pose record (translation, rotation): child frame -> parent frame."""
    T = np.eye(4)
    T[:3, :3] = quaternion_matrix(record['rotation'])
    T[:3, 3] = record['translation']
    return T


class NuScenes:
    """The tables of a nuScenes data root (the folder holding samples/, sweeps/ and v1.0-*/): for each
    scene and sensor channel its sample_data in time order (keyframes and sweeps), each keyframe's
    annotations, and the poses that move a global box into a sensor's frame."""

    def __init__(self, root):
        self.root = root
        # the devkit's root may hold several versions side by side (v1.0-test's annotations are
        # empty; v1.0-mini's scenes are also in v1.0-trainval): the one with the most annotations
        versions = sorted(glob.glob(os.path.join(root, 'v1.0-*', 'sample_annotation.json')))
        version = max(versions, key=os.path.getsize)
        self.version = os.path.basename(os.path.dirname(version))
        if len(versions) > 1:
            print('nuScenes: the tables of %s (of %s)' % (self.version, ', '.join(
                os.path.basename(os.path.dirname(v)) for v in versions)), file=sys.stderr)
        load = lambda name: json.load(open(os.path.join(os.path.dirname(version), name + '.json')))
        index = lambda name: {r['token']: r for r in load(name)}
        self.samples, self.ego, self.calibrated = index('sample'), index('ego_pose'), index('calibrated_sensor')
        self.scenes = {r['token']: r.get('name', r['token']) for r in load('scene')}
        category = {r['token']: r['name'] for r in load('category')}
        instance = {r['token']: category[r['category_token']] for r in load('instance')}
        attribute = {r['token']: r['name'] for r in load('attribute')}
        self.annotations = {}
        for a in load('sample_annotation'):
            a['category'] = instance[a['instance_token']]
            a['attributes'] = [attribute[t] for t in a.get('attribute_tokens', [])]
            self.annotations.setdefault(a['sample_token'], []).append(a)
        self.data = load('sample_data')
        for d in self.data:  # samples/CHANNEL/FILE or sweeps/CHANNEL/FILE
            parts = d['filename'].replace('\\', '/').split('/')
            d['channel'] = parts[-2] if len(parts) >= 2 else ''

    def sequences(self, channel, keyframes_only=False):
        """[(scene name, [sample_data of the channel in time order, its file on disk])]: the files
        that are not on disk are left out (and the sweeps, keyframes_only)."""
        by_scene = {}
        for d in self.data:
            if d['channel'] == channel and (d['is_key_frame'] or not keyframes_only) and \
                    d['sample_token'] in self.samples and os.path.isfile(os.path.join(self.root, d['filename'])):
                by_scene.setdefault(self.samples[d['sample_token']]['scene_token'], []).append(d)
        return [(self.scenes.get(s, s), sorted(v, key=lambda d: d['timestamp'])) for s, v in sorted(
            by_scene.items(), key=lambda kv: min(d['timestamp'] for d in kv[1]))]

    def channels(self, prefix):
        """The keyframe channels (samples/CHANNEL/) whose names start with prefix, sorted."""
        return sorted({d['channel'] for d in self.data if d['is_key_frame'] and d['channel'].startswith(prefix)})

    def sensor_pose(self, d):
        """4x4 of the sensor of sample_data d: sensor -> ego."""
        return pose_matrix(self.calibrated[d['calibrated_sensor_token']])

    def boxes(self, d):
        """The annotations of keyframe d in its sensor's frame: (annotation, centre, rotation, size
        [w, l, h])."""
        to_sensor = np.linalg.inv(self.sensor_pose(d)) @ np.linalg.inv(pose_matrix(self.ego[d['ego_pose_token']]))
        out = []
        for a in self.annotations.get(d['sample_token'], []):
            centre = (to_sensor @ np.append(np.asarray(a['translation'], dtype=float), 1.0))[:3]
            out.append((a, centre, to_sensor[:3, :3] @ quaternion_matrix(a['rotation']), a['size']))
        return out


def nuscenes_kind(a):
    """'person' (a pedestrian, or a bicycle with its rider: a cyclist), 'ignore' (a motorcycle's
    rider, a stroller, a wheelchair, personal mobility) or 'other' (a parked bicycle among them)."""
    ridden = 'cycle.with_rider' in a['attributes']
    if a['category'] in NUSCENES_PEOPLE or (a['category'] == 'vehicle.bicycle' and ridden):
        return 'person'
    return 'ignore' if a['category'] in NUSCENES_IGNORE or (a['category'] == 'vehicle.motorcycle' and ridden) \
        else 'other'


def nuscenes_tables(path, tool, fov, range_limit, extra):
    """nuScenes' own layout (samples/LIDAR_TOP/, sweeps/LIDAR_TOP/, v1.0-*/ tables; 32 beams, 20 Hz).
    Each scene is scored as one sequence of all its LIDAR_TOP clouds, keyframes and sweeps (the
    tracker runs at the sensor's rate, as on a robot), in the ego frame as the mmdetection3d sample
    is; the keyframes (2 Hz) are judged against their annotations, moved from the global frame into
    the LiDAR's with the cloud's ego pose and the LiDAR's calibration. People, ignored and other
    boxes: nuscenes_kind."""
    db = NuScenes(path)
    scenes = [(name, chain) for name, chain in db.sequences('LIDAR_TOP') if any(d['is_key_frame'] for d in chain)]
    if not scenes:
        return None
    result = Result('%s (%d scene%s)' % (os.path.basename(path.rstrip('/')), len(scenes), 's' if len(scenes) > 1 else ''))
    for _, chain in scenes:
        T = db.sensor_pose(chain[0])
        files = [os.path.join(path, d['filename']) for d in chain]
        tracks, frames = run_score_clouds(tool, files + ego_frame_options(T, fov), extra)
        for d, clusters in zip(chain, frames):
            if not d['is_key_frame']:
                continue
            people, ignore = [], []
            for a, c, R, (w, l, h) in db.boxes(d):
                box = ego_box(c[0], c[1], c[2], l, w, h, math.atan2(R[1, 0], R[0, 0]), a.get('num_lidar_pts', 1), T)
                kind = nuscenes_kind(a)
                (people if kind == 'person' else ignore if kind == 'ignore' else []).append(box)
            tracked = next((c for c in clusters if c['tracked'] == 1), None)
            evaluate_labelled(result, clusters, people, ignore, range_limit, fov, tracked)
    return result


def tue(path, tool, fov, range_limit, extra):
    """tue_people_recognition/all_five_with_points.bag: an HSR head RGB-D camera (optical frame, no
    tf), five snapshots as one sequence; the person about 2 m in front is in every frame (no
    labels: the people behind are not counted either way). Found / tracked: a cluster scoring >= 0.5
    (the tracked cluster) within 1-3.5 m ahead and 0.8 m of the optical axis."""
    bag = os.path.join(path, 'all_five_with_points.bag')
    if not os.path.exists(bag):
        return None
    result = Result('tue_people_recognition')
    result.false_positives = None
    result.far_people = None
    tracks, frames = run_score_clouds(
        tool, ['--bag', bag, '--topic', '/hero/head_rgbd_sensor/depth_registered/points', '--up-axis', '-y'], extra)
    front = lambda c: 1.0 <= c['z'] <= 3.5 and abs(c['x']) <= 0.8
    for clusters in frames:
        result.frames += 1
        result.people += 1
        result.found += any(c['score'] >= FOUND and front(c) for c in clusters)
        result.tracked_frames += 1
        result.tracked_hits += any(c['tracked'] == 1 and front(c) for c in clusters)
        result.scores += [(c['score'], True, c['likeness']) for c in clusters if c['tracked'] == 1 and front(c)]
    result.note = 'front person only'
    return result


# The five people of pcl_five_people/five_people.pcd, labelled here from its colour image and
# depth: (x, z) in the optical frame (x right, z forward), the middle of each body (the visible
# back's median + 0.1 m). Left to right: green shirt, the woman beside him, white shirt, grey
# shirt, dark shirt (nearest). The rest of the scene (corridor walls, a white screen 4.7 m ahead,
# a poster board) holds no person.
FIVE_PEOPLE = [(-0.85, 2.12), (-0.53, 2.43), (-0.04, 2.88), (0.31, 2.65), (0.75, 1.91)]
PERSON_RADIUS = 0.5  # m: a cluster whose centroid is this close to a labelled person is that person


def pcl_five_people(path, tool, fov, range_limit, extra):
    """pcl_five_people/five_people.pcd: an organized Kinect cloud (optical frame) of five people walking
    away down a corridor 1.8-2.9 m away, two pairs of them shoulder to shoulder; labelled here
    (FIVE_PEOPLE): a person is found when a cluster scoring >= 0.5 of its own has its centroid
    within PERSON_RADIUS (one cluster is one person: a merged pair finds one of the two), any
    cluster scoring >= 0.5 near nobody is a false positive, the tracked cluster must be a person."""
    pcd = os.path.join(path, 'five_people.pcd')
    if not os.path.exists(pcd):
        return None
    result = Result('pcl_five_people')
    result.far_people = None
    tracks, frames = run_score_clouds(tool, [pcd, '--up-axis', '-y'], extra)
    clusters = frames[0]
    near = lambda c, px, pz: math.hypot(c['x'] - px, c['z'] - pz) <= PERSON_RADIUS
    result.frames = 1
    result.people = len(FIVE_PEOPLE)
    pairs = sorted((math.hypot(c['x'] - px, c['z'] - pz), i, k) for i, c in enumerate(clusters)
                   for k, (px, pz) in enumerate(FIVE_PEOPLE) if c['score'] >= FOUND and near(c, px, pz))
    used_clusters, found = set(), set()
    for _, i, k in pairs:
        if i not in used_clusters and k not in found:
            used_clusters.add(i)
            found.add(k)
    result.found = len(found)
    for c in clusters:
        person = any(near(c, px, pz) for px, pz in FIVE_PEOPLE)
        result.scores.append((c['score'], person, c['likeness']))
        if c['score'] >= FOUND and not person and c['range'] <= range_limit:
            result.false_positives += 1
    result.tracked_frames = 1
    result.tracked_hits = int(any(c['tracked'] == 1 and any(near(c, px, pz) for px, pz in FIVE_PEOPLE)
                                  for c in clusters))
    result.note = 'labelled here from the image'
    return result


def pcl_no_people(path, tool, fov, range_limit, extra):
    """pcl_no_people/*.pcd: three Kinect clouds of a desk scene without a person: every cluster is a
    negative, every cluster scoring >= 0.5 a false positive, any track a miss."""
    pcds = sorted(glob.glob(os.path.join(path, '*.pcd')))
    if not pcds:
        return None
    result = Result('pcl_no_people')
    result.people = None
    result.far_people = None
    tracks, frames = run_score_clouds(tool, pcds + ['--up-axis', '-y', '--each'], extra)
    for clusters in frames:
        result.frames += 1
        result.false_positives += sum(c['score'] >= FOUND for c in clusters)
        result.scores += [(c['score'], False, c['likeness']) for c in clusters]
        if any(c['tracked'] == 1 for c in clusters):
            result.tracked_frames += 1
    return result


def data_set(path):
    """The data-set functions for a folder, from its layout (any folder name; PCL's desk clouds by
    their folder's name): KITTI's object and tracking layouts may share a folder."""
    has = lambda *names: all(glob.glob(os.path.join(path, n)) for n in names)
    out = []
    if has('label_2', 'velodyne*', 'calib'):
        out.append(kitti)
    if has('label_02', 'velodyne', 'calib'):
        out.append(kitti_tracking)
    if has('velodyne_points/data', 'tracklet_labels.xml'):
        out.append(kitti_raw)
    if has('annotations_from_pkl.json', '*LIDAR_TOP*.pcd.bin'):
        out.append(nuscenes)
    if has('v1.0-*/sample_annotation.json', 'samples/LIDAR_TOP'):
        out.append(nuscenes_tables)
    if has('all_five_with_points.bag'):
        out.append(tue)
    if has('five_people.pcd'):
        out.append(pcl_five_people)
    if os.path.basename(path.rstrip('/')) == 'pcl_no_people' and has('*.pcd'):
        out.append(pcl_no_people)
    return out


def data_sets(folder):
    """(path, function) of every data set at or below the folder, found by layout; a data set's own
    subfolders are not searched again."""
    own = data_set(folder)
    if own:
        return [(folder, f) for f in own]
    out = []
    for d in sorted(glob.glob(os.path.join(folder, '*'))):
        if os.path.isdir(d) and not os.path.basename(d).startswith('.'):
            out += data_sets(d)
    return out


def reliability_table(scores):
    rows = []
    for k in range(10):
        lo, hi = k / 10, (k + 1) / 10
        inside = [p for s, p, _ in scores if lo <= s < hi or (k == 9 and s == 1.0)]
        rows.append((lo, hi, len(inside), sum(inside)))
    return rows


def fmt(n, d):
    return '-' if n is None or d is None else '%d/%d (%.0f%%)' % (n, d, 100.0 * n / d) if d else '0/0'


def print_report(results, fov, range_limit):
    print('| data set | frames | people within %g m found (score >= %.1f) | false positives per frame (%g m) | '
          'tracked person a person (FOV +-%g deg) | labelled pedestrians and cyclists within %g m found | false positives per frame (%g m) | note |'
          % (range_limit, FOUND, range_limit, fov, FAR_RANGE, FAR_RANGE))
    print('|---|---|---|---|---|---|---|---|')
    total = Result('total')
    far_frames = 0
    for r in results:
        fp = '-' if r.false_positives is None else '%.2f (%d)' % (r.false_positives / max(r.frames, 1), r.false_positives)
        far_fp = '-' if r.far_people is None else '%.2f (%d)' % (r.far_false_positives / max(r.frames, 1),
                                                                 r.far_false_positives)
        print('| %s | %d | %s | %s | %s | %s | %s | %s |' % (r.name, r.frames, fmt(r.found, r.people), fp,
                                                           fmt(r.tracked_hits, r.tracked_frames),
                                                           fmt(r.far_found, r.far_people), far_fp, r.note))
        if r.far_people is not None:
            total.far_false_positives += r.far_false_positives
            far_frames += r.frames
        total.far_people += r.far_people or 0
        total.far_found += r.far_found if r.far_people else 0
        total.frames += r.frames
        total.people += r.people or 0
        total.found += r.found if r.people else 0
        if r.false_positives is not None:
            total.false_positives += r.false_positives
        total.tracked_frames += r.tracked_frames
        total.tracked_hits += r.tracked_hits
        total.scores += r.scores
    fp_frames = sum(r.frames for r in results if r.false_positives is not None)
    print('| **total** | %d | %s | %s | %s | %s | %s | |' % (total.frames, fmt(total.found, total.people),
                                                 '%.2f (%d in %d frames)' % (total.false_positives / max(fp_frames, 1),
                                                                            total.false_positives, fp_frames),
                                                 fmt(total.tracked_hits, total.tracked_frames),
                                                 fmt(total.far_found, total.far_people),
                                                 '%.2f (%d in %d frames)' % (total.far_false_positives /
                                                                             max(far_frames, 1),
                                                                             total.far_false_positives, far_frames)))
    print()
    print('Reliability table (every cluster whose truth is known: labelled LiDAR frames, the five people and')
    print('the desk clouds, the TUE front person):')
    print()
    print('| score | clusters | people | fraction people |')
    print('|---|---|---|---|')
    for lo, hi, n, people in reliability_table(total.scores):
        print('| %.1f-%.1f | %d | %d | %s |' % (lo, hi, n, people, '%.2f' % (people / n) if n else '-'))
    exact = sum(1 for s, _, _ in total.scores if s in (0.0, 1.0))
    print()
    print('clusters scored exactly 0 or 1: %d of %d' % (exact, len(total.scores)))
    return total


def fit_calibration(scores, prior=0.1):
    """Logistic regression of is_person on the likeness (logit = offset + slope * likeness), with a
    weak Gaussian prior (precision `prior`) on both: Newton steps."""
    x = np.array([l for _, _, l in scores])
    y = np.array([float(p) for _, p, _ in scores])
    X = np.stack([np.ones_like(x), x], axis=1)
    w = np.zeros(2)
    for _ in range(100):
        q = 1 / (1 + np.exp(-np.clip(X @ w, -30, 30)))
        g = X.T @ (q - y) + prior * w
        H = X.T @ (X * (q * (1 - q))[:, None]) + prior * np.eye(2)
        w = w - np.linalg.solve(H, g)
    return w


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0],
                                 epilog='score_clouds options may follow a --, e.g. -- --max-range 25')
    ap.add_argument('data', help='the data folder')
    ap.add_argument('--score-clouds', required=True, help='the score_clouds executable')
    ap.add_argument('--fov', type=float, default=45.0, help='half the field of view for the tracked person (deg)')
    ap.add_argument('--range', type=float, default=15.0, help='people within this range are counted (m)')
    ap.add_argument('--scores', help='also write every (data set, score, is_person) to this CSV')
    ap.add_argument('--fit', action='store_true', help='also fit calibration_offset and calibration_slope')
    extra = []
    if '--' in argv:
        argv, extra = argv[:argv.index('--')], argv[argv.index('--') + 1:]
    a = ap.parse_args(argv)
    a.extra = extra
    results = []
    for path, function in data_sets(a.data):
        print('measure-real-cloud: scoring %s (%s)' % (os.path.relpath(path, a.data), function.__name__), file=sys.stderr)
        r = function(path, a.score_clouds, a.fov, a.range, a.extra)
        if r is not None:
            results.append(r)
    if not results:
        print('measure-real-cloud: no known data set in %s' % a.data, file=sys.stderr)
        return 2
    total = print_report(results, a.fov, a.range)
    if a.fit:
        offset, slope = fit_calibration(total.scores)
        print()
        print('fitted calibration: --calibration-offset %.2f --calibration-slope %.2f (%d clusters)' %
              (offset, slope, len(total.scores)))
    if a.scores:
        with open(a.scores, 'w') as f:
            f.write('data_set,score,person,likeness\n')
            for r in results:
                for s, p, l in r.scores:
                    f.write('%s,%.4f,%d,%.6g\n' % (r.name, s, p, l))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
