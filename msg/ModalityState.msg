# One modality's state at a fusion step.
string modality
# Used at this step. Robot mode: fresh (a score within ~timeout). Thesis mode: a new score since the
# previous step, fresh, and >= 2 samples in its window.
bool present
# No score (or not-detected message) within ~timeout.
bool stale
# Newest score in its window (NaN when the window is empty).
float64 latest_score
# Window mean, and the variance it is weighted by: thesis mode the unbiased window variance +
# epsilon, robot mode max(that, variance_floor) (NaN when not present).
float64 mean
float64 variance
# Share of the precision: (1/variance) / (sum of precisions incl. the prior's); 0 when not present.
float64 weight
# Samples in the window, and scores that entered it at this step.
uint32 window_fill
uint32 new_scores
# Seconds since its newest message's stamp (-1 before the first one).
float64 age
# Counters since start: scores rejected (NaN, inf, future stamps, wrong modality name), clamped
# into [0, 1], and messages with detected == false.
uint32 rejected
uint32 clamped
uint32 not_detected
# The position it reported with its newest score, in the FusedScore's frame (has_position false
# when it reported none, it is stale, or the transform was missing).
bool has_position
geometry_msgs/Point position
