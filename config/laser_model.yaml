# Leg model of the laser scorer (LaserScorerNodelet ~model_file, score_scans --model).
# Written by scripts/calibrate-laser from the leg_tracker recordings (BSD-3): positives 1,2,3,6, negative_2 /left_scan /right_scan; rerun it rather than editing.
# leg_weights multiply legFeatureVector (segment_features.h); a person's logit is
# pair: w0 + w1 (La + Lb) / 2 + w2 |La - Lb| + w3 d + w4 d^2, single: v0 + v1 L; a track's
# (the score reported): t0 + t1 S + t2 M + t3 S M (S smoothed candidate logit, M metres moved).
leg_weights: [-0.978754, -3.53692, -0.363366, -2.62814, -0.862117, 10.0725, 5.15865, -0.474992, -0.210705, 4.51955, -0.0977158, 1.64327, -21.2241, -0.684841]
pair_weights: [1.10793, 1.61361, -0.194943, -2.70987, -2.97723]
single_weights: [-0.579163, 1.00052]
track_weights: [-3.91069, 1.03735, 4.24557, 2.76881]
