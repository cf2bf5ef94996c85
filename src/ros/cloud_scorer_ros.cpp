#include "reliability_fusion/ros/cloud_scorer_ros.h"

#include <chrono>
#include <stdexcept>

#include <geometry_msgs/PointStamped.h>

#include "reliability_fusion/cloud/ground.h"
#include "reliability_fusion/common/parameter_error.h"
#include "reliability_fusion/ros/conversions.h"
#include "reliability_fusion/ros/parameters.h"

namespace reliability_fusion
{


CloudScorerRos::CloudScorerRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name)
  : common_(nh, pnh, name, { "cloud", "clouds" })
{
  common_.input.modality = "cloud";
}

CloudScorerRos::~CloudScorerRos()
{
  common_.stop();  // no callback after this line
}

void CloudScorerRos::initialize()
{
  const ros::NodeHandle& pnh = common_.pnh();
  CloudScorerParameters& p = parameters_;
  readScorerInputParameters(pnh, common_.input, true);
  readParameter(pnh, "up_axis", up_axis_, "'auto', 'z' or '-y'");
  if (up_axis_ != "auto" && up_axis_ != "z" && up_axis_ != "-y")
    throw std::invalid_argument(parameterError("~up_axis", "'" + up_axis_ + "'", "'auto', 'z' or '-y'"));
  CloudParameterFields fields = cloudParameterFields(p);
  for (auto& [name, value] : fields.numbers)
    readParameter(pnh, name, *value, "a number");
  for (auto& [name, value] : fields.integers)
    readParameter(pnh, name, *value, "an integer");
  for (auto& [name, value] : fields.words)
    readParameter(pnh, name, *value, "a word (see docs/cloud.md)");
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
  if (p.ground_method == "height_band" && common_.input.base_frame.empty())
    throw std::invalid_argument(parameterError("~ground_method", "'height_band'", "'ransac' when ~base_frame is empty"));
  common_.start("cloud scorer", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
  ros::NodeHandle nh = common_.nh();
  common_.setInput(
      [this] {
        return score_pub_.getNumSubscribers() + target_pub_.getNumSubscribers() + person_pub_.getNumSubscribers() +
                   clusters_pub_.getNumSubscribers() >
               0;
      },
      [this, nh]() mutable {
        cloud_sub_ = nh.subscribe<sensor_msgs::PointCloud2>("points", static_cast<uint32_t>(common_.input.queue_size),
                                                            &CloudScorerRos::cloudCallback, this);
      },
      [this] { cloud_sub_.shutdown(); });
  auto lock = common_.lockInput();
  score_pub_ = common_.advertise<ModalityScore>("score", 10);
  target_pub_ = common_.advertise<geometry_msgs::PointStamped>("target", 10);
  person_pub_ = common_.advertise<sensor_msgs::PointCloud2>("person_cloud", 2);
  clusters_pub_ = common_.advertise<sensor_msgs::PointCloud2>("clusters", 2);
  ROS_INFO("%s: cloud scorer on %s -> %s (base frame '%s')", common_.name().c_str(), nh.resolveName("points").c_str(),
           score_pub_.getTopic().c_str(), common_.input.base_frame.c_str());
}

sensor_msgs::PointCloud2ConstPtr CloudScorerRos::lastCloud() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return last_cloud_;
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
    if (!common_.input.base_frame.empty())  // else: the cloud's own frame, up from its ground plane
    {
      const auto t = common_.toBase(msg->header, "skipped a cloud");
      if (!t)
        return;
      to_base = t->cast<float>();
    }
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
    common_.skip(e.what());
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
    header.frame_id = common_.input.base_frame;
  ModalityScore::Ptr score(new ModalityScore);
  score->header = header;
  score->modality = common_.input.modality;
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
  status.add("detected clouds", static_cast<unsigned>(detected_));
  status.add("clouds without ground", static_cast<unsigned>(no_ground_));
  status.addf("processing (ms)", "%.1f", last_processing_ms_);
  common_.summarize(status, clouds_);
}

}  // namespace reliability_fusion
