// Keeps hold of the tracked person from frame to frame (issue 4). ROS-free: OpenCV core only.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "reliability_fusion/camera/person_detector.h"

namespace reliability_fusion
{

struct TrackerParameters
{
  double iou_gate = 0.2;          ///< least IoU between prediction and detection to continue the track
  int lost_frames = 10;           ///< frames without a match after which the track is dropped
  double start_score = 0.5;       ///< least score of a detection that starts a track
  double velocity_smoothing = 0.5;///< weight of the newest displacement in the velocity estimate
};

/// The outcome of one frame.
struct TrackUpdate
{
  bool detected = false;      ///< the tracked person was found in this frame
  bool has_track = false;     ///< a track exists (possibly coasting on its prediction)
  std::uint32_t track_id = 0; ///< 0: no track yet
  cv::Rect2d box;             ///< matched detection, or the prediction while coasting
  double score = 0.0;         ///< matched detection's score (0 when not detected)
  int index = -1;             ///< index of the matched detection in the input, -1 when none
};

/// Single-target tracker: IoU association against a constant-velocity prediction.
class PersonTracker
{
public:
  explicit PersonTracker(const TrackerParameters& parameters = TrackerParameters());

  /// The box expected in the next frame (empty optional without a track).
  std::optional<cv::Rect2d> predicted() const;

  /// Updates with this frame's detections. `target` (image pixels), when given, is where the
  /// person tracked by another sensor projects: a new track starts on the detection containing
  /// it (else the one whose centre is nearest); without it, on the confident box with the largest
  /// visible area (clipped to `frame` when given: extended body estimates reach past the image).
  TrackUpdate update(const std::vector<Detection>& detections, const std::optional<cv::Point2d>& target = {},
                     const cv::Size& frame = cv::Size());

  void reset();
  bool hasTrack() const { return has_track_; }
  int missed() const { return missed_; }

private:
  TrackerParameters parameters_;
  bool has_track_ = false;
  std::uint32_t next_id_ = 1;
  std::uint32_t id_ = 0;
  cv::Rect2d box_;
  cv::Point2d velocity_{ 0.0, 0.0 };
  int missed_ = 0;
};

}  // namespace reliability_fusion
