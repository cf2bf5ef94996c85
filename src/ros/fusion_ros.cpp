#include "reliability_fusion/ros/fusion_ros.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <geometry_msgs/PointStamped.h>
#include <xmlrpcpp/XmlRpcException.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "reliability_fusion/position_fusion.h"

namespace reliability_fusion
{

namespace
{

std::string describe(const XmlRpc::XmlRpcValue& v)
{
  XmlRpc::XmlRpcValue copy = v;
  switch (copy.getType())
  {
    case XmlRpc::XmlRpcValue::TypeString:
      return "'" + static_cast<std::string>(copy) + "'";
    case XmlRpc::XmlRpcValue::TypeArray:
    {
      std::string s = "[";
      for (int i = 0; i < copy.size(); ++i)
      {
        s += (i ? ", " : "") + describe(copy[i]);
      }
      return s + "]";
    }
    default:
    {
      std::ostringstream out;
      copy.write(out);
      return out.str();
    }
  }
}

bool readNumber(const ros::NodeHandle& pnh, const std::string& name, double& value, const std::string& range)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v))
  {
    return false;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
  {
    value = static_cast<double>(v);
  }
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
  {
    value = static_cast<int>(v);
  }
  else
  {
    throw std::invalid_argument(parameterError("~" + name, describe(v), "a number " + range));
  }
  return true;
}

void readDouble(const ros::NodeHandle& pnh, const std::string& name, double& value, const std::string& range)
{
  readNumber(pnh, name, value, range);
}

void readInt(const ros::NodeHandle& pnh, const std::string& name, long long& value, const std::string& range)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v))
  {
    return;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
  {
    value = static_cast<int>(v);
    return;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
  {
    const double d = static_cast<double>(v);
    if (std::floor(d) == d && std::fabs(d) < 1e15)
    {
      value = static_cast<long long>(d);
      return;
    }
  }
  throw std::invalid_argument(parameterError("~" + name, describe(v), "an integer " + range));
}

void readString(const ros::NodeHandle& pnh, const std::string& name, std::string& value, const std::string& range)
{
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v))
  {
    return;
  }
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
  {
    throw std::invalid_argument(parameterError("~" + name, describe(v), range));
  }
  value = static_cast<std::string>(v);
}

bool isValidModalityName(const std::string& s)
{
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0])))
  {
    return false;
  }
  for (char c : s)
  {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
    {
      return false;
    }
  }
  return true;
}

}  // namespace

FusionRosParameters FusionRosParameters::fromParameterServer(const ros::NodeHandle& pnh)
{
  FusionRosParameters p;
  FusionParameters& f = p.fusion;

  XmlRpc::XmlRpcValue list;
  if (pnh.getParam("modalities", list))
  {
    const std::string range = "a non-empty list of distinct names like [camera, cloud] (letters, digits, _)";
    if (list.getType() != XmlRpc::XmlRpcValue::TypeArray || list.size() == 0)
    {
      throw std::invalid_argument(parameterError("~modalities", describe(list), range));
    }
    p.modalities.clear();
    for (int i = 0; i < list.size(); ++i)
    {
      if (list[i].getType() != XmlRpc::XmlRpcValue::TypeString ||
          !isValidModalityName(static_cast<std::string>(list[i])))
      {
        throw std::invalid_argument(parameterError("~modalities", describe(list), range));
      }
      const std::string name = static_cast<std::string>(list[i]);
      for (const auto& seen : p.modalities)
      {
        if (seen == name)
        {
          throw std::invalid_argument(parameterError("~modalities", describe(list), range));
        }
      }
      p.modalities.push_back(name);
    }
  }

  long long window = static_cast<long long>(f.window);
  readInt(pnh, "window", window, "in [2, 1000000]");
  if (window < 2 || window > static_cast<long long>(kMaxWindow))
  {
    throw std::invalid_argument(parameterError("~window", std::to_string(window), "an integer in [2, 1000000]"));
  }
  f.window = static_cast<std::size_t>(window);

  readDouble(pnh, "prior_mean", f.prior_mean, "in [0, 1]");
  readDouble(pnh, "prior_std", f.prior_std, "in [1e-6, 10]");
  readDouble(pnh, "epsilon", f.epsilon, "in [1e-12, 1]");
  readDouble(pnh, "process_noise", f.process_noise, "in [0, 1]");
  readDouble(pnh, "threshold", f.threshold, "in [0, 1]");
  readDouble(pnh, "slow_threshold", f.slow_threshold, "in [0, 1]");
  readDouble(pnh, "brake_threshold", f.brake_threshold, "in [slow_threshold, 1]");
  try
  {
    f.validate();
  }
  catch (const std::invalid_argument& e)
  {
    // "NAME = V is out of range: NAME must be R" -> the same with ROS private names (~NAME)
    std::string message = e.what();
    const std::string name = message.substr(0, message.find(" = "));
    const std::string must = ": " + name + " must";
    const auto at = message.find(must);
    if (at != std::string::npos)
    {
      message.replace(at, must.size(), ": ~" + name + " must");
    }
    throw std::invalid_argument("~" + message);
  }

  readDouble(pnh, "rate", p.rate, "in (0, 1000]");
  if (!(p.rate > 0.0 && p.rate <= 1000.0))
  {
    throw std::invalid_argument(parameterError("~rate", p.rate, "in (0, 1000] Hz"));
  }
  readDouble(pnh, "timeout", p.timeout, "> 0");
  if (!(p.timeout > 0.0) || !std::isfinite(p.timeout))
  {
    throw std::invalid_argument(parameterError("~timeout", p.timeout, "finite and > 0 s"));
  }
  std::string no_detection = "missing";
  readString(pnh, "no_detection", no_detection, "'missing' or 'zero'");
  if (no_detection == "missing")
  {
    p.no_detection = NoDetectionPolicy::Missing;
  }
  else if (no_detection == "zero")
  {
    p.no_detection = NoDetectionPolicy::Zero;
  }
  else
  {
    throw std::invalid_argument(parameterError("~no_detection", "'" + no_detection + "'", "'missing' or 'zero'"));
  }
  readString(pnh, "output_frame", p.output_frame, "a non-empty frame id");
  if (p.output_frame.empty())
  {
    throw std::invalid_argument(parameterError("~output_frame", "''", "a non-empty frame id"));
  }
  long long queue_size = p.queue_size;
  readInt(pnh, "queue_size", queue_size, "in [1, 10000]");
  if (queue_size < 1 || queue_size > 10000)
  {
    throw std::invalid_argument(parameterError("~queue_size", std::to_string(queue_size), "an integer in [1, 10000]"));
  }
  p.queue_size = static_cast<int>(queue_size);
  return p;
}

FusionRos::FusionRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name)
  : nh_(nh), pnh_(pnh), name_(name)
{
}

FusionRos::~FusionRos()
{
  // Stop every source of callbacks before the members they use go away.
  timer_.stop();
  for (auto& m : modalities_)
    m.subscriber.shutdown();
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

  modalities_.resize(parameters_.modalities.size());
  publisher_ = nh_.advertise<FusedScore>("fused", 10);
  for (std::size_t m = 0; m < modalities_.size(); ++m)
  {
    modalities_[m].name = parameters_.modalities[m];
    modalities_[m].subscriber = nh_.subscribe<ModalityScore>(
        modalities_[m].name + "/score", static_cast<uint32_t>(parameters_.queue_size),
        [this, m](const ModalityScore::ConstPtr& msg) { scoreCallback(m, msg); });
  }

  diagnostics_.reset(new diagnostic_updater::Updater(nh_, pnh_, name_));
  diagnostics_->setHardwareID("reliability_fusion");
  diagnostics_->add("fusion", this, &FusionRos::diagnose);

  reconfigure_server_.reset(new dynamic_reconfigure::Server<FusionConfig>(reconfigure_mutex_, pnh_));
  reconfigure_server_->setCallback(
      [this](FusionConfig& config, uint32_t level) { reconfigureCallback(config, level); });

  timer_ = nh_.createTimer(ros::Duration(1.0 / parameters_.rate),
                           [this](const ros::TimerEvent& e) { timerCallback(e); });

  std::ostringstream topics;
  for (const auto& m : modalities_)
  {
    topics << ' ' << m.subscriber.getTopic();
  }
  ROS_INFO("%s: fusing%s into %s at %.1f Hz (window %zu, prior %.3f/%.3f, q %g, threshold %.2f)", name_.c_str(),
           topics.str().c_str(), publisher_.getTopic().c_str(), parameters_.rate, parameters_.fusion.window,
           parameters_.fusion.prior_mean, parameters_.fusion.prior_std, parameters_.fusion.process_noise,
           parameters_.fusion.threshold);
}

bool FusionRos::transformPosition(Modality& modality, const ModalityScore& msg)
{
  geometry_msgs::PointStamped in;
  in.header = msg.header;
  in.point = msg.position;
  if (!std::isfinite(in.point.x) || !std::isfinite(in.point.y) || !std::isfinite(in.point.z))
  {
    ++modality.bad_positions;
    ROS_WARN_THROTTLE(5.0, "%s: %s reported a non-finite position; publishing without it", name_.c_str(),
                      modality.name.c_str());
    return false;
  }
  if (in.header.frame_id.empty() || in.header.frame_id == parameters_.output_frame)
  {
    // an empty frame_id is taken to be ~output_frame
    modality.position = Eigen::Vector3d(in.point.x, in.point.y, in.point.z);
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
    ++modality.tf_failures;
    ROS_WARN_THROTTLE(5.0, "%s: %s: no transform %s -> %s (%s); publishing without its position", name_.c_str(),
                      modality.name.c_str(), msg.header.frame_id.c_str(), parameters_.output_frame.c_str(), e.what());
    return false;
  }
  modality.position = Eigen::Vector3d(out.point.x, out.point.y, out.point.z);
  return modality.position.allFinite();
}

void FusionRos::scoreCallback(std::size_t m, const ModalityScore::ConstPtr& msg)
{
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  Modality& modality = modalities_[m];
  ++modality.messages;
  if (msg->modality != modality.name)
  {
    ++modality.rejected_name;
    ROS_WARN_THROTTLE(5.0, "%s: rejected a score on %s whose modality is '%s' (expected '%s'); check the wiring",
                      name_.c_str(), modality.subscriber.getTopic().c_str(), msg->modality.c_str(),
                      modality.name.c_str());
    return;
  }
  const ros::Time now = ros::Time::now();
  const ros::Time stamp = msg->header.stamp.isZero() ? now : msg->header.stamp;
  // Differences in double seconds: ros::Time subtraction throws beyond +-68 years.
  const double ahead = stamp.toSec() - now.toSec();
  const double tolerance = std::max(parameters_.timeout, 1.0);
  if (!now.isZero() && ahead > tolerance)
  {
    ++modality.rejected_stamp;
    ROS_WARN_THROTTLE(5.0, "%s: rejected a %s score stamped %.3f s, %.3f s in the future (clocks out of sync?)",
                      name_.c_str(), modality.name.c_str(), stamp.toSec(), ahead);
    return;
  }
  if (!modality.newest_stamp.isZero() && stamp < modality.newest_stamp)
  {
    const double back = modality.newest_stamp.toSec() - stamp.toSec();
    if (back > tolerance)
    {
      // a bag restarted (without --clock), a sensor's clock reset
      resetAfterTimeJump(modality.name + " score stamp " + std::to_string(stamp.toSec()) + " s is " +
                         std::to_string(back) + " s older than its previous one");
    }
    else
    {
      ++modality.out_of_order;
      ROS_WARN_THROTTLE(5.0, "%s: dropped a %s score %.3f s older than the previous one (out of order)",
                        name_.c_str(), modality.name.c_str(), back);
      return;
    }
  }

  if (!msg->detected)
  {
    modality.newest_stamp = stamp;  // the scorer is alive: it looked and saw no person
    ++modality.not_detected;
    modality.has_position = false;
    if (parameters_.no_detection == NoDetectionPolicy::Missing)
    {
      return;
    }
  }
  const double score = msg->detected ? static_cast<double>(msg->score) : 0.0;
  const ScoreStatus status = core_->addScore(m, score);
  if (status == ScoreStatus::Rejected)
  {
    ++modality.rejected_nonfinite;
    modality.has_position = false;
    ROS_WARN_THROTTLE(5.0, "%s: rejected a non-finite score (%f) from %s", name_.c_str(), score, modality.name.c_str());
    return;
  }
  modality.newest_stamp = stamp;
  if (status == ScoreStatus::Clamped)
  {
    ++modality.clamped;
    ROS_WARN_THROTTLE(5.0, "%s: clamped a score of %f from %s into [0, 1]", name_.c_str(), score,
                      modality.name.c_str());
  }
  modality.has_position = msg->detected && msg->has_position && transformPosition(modality, *msg);
}

void FusionRos::resetAfterTimeJump(const std::string& why)
{
  ++time_jumps_;
  ROS_WARN("%s: time jumped backwards (%s): windows and prior reset", name_.c_str(), why.c_str());
  core_->reset();
  for (auto& m : modalities_)
  {
    m.newest_stamp = ros::Time();
    m.has_position = false;
  }
  last_step_time_ = ros::Time();
  last_diagnostics_time_ = ros::Time();
  if (tf_buffer_)
  {
    tf_buffer_->clear();
  }
}

void FusionRos::timerCallback(const ros::TimerEvent&)
{
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  if (!last_step_time_.isZero() && now < last_step_time_)
  {
    resetAfterTimeJump("clock went from " + std::to_string(last_step_time_.toSec()) + " s to " +
                       std::to_string(now.toSec()) + " s");
  }
  last_step_time_ = now;

  // method.md section 6: present = a new score since the previous step and the newest score
  // no older than ~timeout. A stamp slightly in the future (clock skew) counts as fresh.
  std::vector<bool> delivered(modalities_.size(), false);
  std::vector<double> ages(modalities_.size(), -1.0);
  for (std::size_t m = 0; m < modalities_.size(); ++m)
  {
    Modality& modality = modalities_[m];
    bool fresh = false;
    if (!modality.newest_stamp.isZero())
    {
      ages[m] = now.toSec() - modality.newest_stamp.toSec();
      fresh = ages[m] <= parameters_.timeout;
    }
    modality.stale = !fresh;
    delivered[m] = fresh && core_->newSamples(m) > 0;
  }
  const FusionResult r = core_->step(delivered);

  FusedScore::Ptr msg(new FusedScore);
  msg->header.stamp = now;
  msg->header.frame_id = parameters_.output_frame;
  msg->score = r.fused;
  msg->variance = r.variance;
  msg->prior_mean = r.prior_mean;
  msg->prior_variance = r.prior_variance;
  msg->prior_weight = r.prior_weight;
  msg->detected = r.detected;
  msg->level = static_cast<uint8_t>(r.level);
  msg->threshold = parameters_.fusion.threshold;
  msg->average = r.average;
  msg->maximum = r.maximum;
  msg->num_present = static_cast<uint32_t>(r.num_present);
  msg->step = static_cast<uint32_t>(r.step);
  msg->modalities.resize(modalities_.size());
  std::vector<WeightedPosition> positions;
  for (std::size_t m = 0; m < modalities_.size(); ++m)
  {
    Modality& modality = modalities_[m];
    const ModalityResult& mr = r.modalities[m];
    ModalityState& s = msg->modalities[m];
    s.modality = modality.name;
    s.present = mr.present;
    modality.present = mr.present;
    s.latest_score = mr.latest;
    s.mean = mr.mean;
    s.variance = mr.variance;
    s.weight = mr.weight;
    s.window_fill = static_cast<uint32_t>(mr.window_fill);
    s.new_scores = static_cast<uint32_t>(mr.new_samples);
    s.age = ages[m];
    s.rejected = static_cast<uint32_t>(modality.rejected_nonfinite + modality.rejected_name + modality.rejected_stamp);
    s.clamped = static_cast<uint32_t>(modality.clamped);
    s.not_detected = static_cast<uint32_t>(modality.not_detected);
    s.has_position = modality.has_position && !modality.stale;
    if (s.has_position)
    {
      s.position.x = modality.position.x();
      s.position.y = modality.position.y();
      s.position.z = modality.position.z();
      if (mr.present)
      {
        positions.push_back({ modality.position, mr.weight });
      }
    }
  }
  const auto position = fusePositions(positions);
  msg->has_position = static_cast<bool>(position);
  if (position)
  {
    msg->position.x = position->x();
    msg->position.y = position->y();
    msg->position.z = position->z();
  }
  publisher_.publish(msg);
  diagnostics_->update();
}

void FusionRos::reconfigureCallback(FusionConfig& config, uint32_t)
{
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  FusionParameters p = parameters_.fusion;
  p.threshold = config.threshold;
  p.slow_threshold = config.slow_threshold;
  p.brake_threshold = config.brake_threshold;
  p.window = static_cast<std::size_t>(config.window);
  p.process_noise = config.process_noise;
  p.prior_mean = config.prior_mean;
  p.prior_std = config.prior_std;
  try
  {
    core_->setParameters(p);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR("%s: dynamic_reconfigure change refused: %s", name_.c_str(), e.what());
    const FusionParameters& c = parameters_.fusion;
    config.threshold = c.threshold;
    config.slow_threshold = c.slow_threshold;
    config.brake_threshold = c.brake_threshold;
    config.window = static_cast<int>(c.window);
    config.process_noise = c.process_noise;
    config.prior_mean = c.prior_mean;
    config.prior_std = c.prior_std;
    return;
  }
  if (p.window != parameters_.fusion.window || p.threshold != parameters_.fusion.threshold ||
      p.process_noise != parameters_.fusion.process_noise || p.prior_mean != parameters_.fusion.prior_mean ||
      p.prior_std != parameters_.fusion.prior_std || p.slow_threshold != parameters_.fusion.slow_threshold ||
      p.brake_threshold != parameters_.fusion.brake_threshold)
  {
    ROS_INFO("%s: reconfigured: window %zu, prior %g/%g, q %g, threshold %g, slow %g, brake %g", name_.c_str(),
             p.window, p.prior_mean, p.prior_std, p.process_noise, p.threshold, p.slow_threshold, p.brake_threshold);
  }
  parameters_.fusion = p;
}

void FusionRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  const double elapsed = last_diagnostics_time_.isZero() ? 0.0 : (now - last_diagnostics_time_).toSec();
  std::size_t stale = 0;
  std::string stale_names;
  for (std::size_t m = 0; m < modalities_.size(); ++m)
  {
    Modality& modality = modalities_[m];
    if (elapsed > 0.0)
    {
      modality.rate = static_cast<double>(modality.messages - modality.messages_at_last_diagnostics) / elapsed;
    }
    modality.messages_at_last_diagnostics = modality.messages;
    const std::string& n = modality.name;
    status.add(n + " present", modality.present ? "true" : "false");
    status.add(n + " stale", modality.stale ? "true" : "false");
    status.addf(n + " rate (Hz)", "%.2f", modality.rate);
    status.addf(n + " age (s)", "%.3f",
                modality.newest_stamp.isZero() ? -1.0 : now.toSec() - modality.newest_stamp.toSec());
    status.add(n + " window fill", static_cast<unsigned>(core_->window(m).fill()));
    status.add(n + " rejected non-finite", static_cast<unsigned>(modality.rejected_nonfinite));
    status.add(n + " rejected wrong modality", static_cast<unsigned>(modality.rejected_name));
    status.add(n + " clamped", static_cast<unsigned>(modality.clamped));
    status.add(n + " not detected", static_cast<unsigned>(modality.not_detected));
    status.add(n + " transform failures", static_cast<unsigned>(modality.tf_failures));
    status.add(n + " rejected future stamp", static_cast<unsigned>(modality.rejected_stamp));
    status.add(n + " out of order", static_cast<unsigned>(modality.out_of_order));
    status.add(n + " bad positions", static_cast<unsigned>(modality.bad_positions));
    if (modality.stale)
    {
      ++stale;
      stale_names += (stale_names.empty() ? "" : ", ") + n;
    }
  }
  last_diagnostics_time_ = now;
  status.add("time jumps", static_cast<unsigned>(time_jumps_));
  status.add("steps", static_cast<unsigned>(core_->stepCount()));
  status.add("numerical resets", static_cast<unsigned>(core_->numericalResets()));
  status.addf("prior variance", "%.6g", core_->priorVariance());
  if (stale == modalities_.size())
  {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR,
                    "all modalities stale (no score within %.2f s): prior only", parameters_.timeout);
  }
  else if (stale > 0)
  {
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "stale (no score within %.2f s): %s",
                    parameters_.timeout, stale_names.c_str());
  }
  else
  {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "all modalities fresh");
  }
}

}  // namespace reliability_fusion
