// ROS wrapper of CloudScorer: parameters, lazy cloud subscription, PointCloud2 checks and
// conversion (no PCL here), tf2 into ~base_frame, ModalityScore / target / person_cloud / clusters
// publishing, diagnostics. Used unchanged by CloudScorerNodelet and cloud_scorer_node.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>

#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/cloud/cloud_scorer.h"
#include "reliability_fusion/ros/conversions.h"
#include "reliability_fusion/ros/scorer_ros_common.h"

namespace reliability_fusion
{

class CloudScorerRos
{
public:
  CloudScorerRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name);
  ~CloudScorerRos();
  /// Reads and validates the parameters (std::invalid_argument naming the parameter), advertises;
  /// `points` is subscribed while any output has a subscriber.
  void initialize();
  /// The newest cloud received (inside one process: the very object the driver published).
  sensor_msgs::PointCloud2ConstPtr lastCloud() const;

private:
  void connectCallback();
  void cloudCallback(const sensor_msgs::PointCloud2ConstPtr& msg);
  void publish(const sensor_msgs::PointCloud2& msg, const CloudScore& r, const std::optional<Eigen::Isometry3f>& to_base);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  mutable std::mutex mutex_;
  ScorerRosCommon common_;  ///< ~modality, ~base_frame, tf2, diagnostics, the lazy input, skip counters
  std::string up_axis_ = "auto";
  CloudScorerParameters parameters_;
  std::unique_ptr<CloudScorer> scorer_;
  ros::Subscriber cloud_sub_;
  ros::Publisher score_pub_, target_pub_, person_pub_, clusters_pub_;
  sensor_msgs::PointCloud2ConstPtr last_cloud_;
  std::uint64_t clouds_ = 0, detected_ = 0, no_ground_ = 0;
  double last_processing_ms_ = 0.0;
};

}  // namespace reliability_fusion
