# One scorer's verdict on the tracked person at one sensor frame.
# stamp = sensor capture time; frame_id = the frame of `position`.
std_msgs/Header header
# Name of the modality (e.g. "camera", "cloud"); must match the fusion topic it is sent on.
string modality
# false: the scorer looked and saw no person (robot mode: a score of 0, evidence of absence; thesis
# mode: missing; see ~no_detection). `score` is then ignored.
bool detected
# Person score in [0, 1]; values outside are clamped, NaN and infinities rejected by the fusion.
float32 score
bool has_position
geometry_msgs/Point position
uint32 track_id
