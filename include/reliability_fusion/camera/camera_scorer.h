// The camera modality (issue 4): detector ensemble + tracker + region-of-interest search.
// ROS-free: OpenCV only.
//
// Per frame (issue 11): the default member, the pedestrian SSD, is too slow for every frame on
// one core as a whole-frame pass (the frame and its tiles: 3 network passes on a 4:3 frame, ~5 fps
// on vtest.avi), so the whole-frame pass (fullFrameDetections) runs only on the periodic full
// scan (every full_scan_every frames) and while nothing is tracked; in between, the region
// search runs the network once on a small crop around the tracked person (ssd.region_size), and
// the tracker carries the person from one to the next (~35 fps on vtest.avi, camera_benchmark).
//
// Where the whole-frame pass runs (issue 15, docs/camera.md): synchronously inside process()
// (the frame waits for it: deterministic, for score_video and the tests), or asynchronously on a
// worker thread of the scorer (full_scan_thread: process() then costs one region search, and the
// scan's boxes are merged into the tracker at the frame where the scan finishes).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "reliability_fusion/camera/camera_tracker.h"
#include "reliability_fusion/camera/full_scan_worker.h"
#include "reliability_fusion/camera/person_detector.h"
#include "reliability_fusion/camera/ssd_detector.h"

namespace reliability_fusion
{

/// The default ensemble (issue 11: chosen on labelled photos and street images, see
/// scripts/measure-real).
constexpr const char* kDefaultDetectors = "ssd";

struct CameraScorerParameters
{
  /// Ensemble members, comma-separated, from: ssd, hog, hog_daimler, upperbody, face, dnn.
  std::string detectors = kDefaultDetectors;
  /// Frames wider than this are downscaled before detection (0: never). The SSD resizes each of its
  /// windows to its input anyway, and sees people better in the full-resolution frame (tiles of a
  /// downscaled KITTI frame gave 2 false positives); HOG and the cascades cost ~ the pixel count:
  /// lower it for ensembles with them on large frames.
  int max_width = 1920;
  int full_scan_every = 15;       ///< scan the whole frame every N frames (and whenever there is no track)
  double roi_margin = 0.5;        ///< search region = predicted box grown by this fraction on each side
  double close_height = 0.4;      ///< a tracked box at least this fraction of the frame height is close:
                                  ///< the region search runs the close-people members (cascades) only then
  double nms_iou = 0.4;
  /// false: the whole-frame pass runs inside process() (synchronous, deterministic); true: on the
  /// scorer's worker thread, fed the frame at which a scan is due whenever it is idle, its boxes
  /// merged into the tracker when they arrive (asynchronous: the nodelet's default).
  bool full_scan_thread = false;
  /// Asynchronous mode: the worker thread's nice value above the caller's, in [0, 19] (Linux), so
  /// that the per-frame path and the other scorers come first when the CPU is short.
  int full_scan_nice = 5;
  HogParameters hog;
  HogParameters hog_daimler;      ///< .daimler is forced on
  CascadeParameters upperbody;
  CascadeParameters face;         ///< frontal face cascade, box extended to a body
  DnnParameters dnn;
  SsdParameters ssd;
  CameraTrackerParameters tracker;

  CameraScorerParameters();
  /// Throws std::invalid_argument naming the first bad parameter and its range.
  void validate() const;
};

struct CameraScore
{
  bool detected = false;
  double score = 0.0;             ///< in [0, 1]; 0 when not detected
  std::uint32_t track_id = 0;
  cv::Rect2d box;                 ///< tracked person in input-image pixels (prediction while coasting)
  /// Synchronous: this frame was scanned whole. Asynchronous: a whole-frame scan of an earlier
  /// frame (scan_lag frames ago) finished and was merged into the tracker at this frame.
  bool full_scan = false;
  int scan_lag = 0;
  /// false: nothing has looked at this frame (asynchronous mode without a track, before the first
  /// whole-frame scan finished): no verdict, publish nothing. Without a track, later frames carry
  /// the newest scan's verdict (nobody found) until a scan finds someone.
  bool scored = true;
  std::vector<Detection> detections;  ///< this frame's region or whole-frame detections (and a merged
                                      ///< scan's, shifted by the track's motion), input-image pixels
};

/// The smallest frame the scorer takes: kMinFrameSide px on each side after the max_width
/// downscale (a 20000x1 frame would be scaled to 1920x0).
constexpr int kMinFrameSide = 16;

class CameraScorer
{
public:
  /// Throws std::invalid_argument naming the first bad parameter or an unloadable model. With
  /// full_scan_thread, warms the region search up and starts the worker thread (which makes its
  /// own detector members at its first scan).
  explicit CameraScorer(const CameraScorerParameters& parameters);
  ~CameraScorer();

  /// Scores the tracked person in one frame (8-bit BGR, BGRA or mono). `target`: where the person
  /// tracked by another sensor projects into this image (pixels), if known. An empty image: not
  /// detected. Throws std::invalid_argument on a frame of another depth or smaller than
  /// kMinFrameSide after the downscale. Calls must not overlap (one caller thread at a time).
  CameraScore process(const cv::Mat& image, const std::optional<cv::Point2d>& target = {});

  /// Asynchronous mode: blocks until the scan in progress (if any) is finished, so that the next
  /// process() merges it (tests and benchmarks: a deterministic sequence). No-op when synchronous.
  void waitForFullScan();

  /// The whole-frame pass alone (every member on the whole frame, downscaled to max_width; boxes
  /// in input-image pixels), without touching the tracker: the periodic scan for new people.
  std::vector<Detection> fullFrameDetections(const cv::Mat& image);
  /// Each member's own whole-frame detections, not merged (input-image pixels): for calibration.
  std::vector<Detection> memberDetections(const cv::Mat& image);

  void reset();
  const CameraScorerParameters& parameters() const { return parameters_; }
  std::uint64_t frames() const { return frames_; }
  /// Whole-frame scans done (synchronous) or merged (asynchronous).
  std::uint64_t fullScans() const { return full_scans_; }
  /// Asynchronous mode: wall time of the newest scan on the worker (ms), scans that threw, and the
  /// newest error.
  double lastScanMilliseconds() const { return last_scan_ms_; }
  std::uint64_t scanErrors() const { return scan_errors_; }
  const std::string& lastScanError() const { return last_scan_error_; }

private:
  double detectionScale(const cv::Mat& image) const;
  cv::Mat downscale(const cv::Mat& image, double scale) const;
  std::vector<Detection> regionDetections(const cv::Mat& small, const cv::Rect2d& prediction, bool* left_frame);
  std::vector<Detection> searchSynchronously(const cv::Mat& small, CameraScore& result);
  std::vector<Detection> searchAsynchronously(const cv::Mat& small, const std::optional<cv::Point2d>& target,
                                              CameraScore& result, bool* scan_due);
  void mergeScan(const FullScanResult& scan, const cv::Size& size, const std::optional<cv::Point2d>& target,
                 CameraScore& result);
  void submitScan(const cv::Mat& small, bool owned);
  CameraScorerParameters parameters_;
  EnsembleDetector ensemble_;
  CameraTracker tracker_;
  std::uint64_t frames_ = 0;
  std::uint64_t full_scans_ = 0;
  int since_full_scan_ = 0;
  cv::Size min_size_{ 0, 0 };
  // asynchronous mode: the worker (its own detector members inside its scan function)
  std::unique_ptr<FullScanWorker> worker_;
  std::uint64_t generation_ = 0;
  std::vector<Detection> merged_;  ///< the newest merged scan's boxes, for this frame's result
  double last_scan_ms_ = 0.0;
  std::uint64_t scan_errors_ = 0;
  std::string last_scan_error_;
};

}  // namespace reliability_fusion
