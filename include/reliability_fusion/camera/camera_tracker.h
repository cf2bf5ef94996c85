// Keeps hold of the tracked person from frame to frame (issue 4). ROS-free: OpenCV core only.
// (Named CameraTracker, not PersonTracker: the laser has a PersonTracker of its own in the same
// namespace, and both libraries are loaded into one nodelet manager.)
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "reliability_fusion/camera/person_detector.h"

namespace reliability_fusion
{

struct CameraTrackerParameters
{
  double iou_gate = 0.2;          ///< least IoU between prediction and detection to continue the track
  int lost_frames = 10;           ///< frames without a match after which the track is dropped
  double start_score = 0.5;       ///< least score of a detection that starts a track
  double velocity_smoothing = 0.5;///< weight of the newest displacement in the velocity estimate
};

/// The outcome of one frame.
struct CameraTrackUpdate
{
  bool detected = false;      ///< the tracked person was found in this frame
  bool has_track = false;     ///< a track exists (possibly coasting on its prediction)
  std::uint32_t track_id = 0; ///< 0: no track yet
  cv::Rect2d box;             ///< matched detection, or the prediction while coasting
  double score = 0.0;         ///< matched detection's score (0 when not detected)
  int index = -1;             ///< index of the matched detection in the input, -1 when none
};

/// Single-target tracker: IoU association against a constant-velocity prediction.
class CameraTracker
{
public:
  explicit CameraTracker(const CameraTrackerParameters& parameters = CameraTrackerParameters());

  /// The box expected in the next frame (empty optional without a track).
  std::optional<cv::Rect2d> predicted() const;

  /// Updates with this frame's detections. `target` (image pixels), when given, is where the
  /// person tracked by another sensor projects: a new track starts on the detection containing
  /// it (else the one whose centre is nearest); without it, on the confident box with the largest
  /// visible area (clipped to `frame` when given: extended body estimates reach past the image).
  CameraTrackUpdate update(const std::vector<Detection>& detections, const std::optional<cv::Point2d>& target = {},
                           const cv::Size& frame = cv::Size());

  /// Merges the detections of a whole-frame scan of an earlier frame (the asynchronous full scan,
  /// docs/camera.md), between two update() calls. `motion`: how far the track's box centre moved
  /// since that frame; every box is shifted by it first. With a track, the shifted box of best
  /// IoU with the track's box (>= iou_gate) is the tracked person: it re-anchors a coasting track
  /// (box, no miss) and leaves a matched one as it is (this frame's region search is newer);
  /// the velocity is not touched. Without a track, a track starts as in update(); its box is as old
  /// as the scan, so the next update() re-acquires it leniently: without a detection at IoU >=
  /// iou_gate, the one nearest the box's centre (closer than the box's larger side, of a height
  /// within [2/3, 3/2] of the box's) continues it. Returns the index of the box taken (-1: none).
  int merge(const std::vector<Detection>& scan, const cv::Point2d& motion, const std::optional<cv::Point2d>& target = {},
            const cv::Size& frame = cv::Size());

  void reset();
  bool hasTrack() const { return has_track_; }
  int missed() const { return missed_; }
  /// The track's id (0 without a track) and its box after the last update or merge.
  std::uint32_t trackId() const { return has_track_ ? id_ : 0; }
  const cv::Rect2d& box() const { return box_; }

private:
  int startIndex(const std::vector<Detection>& detections, const std::optional<cv::Point2d>& target,
                 const cv::Size& frame) const;
  void start(const Detection& d);
  int reacquire(const std::vector<Detection>& detections) const;
  CameraTrackerParameters parameters_;
  bool has_track_ = false;
  std::uint32_t next_id_ = 1;
  std::uint32_t id_ = 0;
  cv::Rect2d box_;
  cv::Point2d velocity_{ 0.0, 0.0 };
  int missed_ = 0;
  bool reacquire_ = false;  ///< started by merge(): the next update() matches by distance too
};

}  // namespace reliability_fusion
