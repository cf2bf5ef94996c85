# One modality's state at a fusion step.
string modality
# Used in the integration at this step (new score since the previous step, fresh, >= 2 samples).
bool present
# Newest accepted score (NaN before the first one).
float64 latest_score
# Window mean and unbiased variance + epsilon (NaN when not present).
float64 mean
float64 variance
# Share of the integration's precision: (1/variance) / (sum of precisions incl. the prior); 0 when not present.
float64 weight
# Samples in the window, and samples that entered it since the previous step.
uint32 window_fill
uint32 new_scores
# Seconds since its newest score's stamp (-1 before the first one).
float64 age
# Counters since start: scores rejected (NaN, inf, wrong modality name), clamped into [0, 1],
# and messages with detected == false.
uint32 rejected
uint32 clamped
uint32 not_detected
# The position it reported with its newest score, in the FusedScore's frame (has_position false
# when it reported none or the transform was missing).
bool has_position
geometry_msgs/Point position
