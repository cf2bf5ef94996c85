# Parameters of reliability_fusion/LaserScorerNodelet (and laser_scorer_node), with their
# defaults. A bad value stops the nodelet at load with a message naming the parameter and its
# range. docs/laser_scorer.md says what each stage does; scripts/calibrate-laser fits the model.

# ---- ROS -----------------------------------------------------------------------------------
modality: laser            # ModalityScore.modality; must match the fusion's ~modalities entry
base_frame: base_link      # positions and targets are published in it (tf2); empty: the scan's frame
transform_timeout: 0.05    # s to wait for the transform; missing: published without position, counted
queue_size: 1              # scan subscriber queue, [1, 1000]
max_beams: 100000          # larger scans are malformed
# model_file: ""           # a leg model YAML (config/laser_model.yaml's format); unset: the calibrated one

# ---- Segmentation (jump distance) ------------------------------------------------------------
min_range: 0.3             # m: nearer returns are the robot itself
max_range: 10.0            # m
jump_distance: 0.13        # m between consecutive returns that starts a new segment ...
jump_beams: 3.0            # ... or this many beam spacings at that range, whichever is larger
max_gap_beams: 1           # beams without a return bridged inside a segment
min_points: 3              # smaller segments are dropped

# ---- Legs and people -------------------------------------------------------------------------
leg_min: 0.05              # least leg probability of a segment that may be part of a person
max_pair_distance: 0.8     # m between two legs of one person
score_floor: 0.01          # scores stay in [score_floor, 1 - score_floor]
pairing: grid              # grid or all_pairs (the same result; all_pairs is the benchmark's baseline)

# ---- Tracks ----------------------------------------------------------------------------------
track_score: 0.2           # least candidate score that starts a track ...
match_score: 0.1           # ... and that continues one
gate: 0.3                  # m around the constant-velocity prediction ...
gate_growth: 0.5           # ... plus this many m per second unseen
lost_time: 1.0             # s unseen before a track is dropped
confirm_scans: 3           # times seen before a track can be the person
max_tracks: 60
max_speed: 2.5             # m/s
velocity_smoothing: 0.3    # weight of the newest velocity measurement, (0, 1]
shape_smoothing: 0.3       # weight of the newest candidate score in the track's, (0, 1]
motion_window: 1.0         # s: a track's motion evidence compares its legs now with its legs ...
motion_lag: 0.5            # ... at least this many s ago
motion_discount: 0.3       # minus this share of the laser's own travel and turn x range since then
ego_motion: true           # the laser's own motion from scan matching (false: a laser that stands still)
background_time: 5.0       # s: a floor cell holding returns this long reads 0.63 on the background ...
background_cell: 0.1       # m: ... of cells this size (furniture holds its cells, a walker does not)
icp_iterations: 12
icp_max_distance: 0.5      # m: pairs of points in the first iteration ...
icp_min_distance: 0.08     # ... shrinking to this in the last
icp_max_points: 400
icp_min_pairs: 30
icp_max_translation: 1.0   # m between two scans
icp_max_rotation_deg: 30.0

# ---- The person reported ---------------------------------------------------------------------
# The nearest likely person (a track seen confirm_scans scans in a row, scoring >= person_score,
# its legs off the background, seen to move person_moved once);
# without one, the most person-like track (score x (1 - background)).
person_score: 0.3          # a likely person's least track score ...
background_level: 0.5      # ... and most background under its legs ...
person_moved: 0.1          # ... and m it was seen to move once (its own motion removed), [0, 2]
still_score: 0.45          # the most a person never seen to move person_moved is reported at:
                           # maybe a person (a standing person and leg-like furniture look alike); 1: no limit
start_score: 0.0           # least track score of the person at all; 0: any confirmed track
switch_scans: 3            # scans a better track must be seen before the person moves to it
switch_margin: 0.2         # better: a score (evidence) this much higher; at once: a likely person
                           # seen over another track, a new track where the unseen person would be
switch_ratio: 2.0          # between tracks that are no likely person, also: this many times the
                           # evidence plus switch_margin / 10, when less, [1, 1000]
fov_min_deg: -90.0         # the field the person must be in: azimuth from x (the forward half) ...
fov_max_deg: 90.0
fov_range: 10.0            # ... and range, m
hold_time: 0.25            # s: the person unseen this long (a leg hidden behind the other, a missed
                           # scan) is still reported at its prediction, with its score; 0: seen only
