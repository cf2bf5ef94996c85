#include "reliability_fusion/camera/person_tracker.h"

#include <cmath>
#include <limits>

namespace reliability_fusion
{

namespace
{
cv::Point2d centre(const cv::Rect2d& r)
{
  return { r.x + r.width / 2.0, r.y + r.height / 2.0 };
}
}  // namespace

PersonTracker::PersonTracker(const TrackerParameters& parameters) : parameters_(parameters)
{
}

std::optional<cv::Rect2d> PersonTracker::predicted() const
{
  if (!has_track_)
  {
    return std::nullopt;
  }
  cv::Rect2d p = box_;
  p.x += velocity_.x;
  p.y += velocity_.y;
  return p;
}

void PersonTracker::reset()
{
  has_track_ = false;
  missed_ = 0;
  velocity_ = { 0.0, 0.0 };
}

TrackUpdate PersonTracker::update(const std::vector<Detection>& detections, const std::optional<cv::Point2d>& target,
                                  const cv::Size& frame)
{
  TrackUpdate u;
  if (has_track_)
  {
    const cv::Rect2d prediction = *predicted();
    int best = -1;
    double best_iou = parameters_.iou_gate;
    for (std::size_t i = 0; i < detections.size(); ++i)
    {
      const double o = iou(prediction, detections[i].box);
      if (o >= best_iou)
      {
        best_iou = o;
        best = static_cast<int>(i);
      }
    }
    if (best >= 0)
    {
      const Detection& d = detections[static_cast<std::size_t>(best)];
      const cv::Point2d step = centre(d.box) - centre(box_);
      const double a = parameters_.velocity_smoothing;
      velocity_ = a * step + (1.0 - a) * velocity_;
      box_ = d.box;
      missed_ = 0;
      u.detected = true;
      u.score = d.score;
      u.index = best;
    }
    else
    {
      box_ = prediction;  // coast on the constant-velocity prediction
      if (++missed_ > parameters_.lost_frames)
      {
        reset();
      }
    }
  }
  if (!has_track_)
  {
    // Start a new track on the most safety-relevant person.
    int best = -1;
    double best_key = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < detections.size(); ++i)
    {
      const Detection& d = detections[i];
      if (!(d.score >= parameters_.start_score))  // also skips a NaN score
        continue;
      double key;
      if (target)
      {
        const cv::Point2d c = centre(d.box);
        const double dist = std::hypot(c.x - target->x, c.y - target->y);
        key = (d.box.contains(*target) ? 1e9 : 0.0) - dist;
      }
      else
      {
        // largest = nearest; only what is inside the frame counts
        key = frame.area() > 0 ? (d.box & cv::Rect2d(0, 0, frame.width, frame.height)).area() : d.box.area();
      }
      if (!std::isfinite(key))
        key = d.box.area();  // a non-finite target: fall back to the area rule
      if (key > best_key)
      {
        best_key = key;
        best = static_cast<int>(i);
      }
    }
    if (best >= 0)
    {
      const Detection& d = detections[static_cast<std::size_t>(best)];
      has_track_ = true;
      id_ = next_id_++;
      box_ = d.box;
      velocity_ = { 0.0, 0.0 };
      missed_ = 0;
      u.detected = true;
      u.score = d.score;
      u.index = best;
    }
  }
  u.has_track = has_track_;
  u.track_id = has_track_ ? id_ : 0;
  u.box = box_;
  return u;
}

}  // namespace reliability_fusion
