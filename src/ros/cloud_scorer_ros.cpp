#include "reliability_fusion/ros/cloud_scorer_ros.h"

#include <chrono>
#include <stdexcept>

#include <geometry_msgs/PointStamped.h>
#include <tf2_eigen/tf2_eigen.h>

#include "reliability_fusion/cloud/ground.h"
#include "reliability_fusion/common/parameter_error.h"
#include "reliability_fusion/ros/conversions.h"
#include "reliability_fusion/ros/parameters.h"

namespace reliability_fusion
{


CloudScorerRos::CloudScorerRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name)
  : nh_(nh), pnh_(pnh), name_(name)
{
}

CloudScorerRos::~CloudScorerRos()
{
  diagnostics_timer_.stop();
  cloud_sub_.shutdown();
}

void CloudScorerRos::initialize()
{
  CloudScorerParameters& p = parameters_;
  readParameter(pnh_, "modality", modality_, "a non-empty string");
  readParameter(pnh_, "base_frame", base_frame_, "a frame id (empty: no transform)");
  readParameter(pnh_, "up_axis", up_axis_, "'auto', 'z' or '-y'");
  if (up_axis_ != "auto" && up_axis_ != "z" && up_axis_ != "-y")
    throw std::invalid_argument(parameterError("~up_axis", "'" + up_axis_ + "'", "'auto', 'z' or '-y'"));
  readParameter(pnh_, "transform_timeout", transform_timeout_, "a number in [0, 1] s");
  if (!(transform_timeout_ >= 0.0 && transform_timeout_ <= 1.0))
    throw std::invalid_argument(parameterError("~transform_timeout", transform_timeout_, "in [0, 1] s"));
  readParameter(pnh_, "queue_size", queue_size_, "an integer in [1, 1000]");
  if (queue_size_ < 1 || queue_size_ > 1000)
    throw std::invalid_argument(parameterError("~queue_size", std::to_string(queue_size_), "an integer in [1, 1000]"));
  CloudParameterFields fields = cloudParameterFields(p);
  for (auto& [name, value] : fields.numbers)
    readParameter(pnh_, name, *value, "a number");
  for (auto& [name, value] : fields.integers)
    readParameter(pnh_, name, *value, "an integer");
  for (auto& [name, value] : fields.words)
    readParameter(pnh_, name, *value, "a word (see docs/cloud.md)");
  if (up_axis_ != "auto")
    p.up_axis = up_axis_;
  try
  {
    scorer_ = std::make_unique<CloudScorer>(p);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string("~") + e.what());
  }
  if (p.ground_method == "height_band" && base_frame_.empty())
    throw std::invalid_argument(parameterError("~ground_method", "'height_band'", "'ransac' when ~base_frame is empty"));
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh_);
  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh_, pnh_, name_);
  diagnostics_->setHardwareID("reliability_fusion");
  diagnostics_->add("cloud scorer", this, &CloudScorerRos::diagnose);
  diagnostics_timer_ =
      nh_.createWallTimer(ros::WallDuration(0.5), [this](const ros::WallTimerEvent&) { diagnostics_->update(); });
  std::lock_guard<std::mutex> lock(connect_mutex_);
  auto connect = [this](const ros::SingleSubscriberPublisher&) { connectCallback(); };
  score_pub_ = nh_.advertise<ModalityScore>("score", 10, connect, connect);
  target_pub_ = nh_.advertise<geometry_msgs::PointStamped>("target", 10, connect, connect);
  person_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("person_cloud", 2, connect, connect);
  clusters_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("clusters", 2, connect, connect);
  ROS_INFO("%s: cloud scorer on %s -> %s (base frame '%s')", name_.c_str(), nh_.resolveName("points").c_str(),
           score_pub_.getTopic().c_str(), base_frame_.c_str());
}

void CloudScorerRos::connectCallback()
{
  std::lock_guard<std::mutex> lock(connect_mutex_);
  const bool wanted = score_pub_.getNumSubscribers() + target_pub_.getNumSubscribers() +
                          person_pub_.getNumSubscribers() + clusters_pub_.getNumSubscribers() >
                      0;
  if (wanted && !cloud_sub_)
    cloud_sub_ = nh_.subscribe<sensor_msgs::PointCloud2>("points", static_cast<uint32_t>(queue_size_),
                                                         &CloudScorerRos::cloudCallback, this);
  else if (!wanted && cloud_sub_)
    cloud_sub_.shutdown();
}

sensor_msgs::PointCloud2ConstPtr CloudScorerRos::lastCloud() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return last_cloud_;
}

bool CloudScorerRos::toBase(const std_msgs::Header& header, std::optional<Eigen::Isometry3f>& to_base)
{
  if (base_frame_.empty())
    return true;  // no transform: the cloud's own frame, up from its ground plane
  if (header.frame_id == base_frame_)
  {
    to_base = Eigen::Isometry3f::Identity();
    return true;
  }
  try
  {
    const auto t =
        tf_buffer_->lookupTransform(base_frame_, header.frame_id, header.stamp, ros::Duration(transform_timeout_));
    to_base = tf2::transformToEigen(t).cast<float>();
    return true;
  }
  catch (const tf2::TransformException& e)
  {
    ++tf_failures_;
    ROS_WARN_THROTTLE(5.0, "%s: skipped a cloud: no transform %s -> %s (%s)", name_.c_str(), header.frame_id.c_str(),
                      base_frame_.c_str(), e.what());
    return false;
  }
}

void CloudScorerRos::cloudCallback(const sensor_msgs::PointCloud2ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  last_cloud_ = msg;
  std::vector<Eigen::Vector3f> points;
  std::optional<Eigen::Isometry3f> to_base;
  CloudScore r;
  try
  {
    points = cloudToPoints(*msg);
    if (!toBase(msg->header, to_base))
      return;
    if (up_axis_ == "auto" && !to_base)
    {
      // REP 103: optical frames look along z with y down (by name, or by what the sensor sees)
      const std::string up = inferUpAxis(msg->header.frame_id, points);
      if (parameters_.up_axis != up)
      {
        parameters_.up_axis = up;
        scorer_ = std::make_unique<CloudScorer>(parameters_);
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    r = scorer_->process(points, to_base);
    last_processing_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  catch (const std::exception& e)
  {
    ++bad_clouds_;
    last_bad_cloud_ = e.what();
    ROS_WARN_THROTTLE(5.0, "%s: skipped a cloud: %s", name_.c_str(), e.what());
    return;
  }
  ++clouds_;
  no_ground_ += r.ground_found ? 0 : 1;
  detected_ += r.detected ? 1 : 0;
  publish(*msg, r, to_base);
}

void CloudScorerRos::publish(const sensor_msgs::PointCloud2& msg, const CloudScore& r,
                             const std::optional<Eigen::Isometry3f>& to_base)
{
  // positions are published in ~base_frame when there is one, else in the cloud's frame
  const Eigen::Isometry3f out_tf = to_base ? *to_base : Eigen::Isometry3f::Identity();
  std_msgs::Header header = msg.header;
  if (to_base)
    header.frame_id = base_frame_;
  ModalityScore::Ptr score(new ModalityScore);
  score->header = header;
  score->modality = modality_;
  score->detected = r.detected;
  score->score = r.detected ? r.score : 0.0f;
  score->track_id = r.track_id;
  if (r.detected)
  {
    const Eigen::Vector3f p = out_tf * r.position;
    score->has_position = true;
    score->position.x = p.x();
    score->position.y = p.y();
    score->position.z = p.z();
    geometry_msgs::PointStamped::Ptr target(new geometry_msgs::PointStamped);
    target->header = header;
    target->point = score->position;
    target_pub_.publish(target);
  }
  score_pub_.publish(score);
  if (person_pub_.getNumSubscribers() > 0)
  {
    static const std::vector<Eigen::Vector3f> none;
    const auto& person = r.detected ? r.clusters[static_cast<std::size_t>(r.tracked)].cloud : none;
    person_pub_.publish(sensor_msgs::PointCloud2::Ptr(new sensor_msgs::PointCloud2(pointsToCloud(msg.header, person))));
  }
  if (clusters_pub_.getNumSubscribers() > 0)
  {
    std::vector<Eigen::Vector3f> points;
    std::vector<float> scores;  // colour by score in rviz (Intensity)
    for (const auto& c : r.clusters)
    {
      points.insert(points.end(), c.cloud.begin(), c.cloud.end());
      scores.insert(scores.end(), c.cloud.size(), c.score);
    }
    clusters_pub_.publish(
        sensor_msgs::PointCloud2::Ptr(new sensor_msgs::PointCloud2(pointsToCloud(msg.header, points, &scores))));
  }
}

void CloudScorerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  std::lock_guard<std::mutex> lock(mutex_);
  status.add("clouds", static_cast<unsigned>(clouds_));
  status.add("detected clouds", static_cast<unsigned>(detected_));
  status.add("bad clouds", static_cast<unsigned>(bad_clouds_));
  status.add("last bad cloud", last_bad_cloud_);
  status.add("transform failures", static_cast<unsigned>(tf_failures_));
  status.add("clouds without ground", static_cast<unsigned>(no_ground_));
  status.addf("processing (ms)", "%.1f", last_processing_ms_);
  if ((bad_clouds_ > 0 || tf_failures_ > 0) && clouds_ == 0)
    status.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "no usable cloud: " + last_bad_cloud_);
  else if (bad_clouds_ > 0 || tf_failures_ > 0)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "some clouds were skipped");
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "scoring");
}

}  // namespace reliability_fusion
