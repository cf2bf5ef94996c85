// The camera modality (issue 4): detector ensemble + tracker + region-of-interest search.
// ROS-free: OpenCV only.
//
// Per frame (issue 11): the default member, the pedestrian SSD, is too slow for every frame on
// one core as a whole-frame pass (the frame and its tiles: 3 network passes on a 4:3 frame, ~5 fps
// on vtest.avi), so the whole-frame pass (fullFrameDetections) runs only on the periodic full
// scan (every full_scan_every frames) and while nothing is tracked; in between, the region
// search runs the network once on a small crop around the tracked person (ssd.region_size), and
// the tracker carries the person from one to the next (~35 fps on vtest.avi, camera_benchmark).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "reliability_fusion/camera/person_detector.h"
#include "reliability_fusion/camera/person_tracker.h"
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
  HogParameters hog;
  HogParameters hog_daimler;      ///< .daimler is forced on
  CascadeParameters upperbody;
  CascadeParameters face;         ///< frontal face cascade, box extended to a body
  DnnParameters dnn;
  SsdParameters ssd;
  TrackerParameters tracker;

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
  bool full_scan = false;         ///< this frame was scanned whole
  std::vector<Detection> detections;  ///< all merged detections, input-image pixels
};

/// Where an 8-bit BGR (or mono) cv::Mat comes from a raw image buffer.
/// Accepted encodings: bgr8, rgb8, bgra8, rgba8, mono8, mono16. Throws std::invalid_argument
/// with a clear message on an unknown encoding, an empty image or a data size that does not
/// match height x step (step >= width x bytes per pixel).
/// `big_endian`: the byte order of 16-bit pixels (sensor_msgs/Image.is_bigendian).
cv::Mat imageToBgr(const std::string& encoding, int width, int height, std::size_t step, const std::uint8_t* data,
                   std::size_t size, bool* copied = nullptr, bool big_endian = false);

class CameraScorer
{
public:
  explicit CameraScorer(const CameraScorerParameters& parameters);

  /// Scores the tracked person in one frame (BGR or mono 8-bit). `target`: where the person
  /// tracked by another sensor projects into this image (pixels), if known.
  CameraScore process(const cv::Mat& image, const std::optional<cv::Point2d>& target = {});

  /// The whole-frame pass alone (every member on the whole frame, downscaled to max_width; boxes
  /// in input-image pixels), without touching the tracker: the periodic scan for new people.
  std::vector<Detection> fullFrameDetections(const cv::Mat& image);
  /// Each member's own whole-frame detections, not merged (input-image pixels): for calibration.
  std::vector<Detection> memberDetections(const cv::Mat& image);

  void reset();
  const CameraScorerParameters& parameters() const { return parameters_; }
  std::uint64_t frames() const { return frames_; }
  std::uint64_t fullScans() const { return full_scans_; }

private:
  double detectionScale(const cv::Mat& image) const;
  cv::Mat downscale(const cv::Mat& image, double scale) const;
  std::vector<Detection> regionDetections(const cv::Mat& small, const cv::Rect2d& prediction, bool* left_frame);
  CameraScorerParameters parameters_;
  EnsembleDetector ensemble_;
  PersonTracker tracker_;
  std::uint64_t frames_ = 0;
  std::uint64_t full_scans_ = 0;
  int since_full_scan_ = 0;
  cv::Size min_size_{ 0, 0 };
};

}  // namespace reliability_fusion
