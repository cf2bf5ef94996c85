// ROS wrapper of FusionCore: parameters, subscriptions, timer, tf2, diagnostics, publishing. The
// core owns the data path (stamps, freshness, windows, estimate, position); this class only
// subscribes, converts, applies tf2, publishes and reports. Used unchanged by the nodelet
// (FusionNodelet) and the plain node (fusion_node).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "reliability_fusion/FusedScore.h"
#include "reliability_fusion/FusionConfig.h"
#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/fusion/fusion_core.h"
#include "reliability_fusion/ros/fusion_conversions.h"

namespace reliability_fusion
{

/// All ROS parameters of the fusion nodelet, read and validated at load.
struct FusionRosParameters
{
  FusionParameters fusion = FusionParameters::robotDefaults();
  std::vector<std::string> modalities{ "camera", "cloud" };
  double rate = 15.0;      ///< Hz, in (0, 1000]
  std::string output_frame = "base_link";
  int queue_size = 10;     ///< per input topic, in [1, 10000]

  /// Reads every parameter from `pnh` (~mode first: it chooses the defaults of the others);
  /// throws std::invalid_argument naming the parameter and its allowed range.
  static FusionRosParameters fromParameterServer(const ros::NodeHandle& pnh);
};

class FusionRos
{
public:
  /// @param nh  inputs `<modality>/score` and output `fused` are relative to it
  /// @param pnh private parameters
  /// @param name the node's or nodelet's name, used in logs and diagnostics
  FusionRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name);
  ~FusionRos();

  /// Reads and validates the parameters, then starts subscriptions, timer, diagnostics and
  /// dynamic_reconfigure. Throws std::invalid_argument on a bad parameter (nothing is started).
  void initialize();

private:
  /// What only the ROS side can count (the core counts the scores themselves).
  struct Inputs
  {
    ros::Subscriber subscriber;
    std::uint64_t messages = 0;
    std::uint64_t messages_at_last_diagnostics = 0;
    std::uint64_t tf_failures = 0;
    double rate = 0.0;  ///< messages per second, measured at each diagnostics update
  };

  void scoreCallback(std::size_t m, const ModalityScore::ConstPtr& msg);
  void timerCallback(const ros::TimerEvent& event);
  void reconfigureCallback(FusionConfig& config, uint32_t level);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  void reportTimeJumps();
  /// The score's position in ~output_frame; false (counted, warned) when it cannot be transformed.
  bool transformPosition(std::size_t m, const ModalityScore& msg, Eigen::Vector3d& position);

  // Declared first, destroyed last: callbacks still running during destruction may lock them.
  boost::recursive_mutex reconfigure_mutex_;
  std::recursive_mutex mutex_;
  /// The fusion's own callback queue and thread: in a manager shared with the scorers, a slow
  /// scorer callback never delays a fusion step.
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::string name_;
  FusionRosParameters parameters_;
  std::unique_ptr<FusionCore> core_;
  std::vector<Inputs> inputs_;
  std::vector<RosInputCounters> ros_counters_;
  FusionResult last_;
  ros::Publisher publisher_;
  ros::Timer timer_;
  ros::Time last_diagnostics_time_;
  std::uint64_t time_jumps_reported_ = 0;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  std::unique_ptr<dynamic_reconfigure::Server<FusionConfig>> reconfigure_server_;
};

}  // namespace reliability_fusion
