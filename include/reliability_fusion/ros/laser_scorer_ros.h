// ROS wrapper of LaserScorer: parameters, lazy scan subscription, LaserScan checks, tf2 into
// ~base_frame, ModalityScore / target publishing, the segments cloud and markers while someone
// listens, diagnostics. Used unchanged by LaserScorerNodelet and laser_scorer_node.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/laser/laser_scorer.h"

namespace reliability_fusion
{

/// The scan as the ROS-free core takes it (the ranges are copied; nothing is checked here).
PlanarScan planarScanFromMessage(const sensor_msgs::LaserScan& msg);

/// The laser scorer's parameters from ~ (defaults where unset): the core's parameters under their
/// own names, ~model_file (a YAML leg model) and ~leg_weights, ~pair_weights, ~single_weights.
/// Throws std::invalid_argument naming the parameter and its range.
LaserScorerParameters readLaserScorerParameters(const ros::NodeHandle& pnh);

class LaserScorerRos
{
public:
  LaserScorerRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name);
  ~LaserScorerRos();
  /// Reads and validates the parameters (std::invalid_argument naming the parameter), advertises;
  /// `scan` is subscribed while any output has a subscriber.
  void initialize();

private:
  void connectCallback();
  void scanCallback(const sensor_msgs::LaserScanConstPtr& msg);
  std::optional<Eigen::Isometry3d> toBase(const std_msgs::Header& header);
  void publishDebug(const std_msgs::Header& header, const LaserScore& r);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  mutable std::mutex mutex_;
  std::mutex connect_mutex_;
  ros::NodeHandle nh_, pnh_;
  std::string name_;
  std::string modality_ = "laser";
  std::string base_frame_ = "base_link";
  double transform_timeout_ = 0.05;
  int queue_size_ = 1;
  LaserScorerParameters parameters_;
  std::unique_ptr<LaserScorer> scorer_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  ros::Subscriber scan_sub_;
  ros::Publisher score_pub_, target_pub_, segments_pub_, markers_pub_;
  ros::WallTimer diagnostics_timer_;
  std::uint64_t scans_ = 0, detected_ = 0, bad_scans_ = 0, tf_failures_ = 0, time_jumps_ = 0, switches_ = 0;
  std::string last_bad_scan_;
  double last_processing_ms_ = 0.0;
  std::size_t last_segments_ = 0, last_people_ = 0;
};

}  // namespace reliability_fusion
