// What the camera, cloud and laser wrappers share, written once: the input parameters every scorer
// has (~modality, ~queue_size, ~base_frame, ~transform_timeout), tf2, diagnostics published on their
// own wall timer, the lazy subscription (the input is subscribed while any output has a
// subscriber), and the bookkeeping of skipped input (a counter, the last reason, a warning at most
// every 5 s per scorer, so that one scorer's warnings never hide another's in a shared manager).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace reliability_fusion
{

/// The parameters every scorer wrapper reads.
struct ScorerInputParameters
{
  std::string modality;                ///< ~modality: the name in ModalityScore, non-empty
  std::string base_frame = "base_link";  ///< ~base_frame: positions go out in it (empty: the sensor's frame)
  double transform_timeout = 0.05;     ///< ~transform_timeout in [0, 1] s: how long tf2 may wait
  int queue_size = 1;                  ///< ~queue_size in [1, 1000]: 1 = always the newest message
};

/// Reads and checks ~modality and ~queue_size, and with `frames` also ~base_frame and
/// ~transform_timeout; std::invalid_argument naming the parameter and its range.
void readScorerInputParameters(const ros::NodeHandle& pnh, ScorerInputParameters& p, bool frames);

/// Words for one kind of input in warnings and diagnostics ("image"/"images", ...).
struct InputNouns
{
  std::string one, many;
};

class ScorerRosCommon
{
public:
  ScorerRosCommon(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name, InputNouns nouns);
  ~ScorerRosCommon();
  /// Stops the diagnostics timer and closes the input; a wrapper's destructor calls it first, before
  /// the members the callbacks use go away.
  void stop();

  /// Starts tf2 and the diagnostics task `task` (updated every 0.5 s of wall time).
  void start(const std::string& task, std::function<void(diagnostic_updater::DiagnosticStatusWrapper&)> diagnose);

  /// The lazy input: `wanted` says whether any output has a subscriber, `subscribe` opens the
  /// input and `shutdown` closes it. Hold lockInput() while advertising the outputs.
  void setInput(std::function<bool()> wanted, std::function<void()> subscribe, std::function<void()> shutdown);
  std::unique_lock<std::mutex> lockInput() { return std::unique_lock<std::mutex>(input_mutex_); }
  /// The publishers' connect callback: opens or closes the input as `wanted` says.
  void updateInput();
  template <class M>
  ros::Publisher advertise(const std::string& topic, std::uint32_t queue)
  {
    auto connect = [this](const ros::SingleSubscriberPublisher&) { updateInput(); };
    return nh_.advertise<M>(topic, queue, connect, connect);
  }

  /// The transform ~base_frame <- header.frame_id at header.stamp: identity when ~base_frame is
  /// empty or the same frame; std::nullopt when tf2 cannot give it (counted, and a throttled
  /// warning that ends with `consequence`, e.g. "skipped a cloud").
  std::optional<Eigen::Isometry3d> toBase(const std_msgs::Header& header, const std::string& consequence);

  /// Counts a skipped input with its reason and warns "skipped <what>: <why>" (throttled);
  /// `what` defaults to "a <one>".
  void skip(const std::string& why, const std::string& what = "");
  /// "<name>: <message>", at most every 5 s per `kind` of warning from this scorer.
  void warn(const std::string& kind, const std::string& message);

  /// Adds `good_key` (default "<many>": the inputs scored), "bad <many>", "last bad <one>" and
  /// `transform_key` to the status and sets its summary: ERROR when no input was usable, WARN when
  /// some was skipped or had no transform, else OK.
  void summarize(diagnostic_updater::DiagnosticStatusWrapper& status, std::uint64_t good,
                 const std::string& good_key = "", const std::string& transform_key = "transform failures") const;

  const ros::NodeHandle& nh() const { return nh_; }
  const ros::NodeHandle& pnh() const { return pnh_; }
  const std::string& name() const { return name_; }
  tf2_ros::Buffer& tf() { return *tf_buffer_; }
  ScorerInputParameters input;
  std::uint64_t skipped = 0, tf_failures = 0;
  std::string last_skipped;

private:
  ros::NodeHandle nh_, pnh_;
  std::string name_;
  InputNouns nouns_;
  std::mutex input_mutex_;
  std::function<bool()> wanted_;
  std::function<void()> subscribe_, shutdown_;
  bool subscribed_ = false;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  ros::WallTimer diagnostics_timer_;
  std::map<std::string, ros::WallTime> last_warning_;  ///< by kind
};

}  // namespace reliability_fusion
