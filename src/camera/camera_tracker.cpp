#include "reliability_fusion/camera/camera_tracker.h"

#include <algorithm>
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

CameraTracker::CameraTracker(const CameraTrackerParameters& parameters) : parameters_(parameters)
{
}

std::optional<cv::Rect2d> CameraTracker::predicted() const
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

void CameraTracker::reset()
{
  reacquire_ = false;
  has_track_ = false;
  missed_ = 0;
  velocity_ = { 0.0, 0.0 };
}

namespace
{
/// Index of the detection of best IoU with `reference` (at least `gate`), -1 when none.
int bestMatch(const std::vector<Detection>& detections, const cv::Rect2d& reference, double gate)
{
  int best = -1;
  double best_iou = gate;
  for (std::size_t i = 0; i < detections.size(); ++i)
  {
    const double o = iou(reference, detections[i].box);
    if (o >= best_iou)
    {
      best_iou = o;
      best = static_cast<int>(i);
    }
  }
  return best;
}
}  // namespace

int CameraTracker::startIndex(const std::vector<Detection>& detections, const std::optional<cv::Point2d>& target,
                              const cv::Size& frame) const
{
  // The most safety-relevant person: the one another sensor tracks, else the nearest (largest).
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
  return best;
}

int CameraTracker::reacquire(const std::vector<Detection>& detections) const
{
  const cv::Point2d c = centre(box_);
  int best = -1;
  double best_distance = std::max(box_.width, box_.height);
  for (std::size_t i = 0; i < detections.size(); ++i)
  {
    const cv::Rect2d& b = detections[i].box;
    const double ratio = box_.height > 0.0 ? b.height / box_.height : 0.0;
    const cv::Point2d d = centre(b) - c;
    const double distance = std::hypot(d.x, d.y);
    if (ratio >= 2.0 / 3.0 && ratio <= 1.5 && distance < best_distance)
    {
      best_distance = distance;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void CameraTracker::start(const Detection& d)
{
  reacquire_ = false;
  has_track_ = true;
  id_ = next_id_++;
  box_ = d.box;
  velocity_ = { 0.0, 0.0 };
  missed_ = 0;
}

CameraTrackUpdate CameraTracker::update(const std::vector<Detection>& detections,
                                        const std::optional<cv::Point2d>& target, const cv::Size& frame)
{
  CameraTrackUpdate u;
  if (has_track_)
  {
    const cv::Rect2d prediction = *predicted();
    int best = bestMatch(detections, prediction, parameters_.iou_gate);
    const bool reacquired = best < 0 && reacquire_ && (best = reacquire(detections)) >= 0;
    reacquire_ = false;
    if (best >= 0)
    {
      const Detection& d = detections[static_cast<std::size_t>(best)];
      const cv::Point2d step = centre(d.box) - centre(box_);
      const double a = parameters_.velocity_smoothing;
      if (!reacquired)  // a step from an old scan's box is not a frame's motion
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
    const int best = startIndex(detections, target, frame);
    if (best >= 0)
    {
      const Detection& d = detections[static_cast<std::size_t>(best)];
      start(d);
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

int CameraTracker::merge(const std::vector<Detection>& scan, const cv::Point2d& motion,
                         const std::optional<cv::Point2d>& target, const cv::Size& frame)
{
  std::vector<Detection> shifted = scan;
  for (auto& d : shifted)
  {
    d.box.x += motion.x;
    d.box.y += motion.y;
  }
  if (has_track_)
  {
    const int best = bestMatch(shifted, box_, parameters_.iou_gate);
    if (best >= 0 && missed_ > 0)
    {
      box_ = shifted[static_cast<std::size_t>(best)].box;  // re-anchored where the scan saw it
      missed_ = 0;
    }
    return best;
  }
  const int best = startIndex(shifted, target, frame);
  if (best >= 0)
  {
    start(shifted[static_cast<std::size_t>(best)]);
    reacquire_ = true;
  }
  return best;
}

}  // namespace reliability_fusion
