# a leg model (score_scans --model)
leg_weights: [-1, -3.5, -0.4, -2.6, -0.9, 10, 5.2, -0.5, -0.2, 4.5, -0.1, 1.6, -21, -0.7]
pair_weights: [1.1, 1.6, -0.2, -2.7, -3]
single_weights: [-0.6, 1]
track_weights: [-3.9, 1.1, 2.8, 2.4]
