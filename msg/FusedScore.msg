# The fused person score at one fusion step (method.md sections 2-5).
# stamp = the fusion step's time; frame_id = the frame of `position` (~output_frame).
std_msgs/Header header
uint8 LEVEL_CLEAR=0
uint8 LEVEL_SLOW=1
uint8 LEVEL_BRAKE=2
# The fused score I(T), eq. 9.
float64 score
# Variance of I(T): 1 / (sum of present precisions + prior precision), the next step's prior variance.
float64 variance
# The prior that entered this step (process noise included) and its weight.
float64 prior_mean
float64 prior_variance
float64 prior_weight
# I(T) >= threshold (eq. 12).
bool detected
# Graded response: CLEAR below slow_threshold, SLOW below brake_threshold, BRAKE above.
uint8 level
float64 threshold
# Baselines on the same inputs: mean and max of the present modalities' latest scores (NaN when none).
float64 average
float64 maximum
# Number of modalities used in the integration, fusion steps since start or the last reset.
uint32 num_present
uint32 step
ModalityState[] modalities
# The person in the output frame: reliability-weighted mean of the present modalities' positions.
bool has_position
geometry_msgs/Point position
