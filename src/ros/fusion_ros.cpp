#include "reliability_fusion/ros/fusion_ros.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <geometry_msgs/PointStamped.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <xmlrpcpp/XmlRpcException.h>

#include "reliability_fusion/ros/parameters.h"

namespace reliability_fusion
{

namespace
{
bool isValidModalityName(const std::string& s)
{
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0])))
  {
    return false;
  }
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

void readModalities(const ros::NodeHandle& pnh, std::vector<std::string>& modalities)
{
  const std::string range = "a non-empty list of distinct names like [camera, cloud] (letters, digits, _)";
  std::vector<std::string> list = modalities;
  readParameter(pnh, "modalities", list, range);
  auto fail = [&]() {
    XmlRpc::XmlRpcValue v;
    pnh.getParam("modalities", v);
    throw std::invalid_argument(parameterError("~modalities", describe(v), range));
  };
  if (list.empty())
    fail();
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    if (!isValidModalityName(list[i]) || std::find(list.begin(), list.begin() + i, list[i]) != list.begin() + i)
      fail();
  }
  modalities = list;
}

void readFusionParameters(const ros::NodeHandle& pnh, FusionParameters& f)
{
  readParameter(pnh, "window", f.window, "in [2, 1000000]");
  readParameter(pnh, "prior_mean", f.prior_mean, "in [0, 1]");
  readParameter(pnh, "prior_std", f.prior_std, "in [1e-6, 10]");
  readParameter(pnh, "epsilon", f.epsilon, "in [1e-12, 1]");
  readParameter(pnh, "threshold", f.threshold, "in [0, 1]");
  readParameter(pnh, "slow_threshold", f.slow_threshold, "in [0, 1]");
  readParameter(pnh, "brake_threshold", f.brake_threshold, "in [slow_threshold, 1]");
  readParameter(pnh, "timeout", f.timeout, "in [0.001, 3600] s");
  readParameter(pnh, "process_noise", f.process_noise, "in [0, 1]");
  readParameter(pnh, "process_noise_rate", f.process_noise_rate, "in [1e-4, 100] per second");
  readParameter(pnh, "jump_gate", f.jump_gate, "in [0, 10]");
  readParameter(pnh, "variance_floor", f.variance_floor, "in [1e-4, 0.25]");
  readParameter(pnh, "clear_confidence", f.clear_confidence, "in [0, 10]");
  std::string text = toString(f.no_detection);
  readParameter(pnh, "no_detection", text, "'auto', 'missing' or 'zero'");
  if (!parseNoDetection(text, f.no_detection))
    throw std::invalid_argument(parameterError("~no_detection", "'" + text + "'", "'auto', 'missing' or 'zero'"));
  text = toString(f.blind_level);
  readParameter(pnh, "blind_level", text, "'slow' or 'brake'");
  if (!parseBlindLevel(text, f.blind_level))
    throw std::invalid_argument(parameterError("~blind_level", "'" + text + "'", "'slow' or 'brake'"));
  try
  {
    f.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(privateParameterError(e.what()));
  }
}
/// The numeric fields dynamic_reconfigure and FusionParameters share, in both directions:
/// `f(config_field, parameter_field)`.
template <class Config, class Parameters, class F>
void forEachNumber(Config& config, Parameters& p, F f)
{
  f(config.threshold, p.threshold);
  f(config.slow_threshold, p.slow_threshold);
  f(config.brake_threshold, p.brake_threshold);
  f(config.process_noise, p.process_noise);
  f(config.process_noise_rate, p.process_noise_rate);
  f(config.jump_gate, p.jump_gate);
  f(config.variance_floor, p.variance_floor);
  f(config.clear_confidence, p.clear_confidence);
  f(config.timeout, p.timeout);
  f(config.prior_mean, p.prior_mean);
  f(config.prior_std, p.prior_std);
}

void fillConfig(FusionConfig& config, FusionParameters p)
{
  config.mode = toString(p.mode);
  config.blind_level = toString(p.blind_level);
  config.window = static_cast<int>(p.window);
  forEachNumber(config, p, [](double& c, double& v) { c = v; });
}

/// The parameters a reconfigure request asks for; false when a name (mode, blind level) is unknown.
bool applyConfig(FusionConfig config, FusionParameters& p)
{
  if (!parseFusionMode(config.mode, p.mode) || !parseBlindLevel(config.blind_level, p.blind_level))
    return false;
  p.window = static_cast<std::size_t>(std::max(config.window, 0));
  forEachNumber(config, p, [](double& c, double& v) { v = c; });
  return true;
}
}  // namespace

FusionRosParameters FusionRosParameters::fromParameterServer(const ros::NodeHandle& pnh)
{
  FusionRosParameters p;
  std::string mode = "robot";
  readParameter(pnh, "mode", mode, "'robot' or 'thesis'");
  FusionMode fusion_mode = FusionMode::Robot;
  if (!parseFusionMode(mode, fusion_mode))
    throw std::invalid_argument(parameterError("~mode", "'" + mode + "'", "'robot' or 'thesis'"));
  p.fusion = FusionParameters::defaults(fusion_mode);
  readModalities(pnh, p.modalities);
  readFusionParameters(pnh, p.fusion);
  readParameter(pnh, "rate", p.rate, "in (0, 1000]");
  if (!(p.rate > 0.0 && p.rate <= 1000.0))
    throw std::invalid_argument(parameterError("~rate", p.rate, "in (0, 1000] Hz"));
  readParameter(pnh, "output_frame", p.output_frame, "a non-empty frame id");
  if (p.output_frame.empty())
    throw std::invalid_argument(parameterError("~output_frame", "''", "a non-empty frame id"));
  readParameter(pnh, "queue_size", p.queue_size, "in [1, 10000]");
  if (p.queue_size < 1 || p.queue_size > 10000)
    throw std::invalid_argument(parameterError("~queue_size", std::to_string(p.queue_size), "an integer in [1, 10000]"));
  return p;
}

FusionRos::FusionRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name)
  : nh_(nh), pnh_(pnh), name_(name)
{
  nh_.setCallbackQueue(&queue_);
  pnh_.setCallbackQueue(&queue_);
}

FusionRos::~FusionRos()
{
  // Stop every source of callbacks before the members they use go away.
  if (spinner_)
    spinner_->stop();
  timer_.stop();
  for (auto& in : inputs_)
    in.subscriber.shutdown();
  reconfigure_server_.reset();
  diagnostics_.reset();
}

void FusionRos::initialize()
{
  try
  {
    parameters_ = FusionRosParameters::fromParameterServer(pnh_);
  }
  catch (const XmlRpc::XmlRpcException& e)
  {
    throw std::invalid_argument("a parameter of " + pnh_.getNamespace() + " has an unusable type: " + e.getMessage());
  }
  core_.reset(new FusionCore(parameters_.fusion, parameters_.modalities));
  tf_buffer_.reset(new tf2_ros::Buffer());
  tf_listener_.reset(new tf2_ros::TransformListener(*tf_buffer_, nh_));

  inputs_.resize(parameters_.modalities.size());
  ros_counters_.resize(parameters_.modalities.size());
  publisher_ = nh_.advertise<FusedScore>("fused", 10);
  for (std::size_t m = 0; m < inputs_.size(); ++m)
  {
    inputs_[m].subscriber = nh_.subscribe<ModalityScore>(
        parameters_.modalities[m] + "/score", static_cast<uint32_t>(parameters_.queue_size),
        [this, m](const ModalityScore::ConstPtr& msg) { scoreCallback(m, msg); }, ros::VoidConstPtr(),
        ros::TransportHints().tcpNoDelay());
  }
  diagnostics_.reset(new diagnostic_updater::Updater(nh_, pnh_, name_));
  diagnostics_->setHardwareID("reliability_fusion");
  diagnostics_->add("fusion", this, &FusionRos::diagnose);
  reconfigure_server_.reset(new dynamic_reconfigure::Server<FusionConfig>(reconfigure_mutex_, pnh_));
  // The server starts from the parameters in effect, not from the .cfg defaults.
  FusionConfig config;
  fillConfig(config, parameters_.fusion);
  reconfigure_server_->updateConfig(config);
  reconfigure_server_->setCallback(
      [this](FusionConfig& config, uint32_t level) { reconfigureCallback(config, level); });
  timer_ = nh_.createTimer(ros::Duration(1.0 / parameters_.rate),
                           [this](const ros::TimerEvent& e) { timerCallback(e); });
  spinner_.reset(new ros::AsyncSpinner(1, &queue_));
  spinner_->start();

  std::ostringstream topics;
  for (const auto& in : inputs_)
    topics << ' ' << in.subscriber.getTopic();
  const FusionParameters& f = parameters_.fusion;
  ROS_INFO("%s: %s mode, fusing%s into %s at %.1f Hz (window %zu, timeout %.2f s, slow %.2f, brake %.2f)",
           name_.c_str(), toString(f.mode).c_str(), topics.str().c_str(), publisher_.getTopic().c_str(),
           parameters_.rate, f.window, f.timeout, f.slow_threshold, f.brake_threshold);
}

bool FusionRos::transformPosition(std::size_t m, const ModalityScore& msg, Eigen::Vector3d& position)
{
  geometry_msgs::PointStamped in;
  in.header = msg.header;
  in.point = msg.position;
  if (in.header.frame_id.empty() || in.header.frame_id == parameters_.output_frame)
  {
    position = Eigen::Vector3d(in.point.x, in.point.y, in.point.z);  // empty frame_id: ~output_frame
    return true;
  }
  geometry_msgs::PointStamped out;
  try
  {
    try
    {
      tf_buffer_->transform(in, out, parameters_.output_frame);
    }
    catch (const tf2::ExtrapolationException&)
    {
      in.header.stamp = ros::Time(0);  // fall back to the newest transform
      tf_buffer_->transform(in, out, parameters_.output_frame);
    }
  }
  catch (const tf2::TransformException& e)
  {
    ++inputs_[m].tf_failures;
    ROS_WARN_THROTTLE(5.0, "%s: %s: no transform %s -> %s (%s); publishing without its position", name_.c_str(),
                      parameters_.modalities[m].c_str(), msg.header.frame_id.c_str(),
                      parameters_.output_frame.c_str(), e.what());
    return false;
  }
  position = Eigen::Vector3d(out.point.x, out.point.y, out.point.z);
  return true;
}

void FusionRos::scoreCallback(std::size_t m, const ModalityScore::ConstPtr& msg)
{
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  const std::string& name = parameters_.modalities[m];
  ++inputs_[m].messages;
  if (msg->modality != name)
  {
    ++ros_counters_[m].rejected_name;
    ROS_WARN_THROTTLE(5.0, "%s: rejected a score on %s whose modality is '%s' (expected '%s'); check the wiring",
                      name_.c_str(), inputs_[m].subscriber.getTopic().c_str(), msg->modality.c_str(), name.c_str());
    return;
  }
  const double now = ros::Time::now().toSec();
  const double stamp = msg->header.stamp.isZero() ? now : msg->header.stamp.toSec();
  ScoreInput input = toScoreInput(*msg, stamp);
  const bool finite = std::isfinite(msg->position.x) && std::isfinite(msg->position.y) && std::isfinite(msg->position.z);
  input.has_position = msg->detected && msg->has_position && (!finite || transformPosition(m, *msg, input.position));
  if (input.has_position && !finite)
  {
    input.position = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  // counted by the core
  }
  // Before the clock starts (sim time at 0) the stamp stands for the clock.
  const InputStatus status = core_->addScore(m, input, now > 0.0 ? now : stamp);
  reportTimeJumps();
  switch (status)
  {
    case InputStatus::RejectedNonFinite:
      ROS_WARN_THROTTLE(5.0, "%s: rejected a non-finite score (%f) from %s", name_.c_str(), msg->score, name.c_str());
      break;
    case InputStatus::RejectedFuture:
      ROS_WARN_THROTTLE(5.0, "%s: rejected a %s score stamped %.3f s, %.3f s in the future (clocks out of sync?)",
                        name_.c_str(), name.c_str(), stamp, stamp - now);
      break;
    case InputStatus::RejectedOutOfOrder:
      ROS_WARN_THROTTLE(5.0, "%s: dropped a %s score older than its previous one (out of order)", name_.c_str(),
                        name.c_str());
      break;
    case InputStatus::Clamped:
      ROS_WARN_THROTTLE(5.0, "%s: clamped a score of %f from %s into [0, 1]", name_.c_str(), msg->score, name.c_str());
      break;
    default:
      break;
  }
  if (input.has_position && !finite)
  {
    ROS_WARN_THROTTLE(5.0, "%s: %s reported a non-finite position; publishing without it", name_.c_str(), name.c_str());
  }
}

void FusionRos::reportTimeJumps()
{
  if (core_->timeJumps() != time_jumps_reported_)
  {
    time_jumps_reported_ = core_->timeJumps();
    ROS_WARN("%s: time jumped backwards (the clock went back to %.3f s): windows and estimate reset", name_.c_str(),
             ros::Time::now().toSec());
    last_diagnostics_time_ = ros::Time();
    if (tf_buffer_)
      tf_buffer_->clear();
  }
}

void FusionRos::timerCallback(const ros::TimerEvent&)
{
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  last_ = core_->step(ros::Time::now().toSec());
  reportTimeJumps();
  publisher_.publish(toMessage(last_, *core_, parameters_.output_frame, ros_counters_));
  diagnostics_->update();
}

void FusionRos::reconfigureCallback(FusionConfig& config, uint32_t)
{
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  FusionParameters p = parameters_.fusion;
  if (!applyConfig(config, p))
  {
    ROS_ERROR("%s: dynamic_reconfigure change refused: mode must be 'robot' or 'thesis', blind_level 'slow' or "
              "'brake'", name_.c_str());
  }
  else
  {
    try
    {
      core_->setParameters(p);
      if (p.mode != parameters_.fusion.mode)
        ROS_INFO("%s: reconfigured to %s mode (estimate restarted)", name_.c_str(), toString(p.mode).c_str());
      parameters_.fusion = p;
    }
    catch (const std::invalid_argument& e)
    {
      ROS_ERROR("%s: dynamic_reconfigure change refused: %s", name_.c_str(), e.what());
    }
  }
  fillConfig(config, parameters_.fusion);  // what is in effect (refused values are put back)
}

void FusionRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  const double elapsed = last_diagnostics_time_.isZero() ? 0.0 : (now - last_diagnostics_time_).toSec();
  last_diagnostics_time_ = now;
  std::string stale_names;
  std::size_t stale = 0;
  for (std::size_t m = 0; m < inputs_.size(); ++m)
  {
    Inputs& in = inputs_[m];
    if (elapsed > 0.0)
      in.rate = static_cast<double>(in.messages - in.messages_at_last_diagnostics) / elapsed;
    in.messages_at_last_diagnostics = in.messages;
    const std::string& n = parameters_.modalities[m];
    const ModalityCounters& c = core_->channel(m).counters();
    const bool is_stale = !core_->channel(m).fresh(now.toSec(), parameters_.fusion.timeout);
    const bool present = m < last_.modalities.size() && last_.modalities[m].present;
    status.add(n + " present", present ? "true" : "false");
    status.add(n + " stale", is_stale ? "true" : "false");
    status.addf(n + " rate (Hz)", "%.2f", in.rate);
    status.addf(n + " age (s)", "%.3f", core_->channel(m).age(now.toSec()));
    status.add(n + " window fill", static_cast<unsigned>(core_->window(m).fill()));
    status.add(n + " rejected non-finite", static_cast<unsigned>(c.rejected_nonfinite));
    status.add(n + " rejected wrong modality", static_cast<unsigned>(ros_counters_[m].rejected_name));
    status.add(n + " clamped", static_cast<unsigned>(c.clamped));
    status.add(n + " not detected", static_cast<unsigned>(c.not_detected));
    status.add(n + " transform failures", static_cast<unsigned>(in.tf_failures));
    status.add(n + " rejected future stamp", static_cast<unsigned>(c.rejected_future));
    status.add(n + " out of order", static_cast<unsigned>(c.out_of_order));
    status.add(n + " bad positions", static_cast<unsigned>(c.bad_positions));
    if (is_stale)
    {
      ++stale;
      stale_names += (stale_names.empty() ? "" : ", ") + n;
    }
  }
  const FusionParameters& f = parameters_.fusion;
  status.add("mode", toString(f.mode));
  status.add("level", toString(last_.level));
  status.add("time jumps", static_cast<unsigned>(core_->timeJumps()));
  status.add("steps", static_cast<unsigned>(core_->stepCount()));
  status.add("numerical resets", static_cast<unsigned>(core_->numericalResets()));
  status.addf("estimate variance", "%.6g", core_->estimate().variance);
  if (stale == inputs_.size())
  {
    const std::string consequence = f.mode == FusionMode::Robot
                                        ? "blind: level held at " + toString(std::max(f.blind_level, Level::Slow)) +
                                              " or above"
                                        : "prior only";
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "all modalities stale (no score within %.2f s): %s",
                    f.timeout, consequence.c_str());
  }
  else if (stale > 0)
  {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "stale (no score within %.2f s): %s", f.timeout,
                    stale_names.c_str());
  }
  else
  {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "all modalities fresh");
  }
}

}  // namespace reliability_fusion
