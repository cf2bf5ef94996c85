// reliability_fusion/ReliabilityMarkersNodelet: FusedScore in, visualization_msgs/MarkerArray out
// (toMarkers in ros/markers.h). A separate nodelet, so that rviz tooling can be added to, or left
// out of, a robot's manager without touching the fusion.
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include "reliability_fusion/FusedScore.h"
#include "reliability_fusion/fusion/fusion_parameters.h"
#include "reliability_fusion/ros/markers.h"
#include "reliability_fusion/ros/parameters.h"

namespace reliability_fusion
{

class ReliabilityMarkersNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try
    {
      // a named array, not a braced list of make_pair temporaries (g++ 13+: -Wdangling-reference)
      const std::pair<const char*, double*> numbers[] = {
        { "timeout", &style_.timeout }, { "lifetime", &style_.lifetime }, { "body_height", &style_.body_height },
        { "body_radius", &style_.body_radius }, { "head_radius", &style_.head_radius },
        { "modality_radius", &style_.modality_radius }, { "reliable_std", &style_.map.reliable_std },
        { "robot_reliable_std", &style_.map.robot_reliable_std } };
      for (const auto& p : numbers)
      {
        readParameter(pnh, p.first, *p.second, "a number > 0");
        if (!(*p.second > 0.0) || !std::isfinite(*p.second))
          throw std::invalid_argument(parameterError(std::string("~") + p.first, *p.second, "finite and > 0"));
      }
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("%s: refusing to start: %s", getName().c_str(), e.what());
      throw;
    }
    pub_ = getNodeHandle().advertise<visualization_msgs::MarkerArray>("markers", 10);
    sub_ = getNodeHandle().subscribe<FusedScore>("fused", 10, [this](const FusedScore::ConstPtr& m) { callback(*m); });
  }

  void callback(const FusedScore& f)
  {
    if (f.has_position)
      last_position_stamp_ = f.header.stamp;
    // no position for longer than the timeout: the person is gone (a step without a new score in
    // between two sensor frames keeps the markers, which fade and expire by their lifetime)
    const bool gone = !f.has_position && (last_position_stamp_.isZero() ||
                                           f.header.stamp.toSec() - last_position_stamp_.toSec() > style_.timeout);
    pub_.publish(visualization_msgs::MarkerArray::Ptr(new visualization_msgs::MarkerArray(toMarkers(f, style_, gone))));
  }

  MarkerStyle style_;
  ros::Time last_position_stamp_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
};

}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::ReliabilityMarkersNodelet, nodelet::Nodelet)
