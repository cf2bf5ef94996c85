// ROS wrapper of CloudScorer: parameters, lazy cloud subscription, PointCloud2 checks and
// conversion (no PCL here), tf2 into ~base_frame, ModalityScore / target / person_cloud / clusters
// publishing, diagnostics. Used unchanged by CloudScorerNodelet and cloud_scorer_node.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/cloud/cloud_scorer.h"
#include "reliability_fusion/ros/conversions.h"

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
  /// The transform into ~base_frame (none when ~base_frame is empty); false (counted) when missing.
  bool toBase(const std_msgs::Header& header, std::optional<Eigen::Isometry3f>& to_base);
  void publish(const sensor_msgs::PointCloud2& msg, const CloudScore& r, const std::optional<Eigen::Isometry3f>& to_base);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  mutable std::mutex mutex_;
  std::mutex connect_mutex_;
  ros::NodeHandle nh_, pnh_;
  std::string name_;
  std::string modality_ = "cloud";
  std::string base_frame_ = "base_link";
  std::string up_axis_ = "auto";
  double transform_timeout_ = 0.05;
  int queue_size_ = 1;
  CloudScorerParameters parameters_;
  std::unique_ptr<CloudScorer> scorer_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  ros::Subscriber cloud_sub_;
  ros::Publisher score_pub_, target_pub_, person_pub_, clusters_pub_;
  ros::WallTimer diagnostics_timer_;
  sensor_msgs::PointCloud2ConstPtr last_cloud_;
  std::uint64_t clouds_ = 0, detected_ = 0, bad_clouds_ = 0, tf_failures_ = 0, no_ground_ = 0;
  std::string last_bad_cloud_;
  double last_processing_ms_ = 0.0;
};

}  // namespace reliability_fusion
