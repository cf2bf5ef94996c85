# Parameters of reliability_fusion/FusionNodelet (and fusion_node), with their defaults: the
# recommended robot defaults (docs/parameters.md says why). A bad value stops the nodelet at load
# with a message naming the parameter and its range.

# The estimator: 'robot' (default: a Kalman filter on the person score that follows the scene,
# never latches and never says CLEAR while blind) or 'thesis' (eqs. 7-11 exactly, for the
# reproduction). The defaults of the parameters below depend on it.
mode: robot

# Modalities to fuse. Each subscribes <name>/score (reliability_fusion/ModalityScore) relative
# to the node's namespace. Names: letters, digits and _; at least one.
modalities: [camera, cloud]

# Fusion steps per second (a fixed-rate timer, like robot_localization's frequency). (0, 1000]
# Robot mode: the behaviour does not depend on it (every score is fused once, when it is stamped).
rate: 15.0
# A modality whose newest message (score or "not detected") is older than this is stale: robot
# mode drops it (and its window) until it is back; thesis mode counts it missing. [0.001, 3600] s
timeout: 0.5
# Messages with detected == false: 'auto' (robot: a score of 0, evidence that nobody is there;
# thesis: missing, as in the thesis), 'missing' or 'zero'.
no_detection: auto

# W: samples per modality window (mean and unbiased variance + epsilon). [2, 1000000]
# (thesis mode default 5)
window: 12
# The initial estimate (robot) or prior (thesis), restored after a clock jump backwards.
# mean in [0, 1], std in [1e-6, 10] (thesis mode default std 0.05)
prior_mean: 0.5
prior_std: 0.5
# Added to every window variance so that a constant window still has a finite precision. [1e-12, 1]
epsilon: 1.0e-6

# Robot mode: variance of the person score added per second between scores (how much it may drift
# between frames). Larger: a noisier estimate that follows each score more. [1e-4, 100] per second
process_noise_rate: 0.5
# Robot mode: a score further than this many standard deviations of its innovation from the
# estimate is a change of the scene (a person appeared or left), not noise: the estimate's variance
# is raised so that the score is believed at once. [0, 10], 0: off
jump_gate: 2.5
# Robot mode: the least variance a modality's score is weighted with (std 0.07: no person scorer
# is better than that frame to frame), so that a scorer repeating 1.000 is not infinitely
# reliable. [1e-4, 0.25]
variance_floor: 0.005
# Robot mode: CLEAR only when mean + clear_confidence * std < slow_threshold. [0, 10]
clear_confidence: 2.0
# Robot mode: the level while every modality is stale (the sensors are blind): 'slow' or 'brake'.
blind_level: slow

# Thesis mode: q, added to the prior variance before each step (a random-walk prior). 0 = the
# thesis exactly: the prior's precision then only grows. [0, 1]
process_noise: 0.0

# Decision threshold theta of eq. 12: FusedScore.detected = score >= threshold. [0, 1]
threshold: 0.75
# Graded response: FusedScore.level SLOW at and above slow_threshold (robot: unless confidently
# below it), BRAKE at and above brake_threshold. [0, 1], slow_threshold <= brake_threshold
slow_threshold: 0.3
brake_threshold: 0.7

# Frame of FusedScore.position; modality positions are transformed into it with tf2 (a missing
# transform: warning, counted, published without that position). Non-empty.
output_frame: base_link
# Subscriber queue per input topic. [1, 10000]
queue_size: 10
