// ReliabilityMarkers: FusedScore in, visualization_msgs/MarkerArray out (the person coloured by
// reliability, a label, one marker per modality). A separate nodelet, so that rviz tooling can be
// added to, or left out of, a robot's manager without touching the fusion.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include "reliability_fusion/FusedScore.h"
#include "reliability_fusion/fusion_parameters.h"
#include "reliability_fusion/reliability_colour.h"

namespace reliability_fusion
{

class MarkersRos
{
public:
  MarkersRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name)
    : nh_(nh), pnh_(pnh), name_(name)
  {
  }

  void initialize()
  {
    pnh_.param("timeout", timeout_, timeout_);
    pnh_.param("lifetime", lifetime_, lifetime_);
    pnh_.param("body_height", body_height_, body_height_);
    pnh_.param("body_radius", body_radius_, body_radius_);
    pnh_.param("head_radius", head_radius_, head_radius_);
    pnh_.param("modality_radius", modality_radius_, modality_radius_);
    pnh_.param("reliable_std", map_.reliable_std, map_.reliable_std);
    auto positive = [](const char* n, double v) {
      if (!(v > 0.0) || !std::isfinite(v))
        throw std::invalid_argument(parameterError(std::string("~") + n, v, "finite and > 0"));
    };
    positive("timeout", timeout_);
    positive("lifetime", lifetime_);
    positive("body_height", body_height_);
    positive("body_radius", body_radius_);
    positive("head_radius", head_radius_);
    positive("modality_radius", modality_radius_);
    positive("reliable_std", map_.reliable_std);
    pub_ = nh_.advertise<visualization_msgs::MarkerArray>("markers", 10);
    sub_ = nh_.subscribe<FusedScore>("fused", 10, [this](const FusedScore::ConstPtr& m) { callback(m); });
  }

private:
  static void setColour(visualization_msgs::Marker& m, const std::array<float, 4>& c)
  {
    m.color.r = c[0];
    m.color.g = c[1];
    m.color.b = c[2];
    m.color.a = c[3];
  }

  visualization_msgs::Marker base(const FusedScore& f, const std::string& ns, int id) const
  {
    visualization_msgs::Marker m;
    m.header = f.header;
    m.ns = ns;
    m.id = id;
    m.pose.orientation.w = 1.0;
    m.lifetime = ros::Duration(lifetime_);
    return m;
  }

  void callback(const FusedScore::ConstPtr& msg)
  {
    const FusedScore& f = *msg;
    visualization_msgs::MarkerArray::Ptr out(new visualization_msgs::MarkerArray);
    // the age of the freshest data behind this step (-1: none)
    double age = -1.0;
    for (const auto& s : f.modalities)
      if (s.age >= 0.0 && (age < 0.0 || s.age < age))
        age = s.age;
    // A step that falls between two sensor frames has no modality present, but its data is fresh:
    // only data older than ~timeout (or none) makes the person red.
    const bool fresh = age >= 0.0 && age <= timeout_;
    const unsigned present = fresh ? std::max(1u, f.num_present) : 0u;
    const Reliability r = fusedReliability(f.score, f.variance, f.threshold, present, map_);
    const auto colour = colourOf(r, age, timeout_, map_);
    static const char* levels[] = { "CLEAR", "SLOW", "BRAKE" };
    if (f.has_position)
      last_position_stamp_ = f.header.stamp;
    const bool gone = !f.has_position && (last_position_stamp_.isZero() ||
                                           f.header.stamp.toSec() - last_position_stamp_.toSec() > timeout_);
    if (f.has_position)
    {
      auto body = base(f, "person", 0);
      body.type = visualization_msgs::Marker::CYLINDER;
      body.action = visualization_msgs::Marker::ADD;
      body.pose.position = f.position;
      body.scale.x = body.scale.y = 2 * body_radius_;
      body.scale.z = body_height_;
      setColour(body, colour);
      out->markers.push_back(body);
      auto head = base(f, "person", 1);
      head.type = visualization_msgs::Marker::SPHERE;
      head.action = visualization_msgs::Marker::ADD;
      head.pose.position = f.position;
      head.pose.position.z += body_height_ / 2 + head_radius_;
      head.scale.x = head.scale.y = head.scale.z = 2 * head_radius_;
      setColour(head, colour);
      out->markers.push_back(head);
      auto text = base(f, "person", 2);
      text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
      text.action = visualization_msgs::Marker::ADD;
      text.pose.position = head.pose.position;
      text.pose.position.z += 2 * head_radius_ + 0.15;
      text.scale.z = 0.18;
      setColour(text, { 1.0f, 1.0f, 1.0f, colour[3] });
      char buf[256];
      std::snprintf(buf, sizeof(buf), "I=%.2f %s", f.score, levels[std::min<unsigned>(f.level, 2)]);
      std::string label = buf;
      for (const auto& s : f.modalities)
      {
        std::snprintf(buf, sizeof(buf), " | %s %.2f", s.modality.c_str(), s.weight);
        label += buf;
      }
      std::snprintf(buf, sizeof(buf), " | prior %.2f", f.prior_weight);
      text.text = label + buf;
      out->markers.push_back(text);
    }
    else if (gone)
    {
      // no position for longer than ~timeout: the person is gone (a step without a new score in
      // between two sensor frames keeps the markers, which fade and expire by their lifetime)
      for (int id = 0; id < 3; ++id)
      {
        auto del = base(f, "person", id);
        del.action = visualization_msgs::Marker::DELETE;
        out->markers.push_back(del);
      }
    }
    for (std::size_t k = 0; k < f.modalities.size(); ++k)
    {
      const auto& s = f.modalities[k];
      auto m = base(f, "modalities", static_cast<int>(k));
      if (s.has_position)
      {
        m.type = visualization_msgs::Marker::SPHERE;
        m.action = visualization_msgs::Marker::ADD;
        m.pose.position = s.position;
        m.scale.x = m.scale.y = m.scale.z = 2 * modality_radius_;
        setColour(m, colourOf(modalityReliability(s.present, s.variance, map_), s.age, timeout_, map_));
      }
      else if (gone)
      {
        m.action = visualization_msgs::Marker::DELETE;
      }
      else
      {
        continue;
      }
      out->markers.push_back(m);
    }
    pub_.publish(out);
  }

  ros::NodeHandle nh_, pnh_;
  std::string name_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  ColourMap map_;
  ros::Time last_position_stamp_;
  double timeout_ = 0.5, lifetime_ = 0.5, body_height_ = 1.75, body_radius_ = 0.25, head_radius_ = 0.12,
         modality_radius_ = 0.15;
};

class ReliabilityMarkersNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    markers_.reset(new MarkersRos(getNodeHandle(), getPrivateNodeHandle(), getName()));
    try
    {
      markers_->initialize();
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("%s: refusing to start: %s", getName().c_str(), e.what());
      markers_.reset();
      throw;
    }
  }
  std::unique_ptr<MarkersRos> markers_;
};

}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::ReliabilityMarkersNodelet, nodelet::Nodelet)
