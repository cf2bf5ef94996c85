leg_weights: [nan, 1]
pair_weights: []
single_weights: [1e39, 2]
