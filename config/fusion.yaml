# Parameters of reliability_fusion/FusionNodelet (and fusion_node), with their defaults.
# A bad value stops the nodelet at load with a message naming the parameter and its range.

# Modalities to fuse. Each subscribes <name>/score (reliability_fusion/ModalityScore) relative
# to the node's namespace. Names: letters, digits and _; at least one.
modalities: [camera, cloud]

# Fusion steps per second (a fixed-rate timer, like robot_localization's frequency). (0, 1000]
rate: 15.0
# A modality is present at a step when it delivered a new score since the previous step and its
# newest score's stamp is no older than this many seconds (method.md section 6). > 0
timeout: 0.5
# Scores with detected == false: 'missing' (the thesis: the modality is missing at that step)
# or 'zero' (they enter the window as score 0).
no_detection: missing

# W: samples per modality window (mean and unbiased variance + epsilon). Integer >= 2
window: 5
# Initial prior (mu_p, sigma_p), restored after a time jump backwards. mean in [0, 1], std > 0
prior_mean: 0.5
prior_std: 0.05
# Added to every window variance so that a constant window still has a finite precision. > 0
epsilon: 1.0e-6
# q, added to the prior variance before each step (a random-walk prior). 0 = the thesis
# exactly: the prior's precision then only grows and the fused score slowly becomes a
# cumulative average. >= 0
process_noise: 0.0

# Decision threshold theta of eq. 12: FusedScore.detected = score >= threshold. [0, 1]
threshold: 0.75
# Graded response (thesis 4.4): FusedScore.level = SLOW at and above slow_threshold, BRAKE at
# and above brake_threshold. [0, 1], slow_threshold <= brake_threshold
slow_threshold: 0.3
brake_threshold: 0.7

# Frame of FusedScore.position; modality positions are transformed into it with tf2 (a missing
# transform: warning, counted, published without that position). Non-empty.
output_frame: base_link
# Subscriber queue per input topic. [1, 10000]
queue_size: 10
