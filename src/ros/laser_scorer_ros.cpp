#include "reliability_fusion/ros/laser_scorer_ros.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <geometry_msgs/PointStamped.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <visualization_msgs/MarkerArray.h>

#include "reliability_fusion/common/parameter_error.h"
#include "reliability_fusion/ros/parameters.h"

namespace reliability_fusion
{

PlanarScan planarScanFromMessage(const sensor_msgs::LaserScan& msg)
{
  PlanarScan s;
  s.stamp = msg.header.stamp.toSec();
  s.angle_min = msg.angle_min;
  s.angle_max = msg.angle_max;
  s.angle_increment = msg.angle_increment;
  s.range_min = msg.range_min;
  s.range_max = msg.range_max;
  s.ranges = msg.ranges;
  s.intensities = msg.intensities;
  return s;
}

namespace
{
void readWeights(const ros::NodeHandle& pnh, const std::string& name, std::vector<float>& out)
{
  std::vector<double> w;
  if (!pnh.hasParam(name))
    return;
  if (!pnh.getParam(name, w))
  {
    XmlRpc::XmlRpcValue v;
    pnh.getParam(name, v);
    throw std::invalid_argument(parameterError("~" + name, v.toXml(), "a list of numbers"));
  }
  out.assign(w.begin(), w.end());
}
}  // namespace

LaserScorerParameters readLaserScorerParameters(const ros::NodeHandle& pnh)
{
  LaserScorerParameters p;
  SegmentationParameters& s = p.segmentation;
  readParameter(pnh, "min_range", s.min_range, "a number");
  readParameter(pnh, "max_range", s.max_range, "a number");
  readParameter(pnh, "jump_distance", s.jump_distance, "a number");
  readParameter(pnh, "jump_beams", s.jump_beams, "a number");
  readParameter(pnh, "max_gap_beams", s.max_gap_beams, "an integer");
  readParameter(pnh, "min_points", s.min_points, "an integer");
  readParameter(pnh, "leg_min", p.pairing.leg_min, "a number");
  readParameter(pnh, "max_pair_distance", p.pairing.max_pair_distance, "a number");
  readParameter(pnh, "score_floor", p.pairing.score_floor, "a number");
  readParameter(pnh, "pairing", p.pairing.method, "'grid' or 'all_pairs'");
  PersonTrackerParameters& t = p.tracker;
  readParameter(pnh, "track_score", t.track_score, "a number");
  readParameter(pnh, "match_score", t.match_score, "a number");
  readParameter(pnh, "gate", t.gate, "a number");
  readParameter(pnh, "gate_growth", t.gate_growth, "a number");
  readParameter(pnh, "lost_time", t.lost_time, "a number");
  readParameter(pnh, "confirm_scans", t.confirm_scans, "an integer");
  readParameter(pnh, "max_tracks", t.max_tracks, "an integer");
  readParameter(pnh, "max_speed", t.max_speed, "a number");
  readParameter(pnh, "velocity_smoothing", t.velocity_smoothing, "a number");
  readParameter(pnh, "shape_smoothing", t.shape_smoothing, "a number");
  readParameter(pnh, "motion_window", t.motion_window, "a number");
  readParameter(pnh, "motion_lag", t.motion_lag, "a number");
  readParameter(pnh, "motion_discount", t.motion_discount, "a number");
  readParameter(pnh, "background_time", t.background.time_constant, "a number");
  readParameter(pnh, "background_cell", t.background.cell, "a number");
  readParameter(pnh, "background_level", t.background_level, "a number");
  readParameter(pnh, "person_score", t.person_score, "a number");
  readParameter(pnh, "person_moved", t.person_moved, "a number");
  readParameter(pnh, "still_score", t.still_score, "a number");
  readParameter(pnh, "start_score", t.start_score, "a number");
  readParameter(pnh, "switch_scans", t.switch_scans, "an integer");
  readParameter(pnh, "switch_margin", t.switch_margin, "a number");
  readParameter(pnh, "switch_ratio", t.switch_ratio, "a number");
  readParameter(pnh, "fov_min_deg", t.fov_min_deg, "a number");
  readParameter(pnh, "fov_max_deg", t.fov_max_deg, "a number");
  readParameter(pnh, "fov_range", t.fov_range, "a number");
  readParameter(pnh, "ego_motion", p.ego_motion, "true or false");
  readParameter(pnh, "hold_time", p.hold_time, "a number");
  ScanMatcherParameters& m = p.scan_matcher;
  readParameter(pnh, "icp_iterations", m.iterations, "an integer");
  readParameter(pnh, "icp_max_distance", m.max_distance, "a number");
  readParameter(pnh, "icp_min_distance", m.min_distance, "a number");
  readParameter(pnh, "icp_max_points", m.max_points, "an integer");
  readParameter(pnh, "icp_min_pairs", m.min_pairs, "an integer");
  readParameter(pnh, "icp_max_translation", m.max_translation, "a number");
  readParameter(pnh, "icp_max_rotation_deg", m.max_rotation_deg, "a number");
  int max_beams = static_cast<int>(p.max_beams);
  readParameter(pnh, "max_beams", max_beams, "an integer");
  if (max_beams < 1)
    throw std::invalid_argument(parameterError("~max_beams", std::to_string(max_beams), "an integer in [1, 1000000]"));
  p.max_beams = static_cast<std::size_t>(max_beams);
  std::string model_file;
  readParameter(pnh, "model_file", model_file, "a path to a leg model YAML file (empty: the calibrated default)");
  if (!model_file.empty())
  {
    try
    {
      p.model = readLegModel(model_file);
    }
    catch (const std::exception& e)
    {
      throw std::invalid_argument(parameterError("~model_file", "'" + model_file + "'", "a readable leg model: ") +
                                  e.what());
    }
  }
  readWeights(pnh, "leg_weights", p.model.leg_weights);
  readWeights(pnh, "pair_weights", p.model.pair_weights);
  readWeights(pnh, "single_weights", p.model.single_weights);
  readWeights(pnh, "track_weights", p.model.track_weights);
  try
  {
    p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string("~") + e.what());
  }
  return p;
}

LaserScorerRos::LaserScorerRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name)
  : common_(nh, pnh, name, { "scan", "scans" })
{
  common_.input.modality = "laser";
}

LaserScorerRos::~LaserScorerRos()
{
  common_.stop();  // no callback after this line
}

void LaserScorerRos::initialize()
{
  readScorerInputParameters(common_.pnh(), common_.input, true);
  parameters_ = readLaserScorerParameters(common_.pnh());
  scorer_ = std::make_unique<LaserScorer>(parameters_);
  common_.start("laser scorer", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { diagnose(s); });
  ros::NodeHandle nh = common_.nh();
  common_.setInput(
      [this] {
        return score_pub_.getNumSubscribers() + target_pub_.getNumSubscribers() + segments_pub_.getNumSubscribers() +
                   markers_pub_.getNumSubscribers() >
               0;
      },
      [this, nh]() mutable {
        scan_sub_ = nh.subscribe<sensor_msgs::LaserScan>("scan", static_cast<uint32_t>(common_.input.queue_size),
                                                         &LaserScorerRos::scanCallback, this);
      },
      [this] { scan_sub_.shutdown(); });
  auto lock = common_.lockInput();
  score_pub_ = common_.advertise<ModalityScore>("score", 10);
  target_pub_ = common_.advertise<geometry_msgs::PointStamped>("target", 10);
  segments_pub_ = common_.advertise<sensor_msgs::PointCloud2>("segments", 2);
  markers_pub_ = common_.advertise<visualization_msgs::MarkerArray>("markers", 2);
  ROS_INFO("%s: laser scorer on %s -> %s (base frame '%s')", common_.name().c_str(), nh.resolveName("scan").c_str(),
           score_pub_.getTopic().c_str(), common_.input.base_frame.c_str());
}

void LaserScorerRos::scanCallback(const sensor_msgs::LaserScanConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const PlanarScan scan = planarScanFromMessage(*msg);
  const std::string error = checkScan(scan, parameters_.max_beams);
  if (!error.empty())
  {
    common_.skip(error, "a malformed scan");
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  LaserScore r;
  try
  {
    r = scorer_->process(scan);
  }
  catch (const std::exception& e)
  {
    common_.skip(e.what());
    return;
  }
  last_processing_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ++scans_;
  detected_ += r.detected ? 1 : 0;
  switches_ += r.switched ? 1 : 0;
  time_jumps_ += r.time_jump ? 1 : 0;
  last_segments_ = r.segments.size();
  last_people_ = 0;
  for (const auto& c : r.people)
    last_people_ += c.selected ? 1 : 0;
  if (r.time_jump)
    common_.warn("time", "the scan stamps went backwards: the track was reset");

  ModalityScore::Ptr score(new ModalityScore);
  score->header = msg->header;
  score->modality = common_.input.modality;
  score->detected = r.detected;
  score->score = r.detected ? r.score : 0.0f;
  score->track_id = r.track_id;
  // looked up for every scan, so that the diagnostics show a missing transform before anyone is seen
  const std::optional<Eigen::Isometry3d> to_base =
      common_.toBase(msg->header, "scores are published without a position");
  if (r.detected)
  {
    // the target goes out in the scan's frame when ~base_frame cannot be reached (the camera
    // may still know that frame)
    const Eigen::Vector3d p = to_base ? Eigen::Vector3d(*to_base * r.position.cast<double>()) : r.position.cast<double>();
    geometry_msgs::PointStamped::Ptr target(new geometry_msgs::PointStamped);
    target->header = msg->header;
    if (to_base && !common_.input.base_frame.empty())
      target->header.frame_id = common_.input.base_frame;
    target->point.x = p.x();
    target->point.y = p.y();
    target->point.z = p.z();
    if (to_base)
    {
      score->header.frame_id = target->header.frame_id;
      score->has_position = true;
      score->position = target->point;
    }
    target_pub_.publish(target);
  }
  score_pub_.publish(score);
  publishDebug(msg->header, r);
}

void LaserScorerRos::publishDebug(const std_msgs::Header& header, const LaserScore& r)
{
  if (segments_pub_.getNumSubscribers() > 0)
  {
    // every segment's points, x y z and the segment's leg probability (rviz: colour by intensity)
    sensor_msgs::PointCloud2::Ptr cloud(new sensor_msgs::PointCloud2);
    cloud->header = header;
    sensor_msgs::PointCloud2Modifier modifier(*cloud);
    modifier.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                  "z", 1, sensor_msgs::PointField::FLOAT32, "intensity", 1,
                                  sensor_msgs::PointField::FLOAT32);
    std::size_t points = 0;
    for (const auto& segment : r.segments)
      points += segment.points.size();
    modifier.resize(points);
    sensor_msgs::PointCloud2Iterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z"), i(*cloud, "intensity");
    for (std::size_t k = 0; k < r.segments.size(); ++k)
      for (const auto& q : r.segments[k].points)
      {
        *x = q.x();
        *y = q.y();
        *z = 0.0f;
        *i = r.leg_probability[k];
        ++x, ++y, ++z, ++i;
      }
    segments_pub_.publish(cloud);
  }
  if (markers_pub_.getNumSubscribers() == 0)
    return;
  visualization_msgs::MarkerArray::Ptr markers(new visualization_msgs::MarkerArray);
  visualization_msgs::Marker clear;
  clear.header = header;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers->markers.push_back(clear);
  int id = 0;
  for (std::size_t i = 0; i < r.people.size(); ++i)
  {
    const PersonCandidate& c = r.people[i];
    if (!c.selected)
      continue;
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = "laser_people";
    m.id = id++;
    m.type = visualization_msgs::Marker::CYLINDER;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = c.position.x();
    m.pose.position.y = c.position.y();
    m.pose.orientation.w = 1.0;
    const bool tracked = static_cast<int>(i) == r.tracked;
    m.scale.x = m.scale.y = tracked ? 0.5 : 0.3;
    m.scale.z = tracked ? 0.4 : 0.1;
    m.color.r = 1.0f - c.score;
    m.color.g = c.score;
    m.color.b = tracked ? 1.0f : 0.0f;
    m.color.a = 0.7f;
    markers->markers.push_back(m);
  }
  markers_pub_.publish(markers);
}

void LaserScorerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  std::lock_guard<std::mutex> lock(mutex_);
  status.add("detected scans", static_cast<unsigned>(detected_));
  status.add("time jumps", static_cast<unsigned>(time_jumps_));
  status.add("track switches", static_cast<unsigned>(switches_));
  status.add("segments (last scan)", static_cast<unsigned>(last_segments_));
  status.add("people (last scan)", static_cast<unsigned>(last_people_));
  status.addf("processing (ms)", "%.2f", last_processing_ms_);
  common_.summarize(status, scans_);
}

}  // namespace reliability_fusion
