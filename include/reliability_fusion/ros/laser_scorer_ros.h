// ROS wrapper of LaserScorer: parameters, lazy scan subscription, LaserScan checks, tf2 into
// ~base_frame, ModalityScore / target publishing, the segments cloud and markers while someone
// listens, diagnostics. Used unchanged by LaserScorerNodelet and laser_scorer_node.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/laser/laser_scorer.h"
#include "reliability_fusion/ros/scorer_ros_common.h"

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
  void scanCallback(const sensor_msgs::LaserScanConstPtr& msg);
  void publishDebug(const std_msgs::Header& header, const LaserScore& r);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  mutable std::mutex mutex_;
  ScorerRosCommon common_;  ///< ~modality, ~base_frame, tf2, diagnostics, the lazy input, skip counters
  LaserScorerParameters parameters_;
  std::unique_ptr<LaserScorer> scorer_;
  ros::Subscriber scan_sub_;
  ros::Publisher score_pub_, target_pub_, segments_pub_, markers_pub_;
  std::uint64_t scans_ = 0, detected_ = 0, time_jumps_ = 0, switches_ = 0;
  double last_processing_ms_ = 0.0;
  std::size_t last_segments_ = 0, last_people_ = 0;
};

}  // namespace reliability_fusion
