# The fused person score at one fusion step (docs/method.md, docs/messages.md).
# stamp = the fusion step's time; frame_id = the frame of `position` (~output_frame).
std_msgs/Header header
uint8 LEVEL_CLEAR=0
uint8 LEVEL_SLOW=1
uint8 LEVEL_BRAKE=2
# The estimator that produced it: "robot" (default) or "thesis".
string mode
# The fused score: robot mode the filter's mean at the step; thesis mode I(T), eq. 9.
float64 score
# Its variance: robot mode predicted to the step; thesis mode 1 / (sum of precisions), eq. 11.
float64 variance
# Robot mode: the variance right after the newest score (how well the scores agree; what the
# level and the markers' colour use); thesis mode: = variance.
float64 posterior_variance
# The estimate that entered this step (thesis: the prior, process noise included) and its weight.
float64 prior_mean
float64 prior_variance
float64 prior_weight
# Robot mode: mean + clear_confidence * std after the newest score (CLEAR needs it below
# slow_threshold); NaN in thesis mode.
float64 upper_bound
# score >= threshold (eq. 12).
bool detected
# Graded response: robot mode CLEAR only when upper_bound < slow_threshold and some modality is
# fresh, BRAKE at score >= brake_threshold, at least ~blind_level while blind; thesis mode
# CLEAR below slow_threshold, SLOW below brake_threshold, BRAKE above.
uint8 level
# Every modality stale (no score within ~timeout): the sensors are blind.
bool blind
float64 threshold
# Baselines on the same inputs: mean and max of the used modalities' latest scores (NaN when none).
float64 average
float64 maximum
# Number of modalities used at this step, fusion steps since start or the last reset.
uint32 num_present
uint32 step
ModalityState[] modalities
# The person in the output frame: reliability-weighted mean of the present modalities' positions.
bool has_position
geometry_msgs/Point position
