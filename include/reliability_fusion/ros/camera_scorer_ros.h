// ROS wrapper of CameraScorer: parameters, lazy image subscription, cv_bridge, target association
// through tf2 and image_geometry, ModalityScore and debug_image publishing, diagnostics.
// Used unchanged by CameraScorerNodelet and camera_scorer_node. By default the scorer's whole-
// frame pass runs on its own worker thread (~full_scan_thread, docs/camera.md): the image
// callback costs one region search.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include <cv_bridge/cv_bridge.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PointStamped.h>
#include <image_geometry/pinhole_camera_model.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/camera/camera_scorer.h"
#include "reliability_fusion/ros/image_conversion.h"
#include "reliability_fusion/ros/scorer_ros_common.h"

namespace reliability_fusion
{

class CameraScorerRos
{
public:
  CameraScorerRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name);
  ~CameraScorerRos();

  /// Reads and validates the parameters (std::invalid_argument naming the parameter and its
  /// range), then advertises; the image is subscribed while `score` or `debug_image` has a
  /// subscriber.
  void initialize();

  /// The newest image received (for tests and diagnostics: inside one process it is the very
  /// object the driver published).
  sensor_msgs::ImageConstPtr lastImage() const;

private:
  void readParameters();
  void imageCallback(const sensor_msgs::ImageConstPtr& msg);
  void processImage(const sensor_msgs::ImageConstPtr& msg);
  void infoCallback(const sensor_msgs::CameraInfoConstPtr& msg);
  void targetCallback(const geometry_msgs::PointStamped::ConstPtr& msg);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  std::optional<cv::Point2d> projectTarget(const std_msgs::Header& image_header, const cv::Size& image_size);

  // Declared first, destroyed last: callbacks still running during destruction may lock them.
  mutable std::mutex mutex_;
  ScorerRosCommon common_;  ///< ~modality, ~queue_size, tf2, diagnostics, the lazy input, skip counters
  ros::NodeHandle pnh_;
  double target_timeout_ = 0.5;
  int opencv_threads_ = 1;  ///< cv::setNumThreads (process-wide) at load; 0 leaves OpenCV's own
  CameraScorerParameters parameters_;
  std::unique_ptr<CameraScorer> scorer_;
  std::unique_ptr<image_transport::ImageTransport> it_;
  image_transport::Subscriber image_sub_;
  image_transport::Publisher debug_pub_;
  ros::Publisher score_pub_;
  ros::Subscriber info_sub_, target_sub_;
  image_geometry::PinholeCameraModel camera_model_;
  bool have_camera_info_ = false;
  geometry_msgs::PointStamped::ConstPtr target_;
  sensor_msgs::ImageConstPtr last_image_;
  // counters
  std::uint64_t frames_ = 0, detected_frames_ = 0, associated_ = 0, bad_targets_ = 0;
  std::uint64_t unscored_ = 0;  ///< frames before the first whole-frame scan's verdict (asynchronous)
  double last_processing_ms_ = 0.0, max_processing_ms_ = 0.0;
};

}  // namespace reliability_fusion
