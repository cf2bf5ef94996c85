#include "reliability_fusion/ros/scorer_ros_common.h"

#include <stdexcept>

#include <tf2_eigen/tf2_eigen.h>

#include "reliability_fusion/common/parameter_error.h"
#include "reliability_fusion/ros/parameters.h"

namespace reliability_fusion
{

void readScorerInputParameters(const ros::NodeHandle& pnh, ScorerInputParameters& p, bool frames)
{
  readParameter(pnh, "modality", p.modality, "a non-empty string");
  if (p.modality.empty())
    throw std::invalid_argument(parameterError("~modality", "''", "a non-empty string"));
  readParameter(pnh, "queue_size", p.queue_size, "an integer in [1, 1000]");
  if (p.queue_size < 1 || p.queue_size > 1000)
    throw std::invalid_argument(parameterError("~queue_size", std::to_string(p.queue_size), "an integer in [1, 1000]"));
  if (!frames)
    return;
  readParameter(pnh, "base_frame", p.base_frame, "a frame id (empty: no transform)");
  readParameter(pnh, "transform_timeout", p.transform_timeout, "a number in [0, 1] s");
  if (!(p.transform_timeout >= 0.0 && p.transform_timeout <= 1.0))
    throw std::invalid_argument(parameterError("~transform_timeout", p.transform_timeout, "in [0, 1] s"));
}

ScorerRosCommon::ScorerRosCommon(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name,
                                 InputNouns nouns)
  : nh_(nh), pnh_(pnh), name_(name), nouns_(std::move(nouns))
{
}

ScorerRosCommon::~ScorerRosCommon()
{
  stop();
}

void ScorerRosCommon::stop()
{
  diagnostics_timer_.stop();
  std::lock_guard<std::mutex> lock(input_mutex_);
  if (subscribed_ && shutdown_)
    shutdown_();
  subscribed_ = false;
  wanted_ = nullptr;
  subscribe_ = shutdown_ = nullptr;
}

void ScorerRosCommon::start(const std::string& task,
                            std::function<void(diagnostic_updater::DiagnosticStatusWrapper&)> diagnose)
{
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh_);
  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh_, pnh_, name_);
  diagnostics_->setHardwareID("reliability_fusion");
  diagnostics_->add(task, std::move(diagnose));
  diagnostics_timer_ =
      nh_.createWallTimer(ros::WallDuration(0.5), [this](const ros::WallTimerEvent&) { diagnostics_->update(); });
}

void ScorerRosCommon::setInput(std::function<bool()> wanted, std::function<void()> subscribe,
                               std::function<void()> shutdown)
{
  wanted_ = std::move(wanted);
  subscribe_ = std::move(subscribe);
  shutdown_ = std::move(shutdown);
}

void ScorerRosCommon::updateInput()
{
  std::lock_guard<std::mutex> lock(input_mutex_);
  if (!wanted_)
    return;
  const bool wanted = wanted_();
  if (wanted && !subscribed_)
    subscribe_();
  else if (!wanted && subscribed_)
    shutdown_();
  subscribed_ = wanted;
}

std::optional<Eigen::Isometry3d> ScorerRosCommon::toBase(const std_msgs::Header& header,
                                                         const std::string& consequence)
{
  if (input.base_frame.empty() || header.frame_id == input.base_frame)
    return Eigen::Isometry3d::Identity();
  try
  {
    return tf2::transformToEigen(tf_buffer_->lookupTransform(input.base_frame, header.frame_id, header.stamp,
                                                             ros::Duration(input.transform_timeout)));
  }
  catch (const tf2::TransformException& e)
  {
    ++tf_failures;
    warn("transform", "no transform " + header.frame_id + " -> " + input.base_frame + " (" + e.what() + "): " + consequence);
    return std::nullopt;
  }
}

void ScorerRosCommon::skip(const std::string& why, const std::string& what)
{
  ++skipped;
  last_skipped = why;
  const std::string thing = what.empty() ? "a " + nouns_.one : what;
  warn("skip " + thing, "skipped " + thing + ": " + why);
}

void ScorerRosCommon::warn(const std::string& kind, const std::string& message)
{
  const ros::WallTime now = ros::WallTime::now();
  ros::WallTime& last = last_warning_[kind];
  if (!last.isZero() && (now - last).toSec() < 5.0)
    return;
  last = now;
  ROS_WARN("%s: %s", name_.c_str(), message.c_str());
}

void ScorerRosCommon::summarize(diagnostic_updater::DiagnosticStatusWrapper& status, std::uint64_t good,
                                const std::string& good_key, const std::string& transform_key) const
{
  status.add(good_key.empty() ? nouns_.many : good_key, static_cast<unsigned>(good));
  status.add("bad " + nouns_.many, static_cast<unsigned>(skipped));
  status.add("last bad " + nouns_.one, last_skipped);
  status.add(transform_key, static_cast<unsigned>(tf_failures));
  if (skipped + tf_failures > 0 && good == 0)
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                   "no usable " + nouns_.one + ": " + (last_skipped.empty() ? "no transform" : last_skipped));
  else if (skipped > 0)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "some " + nouns_.many + " were skipped: " + last_skipped);
  else if (tf_failures > 0)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "some " + nouns_.many + " had no transform");
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "scoring");
}

}  // namespace reliability_fusion
