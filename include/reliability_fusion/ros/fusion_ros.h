// ROS wrapper of FusionCore: parameters, subscriptions, timer, tf2, diagnostics, publishing.
// Used unchanged by the nodelet (FusionNodelet) and the plain node (fusion_node).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Core>

#include "reliability_fusion/FusedScore.h"
#include "reliability_fusion/FusionConfig.h"
#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/fusion_core.h"

namespace reliability_fusion
{

/// How a score message with detected == false enters the fusion (~no_detection).
enum class NoDetectionPolicy
{
  Missing,  ///< the modality is missing at that step (the thesis)
  Zero      ///< the message counts as score 0
};

/// All ROS parameters of the fusion nodelet, read and validated at load.
struct FusionRosParameters
{
  FusionParameters fusion;
  std::vector<std::string> modalities{ "camera", "cloud" };
  double rate = 15.0;      ///< Hz, in (0, 1000]
  double timeout = 0.5;    ///< s, > 0
  NoDetectionPolicy no_detection = NoDetectionPolicy::Missing;
  std::string output_frame = "base_link";
  int queue_size = 10;     ///< per input topic, >= 1

  /// Reads every parameter from `pnh`; throws std::invalid_argument naming the parameter and
  /// its allowed range on a bad value or type.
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
  struct Modality
  {
    std::string name;
    ros::Subscriber subscriber;
    ros::Time newest_stamp;        ///< stamp of the newest message (zero: none yet)
    bool has_position = false;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in output_frame
    std::uint64_t messages = 0;
    std::uint64_t messages_at_last_diagnostics = 0;
    std::uint64_t rejected_nonfinite = 0;
    std::uint64_t rejected_name = 0;
    std::uint64_t clamped = 0;
    std::uint64_t not_detected = 0;
    std::uint64_t tf_failures = 0;
    std::uint64_t rejected_stamp = 0;   ///< stamps too far in the future
    std::uint64_t out_of_order = 0;     ///< slightly older than the previous one: dropped
    std::uint64_t bad_positions = 0;
    double rate = 0.0;             ///< messages per second, measured at each diagnostics update
    bool stale = true;
    bool present = false;          ///< used at the last step
  };

  void scoreCallback(std::size_t m, const ModalityScore::ConstPtr& msg);
  void timerCallback(const ros::TimerEvent& event);
  void reconfigureCallback(FusionConfig& config, uint32_t level);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  void resetAfterTimeJump(const std::string& why);
  bool transformPosition(Modality& modality, const ModalityScore& msg);

  // Declared first, destroyed last: callbacks still running during destruction may lock them.
  boost::recursive_mutex reconfigure_mutex_;
  std::recursive_mutex mutex_;
  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::string name_;
  FusionRosParameters parameters_;
  std::unique_ptr<FusionCore> core_;
  std::vector<Modality> modalities_;
  ros::Publisher publisher_;
  ros::Timer timer_;
  ros::Time last_step_time_;
  ros::Time last_diagnostics_time_;
  std::uint64_t time_jumps_ = 0;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  std::unique_ptr<dynamic_reconfigure::Server<FusionConfig>> reconfigure_server_;
};

}  // namespace reliability_fusion
