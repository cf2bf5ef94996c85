#include "reliability_fusion/fusion/modality_channel.h"

#include <cmath>
#include <utility>

namespace reliability_fusion
{

bool isRejected(InputStatus status)
{
  return status == InputStatus::RejectedNonFinite || status == InputStatus::RejectedFuture ||
         status == InputStatus::RejectedOutOfOrder || status == InputStatus::UnknownModality;
}

bool sanitizeScore(double& score, bool& clamped)
{
  clamped = false;
  if (!std::isfinite(score))
  {
    return false;
  }
  if (score < 0.0 || score > 1.0)
  {
    score = score < 0.0 ? 0.0 : 1.0;
    clamped = true;
  }
  return true;
}

ModalityChannel::ModalityChannel(std::string name, std::size_t window, double epsilon)
  : name_(std::move(name)), window_(window, epsilon)
{
}

InputStatus ModalityChannel::add(const ScoreInput& input, double now, double future_tolerance,
                                 bool not_detected_is_zero)
{
  // Stamps: differences in double seconds (a stamp can be anything a publisher sends).
  if (!std::isfinite(input.stamp) || input.stamp - now > future_tolerance)
  {
    ++counters_.rejected_future;
    return InputStatus::RejectedFuture;
  }
  if (has_newest_ && input.stamp < newest_stamp_)
  {
    // One late message never resets anything (docs/method.md section 6): it is dropped.
    ++counters_.out_of_order;
    return InputStatus::RejectedOutOfOrder;
  }
  if (!input.detected)
  {
    ++counters_.not_detected;
    has_newest_ = true;
    newest_stamp_ = input.stamp;  // the scorer is alive: it looked and saw nobody
    has_position_ = false;
    if (not_detected_is_zero)
    {
      pending_.push_back({ input.stamp, 0.0 });
    }
    return InputStatus::NotDetected;
  }
  double score = input.score;
  bool clamped = false;
  if (!sanitizeScore(score, clamped))
  {
    ++counters_.rejected_nonfinite;
    has_position_ = false;
    return InputStatus::RejectedNonFinite;
  }
  counters_.clamped += clamped ? 1 : 0;
  ++counters_.accepted;
  has_newest_ = true;
  newest_stamp_ = input.stamp;
  pending_.push_back({ input.stamp, score });
  has_position_ = input.has_position && input.position.allFinite();
  if (input.has_position && !has_position_)
  {
    ++counters_.bad_positions;
  }
  if (has_position_)
  {
    position_ = input.position;
  }
  return clamped ? InputStatus::Clamped : InputStatus::Accepted;
}

bool ModalityChannel::fresh(double now, double timeout) const
{
  return has_newest_ && now - newest_stamp_ <= timeout;
}

double ModalityChannel::age(double now) const
{
  return has_newest_ ? now - newest_stamp_ : -1.0;
}

void ModalityChannel::reset()
{
  window_.clear();
  pending_.clear();
  has_newest_ = false;
  newest_stamp_ = 0.0;
  has_position_ = false;
}

void ModalityChannel::setWindow(std::size_t window, double epsilon)
{
  if (epsilon != window_.epsilon())
  {
    WindowedStatistics fresh_window(window, epsilon);
    for (double s : window_.samples())
    {
      fresh_window.add(s);
    }
    window_ = std::move(fresh_window);
  }
  if (window != window_.window())
  {
    window_.resize(window);
  }
}

}  // namespace reliability_fusion
