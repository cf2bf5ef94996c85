#include "reliability_fusion/ros/fusion_conversions.h"

namespace reliability_fusion
{

ScoreInput toScoreInput(const ModalityScore& msg, double stamp)
{
  ScoreInput in;
  in.stamp = stamp;
  in.detected = msg.detected;
  in.score = static_cast<double>(msg.score);
  return in;
}

namespace
{
void fillState(ModalityState& s, const std::string& name, const ModalityResult& r, const ModalityCounters& c,
               const RosInputCounters& ros)
{
  s.modality = name;
  s.present = r.present;
  s.stale = r.stale;
  s.latest_score = r.latest;
  s.mean = r.mean;
  s.variance = r.variance;
  s.weight = r.weight;
  s.window_fill = static_cast<uint32_t>(r.window_fill);
  s.new_scores = static_cast<uint32_t>(r.new_samples);
  s.age = r.age;
  s.rejected = static_cast<uint32_t>(c.rejected_nonfinite + c.rejected_future + ros.rejected_name);
  s.clamped = static_cast<uint32_t>(c.clamped);
  s.not_detected = static_cast<uint32_t>(c.not_detected);
  s.has_position = r.has_position;
  if (r.has_position)
  {
    s.position.x = r.position.x();
    s.position.y = r.position.y();
    s.position.z = r.position.z();
  }
}
}  // namespace

FusedScore::Ptr toMessage(const FusionResult& r, const FusionCore& core, const std::string& frame_id,
                          const std::vector<RosInputCounters>& ros_counters)
{
  FusedScore::Ptr msg(new FusedScore);
  msg->header.stamp.fromSec(r.stamp);
  msg->header.frame_id = frame_id;
  msg->mode = toString(r.mode);
  msg->score = r.fused;
  msg->variance = r.variance;
  msg->posterior_variance = r.posterior_variance;
  msg->prior_mean = r.prior_mean;
  msg->prior_variance = r.prior_variance;
  msg->prior_weight = r.prior_weight;
  msg->upper_bound = r.upper_bound;
  msg->detected = r.detected;
  msg->level = static_cast<uint8_t>(r.level);
  msg->blind = r.blind;
  msg->threshold = core.parameters().threshold;
  msg->average = r.average;
  msg->maximum = r.maximum;
  msg->num_present = static_cast<uint32_t>(r.num_present);
  msg->step = static_cast<uint32_t>(r.step);
  msg->modalities.resize(r.modalities.size());
  for (std::size_t m = 0; m < r.modalities.size(); ++m)
  {
    fillState(msg->modalities[m], core.names()[m], r.modalities[m], core.channel(m).counters(),
              m < ros_counters.size() ? ros_counters[m] : RosInputCounters());
  }
  msg->has_position = r.has_position;
  if (r.has_position)
  {
    msg->position.x = r.position.x();
    msg->position.y = r.position.y();
    msg->position.z = r.position.z();
  }
  return msg;
}

}  // namespace reliability_fusion
