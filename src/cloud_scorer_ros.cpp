#include "reliability_fusion/cloud_scorer_ros.h"

#include <chrono>
#include <cstring>
#include <stdexcept>

#include <geometry_msgs/PointStamped.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>

#include "reliability_fusion/fusion_parameters.h"

namespace reliability_fusion
{

std::vector<Eigen::Vector3f> cloudToPoints(const sensor_msgs::PointCloud2& c)
{
  if (c.width == 0 || c.height == 0)
    throw std::invalid_argument("empty cloud (" + std::to_string(c.width) + "x" + std::to_string(c.height) + ")");
  int offset[3] = { -1, -1, -1 };
  int type[3] = { 0, 0, 0 };
  const char* names[3] = { "x", "y", "z" };
  for (const auto& f : c.fields)
    for (int k = 0; k < 3; ++k)
      if (f.name == names[k])
      {
        offset[k] = static_cast<int>(f.offset);
        type[k] = f.datatype;
      }
  for (int k = 0; k < 3; ++k)
  {
    if (offset[k] < 0)
      throw std::invalid_argument(std::string("cloud without a '") + names[k] + "' field");
    if (type[k] != sensor_msgs::PointField::FLOAT32 && type[k] != sensor_msgs::PointField::FLOAT64)
      throw std::invalid_argument(std::string("cloud field '") + names[k] + "' is not FLOAT32 or FLOAT64");
    const int size = type[k] == sensor_msgs::PointField::FLOAT32 ? 4 : 8;
    if (static_cast<std::uint32_t>(offset[k] + size) > c.point_step)
      throw std::invalid_argument(std::string("cloud field '") + names[k] + "' lies outside point_step " +
                                  std::to_string(c.point_step));
  }
  const std::uint64_t row = static_cast<std::uint64_t>(c.width) * c.point_step;
  if (c.row_step < row || static_cast<std::uint64_t>(c.row_step) * c.height != c.data.size())
    throw std::invalid_argument("malformed cloud: " + std::to_string(c.data.size()) + " bytes of data for " +
                                std::to_string(c.width) + "x" + std::to_string(c.height) + " points of " +
                                std::to_string(c.point_step) + " bytes, row_step " + std::to_string(c.row_step));
  if (c.is_bigendian)
    throw std::invalid_argument("big-endian clouds are not supported");
  std::vector<Eigen::Vector3f> out;
  out.reserve(static_cast<std::size_t>(c.width) * c.height);
  for (std::uint32_t r = 0; r < c.height; ++r)
  {
    const std::uint8_t* base = c.data.data() + static_cast<std::size_t>(r) * c.row_step;
    for (std::uint32_t i = 0; i < c.width; ++i)
    {
      const std::uint8_t* p = base + static_cast<std::size_t>(i) * c.point_step;
      Eigen::Vector3f v;
      for (int k = 0; k < 3; ++k)
      {
        if (type[k] == sensor_msgs::PointField::FLOAT32)
        {
          float f;
          std::memcpy(&f, p + offset[k], 4);
          v[k] = f;
        }
        else
        {
          double d;
          std::memcpy(&d, p + offset[k], 8);
          v[k] = static_cast<float>(d);
        }
      }
      out.push_back(v);
    }
  }
  return out;
}

namespace
{
template <typename T>
void read(const ros::NodeHandle& pnh, const std::string& name, T& value, const std::string& range)
{
  if (pnh.hasParam(name) && !pnh.getParam(name, value))
  {
    XmlRpc::XmlRpcValue v;
    pnh.getParam(name, v);
    throw std::invalid_argument(parameterError("~" + name, v.toXml(), range));
  }
}
void readFloat(const ros::NodeHandle& pnh, const std::string& name, float& value, const std::string& range)
{
  double d = value;
  read(pnh, name, d, range);
  value = static_cast<float>(d);
}

sensor_msgs::PointCloud2 makeCloud(const std_msgs::Header& header, std::size_t n, bool intensity)
{
  sensor_msgs::PointCloud2 c;
  c.header = header;
  sensor_msgs::PointCloud2Modifier m(c);
  if (intensity)
    m.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z",
                           1, sensor_msgs::PointField::FLOAT32, "intensity", 1, sensor_msgs::PointField::FLOAT32);
  else
    m.setPointCloud2FieldsByString(1, "xyz");
  m.resize(n);
  return c;
}
}  // namespace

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
  read(pnh_, "modality", modality_, "a non-empty string");
  read(pnh_, "base_frame", base_frame_, "a frame id (empty: no transform)");
  read(pnh_, "up_axis", up_axis_, "'auto', 'z' or '-y'");
  if (up_axis_ != "auto" && up_axis_ != "z" && up_axis_ != "-y")
    throw std::invalid_argument(parameterError("~up_axis", "'" + up_axis_ + "'", "'auto', 'z' or '-y'"));
  read(pnh_, "transform_timeout", transform_timeout_, "a number in [0, 1] s");
  if (!(transform_timeout_ >= 0.0 && transform_timeout_ <= 1.0))
    throw std::invalid_argument(parameterError("~transform_timeout", transform_timeout_, "in [0, 1] s"));
  read(pnh_, "queue_size", queue_size_, "an integer in [1, 1000]");
  if (queue_size_ < 1 || queue_size_ > 1000)
    throw std::invalid_argument(parameterError("~queue_size", std::to_string(queue_size_), "an integer in [1, 1000]"));
  readFloat(pnh_, "min_range", p.min_range, "a number");
  readFloat(pnh_, "max_range", p.max_range, "a number");
  readFloat(pnh_, "max_height", p.max_height, "a number");
  readFloat(pnh_, "voxel_size", p.voxel_size, "a number");
  read(pnh_, "ground_method", p.ground_method, "'ransac' or 'height_band'");
  readFloat(pnh_, "ground_band", p.ground_band, "a number");
  readFloat(pnh_, "ground_z", p.ground_z, "a number");
  read(pnh_, "clustering", p.clustering, "'grid' or 'euclidean'");
  readFloat(pnh_, "cluster_tolerance", p.cluster_tolerance, "a number");
  read(pnh_, "min_cluster_points", p.min_cluster_points, "an integer");
  readFloat(pnh_, "fov_min_deg", p.fov_min_deg, "a number");
  readFloat(pnh_, "fov_max_deg", p.fov_max_deg, "a number");
  readFloat(pnh_, "start_score", p.start_score, "a number");
  readFloat(pnh_, "gate", p.gate, "a number");
  read(pnh_, "lost_clouds", p.lost_clouds, "an integer");
  readFloat(pnh_, "density_reference", p.density_reference, "a number");
  // person-likeness features and weights (see README: the point-cloud scorer)
  readFloat(pnh_, "top_min", p.top_min, "a number");
  readFloat(pnh_, "top_max", p.top_max, "a number");
  readFloat(pnh_, "bottom_max", p.bottom_max, "a number");
  readFloat(pnh_, "width_min", p.width_min, "a number");
  readFloat(pnh_, "width_max", p.width_max, "a number");
  readFloat(pnh_, "extent_max", p.extent_max, "a number");
  readFloat(pnh_, "head_ratio_max", p.head_ratio_max, "a number");
  readFloat(pnh_, "support_points", p.support_points, "a number");
  readFloat(pnh_, "soft", p.soft, "a number");
  readFloat(pnh_, "split_extent", p.split_extent, "a number");
  readFloat(pnh_, "ground_tolerance", p.ground_tolerance, "a number");
  readFloat(pnh_, "ground_max_tilt_deg", p.ground_max_tilt_deg, "a number");
  readFloat(pnh_, "ground_fallback_percentile", p.ground_fallback_percentile, "a number");
  read(pnh_, "ground_sample", p.ground_sample, "an integer");
  readFloat(pnh_, "match_score", p.match_score, "a number");
  readFloat(pnh_, "weight_top", p.weight_top, "a number");
  readFloat(pnh_, "weight_bottom", p.weight_bottom, "a number");
  readFloat(pnh_, "weight_width", p.weight_width, "a number");
  readFloat(pnh_, "weight_extent", p.weight_extent, "a number");
  readFloat(pnh_, "weight_density", p.weight_density, "a number");
  readFloat(pnh_, "weight_coverage", p.weight_coverage, "a number");
  readFloat(pnh_, "weight_head", p.weight_head, "a number");
  readFloat(pnh_, "weight_support", p.weight_support, "a number");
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

void CloudScorerRos::cloudCallback(const sensor_msgs::PointCloud2ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  last_cloud_ = msg;
  std::vector<Eigen::Vector3f> points;
  try
  {
    points = cloudToPoints(*msg);
  }
  catch (const std::exception& e)
  {
    ++bad_clouds_;
    last_bad_cloud_ = e.what();
    ROS_WARN_THROTTLE(5.0, "%s: skipped a cloud: %s", name_.c_str(), e.what());
    return;
  }
  std::optional<Eigen::Isometry3f> to_base;
  if (!base_frame_.empty() && msg->header.frame_id != base_frame_)
  {
    try
    {
      const auto t = tf_buffer_->lookupTransform(base_frame_, msg->header.frame_id, msg->header.stamp,
                                                 ros::Duration(transform_timeout_));
      to_base = tf2::transformToEigen(t).cast<float>();
    }
    catch (const tf2::TransformException& e)
    {
      ++tf_failures_;
      ROS_WARN_THROTTLE(5.0, "%s: skipped a cloud: no transform %s -> %s (%s)", name_.c_str(),
                        msg->header.frame_id.c_str(), base_frame_.c_str(), e.what());
      return;
    }
  }
  else if (!base_frame_.empty())
  {
    to_base = Eigen::Isometry3f::Identity();
  }
  if (up_axis_ == "auto" && !to_base)
  {
    // REP 103: optical frames look along z with y down
    const bool optical = msg->header.frame_id.find("optical") != std::string::npos;
    if ((parameters_.up_axis == "-y") != optical)
    {
      parameters_.up_axis = optical ? "-y" : "z";
      scorer_ = std::make_unique<CloudScorer>(parameters_);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  CloudScore r;
  try
  {
    r = scorer_->process(points, to_base);
  }
  catch (const std::exception& e)
  {
    ++bad_clouds_;
    last_bad_cloud_ = e.what();
    ROS_WARN_THROTTLE(5.0, "%s: skipped a cloud: %s", name_.c_str(), e.what());
    return;
  }
  last_processing_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++clouds_;
  no_ground_ += r.ground_found ? 0 : 1;
  detected_ += r.detected ? 1 : 0;

  // positions are published in ~base_frame when there is one, else in the cloud's frame
  const Eigen::Isometry3f out_tf = to_base ? *to_base : Eigen::Isometry3f::Identity();
  std_msgs::Header header = msg->header;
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
    const std::size_t n = r.detected ? r.clusters[static_cast<std::size_t>(r.tracked)].cloud.size() : 0;
    sensor_msgs::PointCloud2::Ptr out(new sensor_msgs::PointCloud2(makeCloud(msg->header, n, false)));
    if (n)
    {
      sensor_msgs::PointCloud2Iterator<float> x(*out, "x"), y(*out, "y"), z(*out, "z");
      for (const auto& q : r.clusters[static_cast<std::size_t>(r.tracked)].cloud)
      {
        *x = q.x();
        *y = q.y();
        *z = q.z();
        ++x, ++y, ++z;
      }
    }
    person_pub_.publish(out);
  }
  if (clusters_pub_.getNumSubscribers() > 0)
  {
    std::size_t n = 0;
    for (const auto& c : r.clusters)
      n += c.cloud.size();
    sensor_msgs::PointCloud2::Ptr out(new sensor_msgs::PointCloud2(makeCloud(msg->header, n, true)));
    if (n)
    {
      sensor_msgs::PointCloud2Iterator<float> x(*out, "x"), y(*out, "y"), z(*out, "z"), s(*out, "intensity");
      for (const auto& c : r.clusters)
        for (const auto& q : c.cloud)
        {
          *x = q.x();
          *y = q.y();
          *z = q.z();
          *s = c.score;  // colour by score in rviz (Intensity)
          ++x, ++y, ++z, ++s;
        }
    }
    clusters_pub_.publish(out);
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
