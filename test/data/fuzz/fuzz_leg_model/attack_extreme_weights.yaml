leg_weights: [1e4, -1e4, 1e4, -1e4, 1e4, -1e4, 1e4, -1e4, 1e4, -1e4, 1e4, -1e4, 1e4, -1e4]
pair_weights: [1e4, 1e4, -1e4, -1e4, 1e4]
single_weights: [-1e4, 1e4]
track_weights: [1e4, -1e4, 1e4, -1e4]