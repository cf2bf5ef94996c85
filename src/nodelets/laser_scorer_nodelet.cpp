// reliability_fusion/LaserScorerNodelet: the 2-D laser (LaserScan) leg scorer in a nodelet manager.
#include <pluginlib/class_list_macros.hpp>

#include "reliability_fusion/ros/laser_scorer_ros.h"
#include "reliability_fusion/ros/wrapper_nodelet.h"

namespace reliability_fusion
{
class LaserScorerNodelet : public WrapperNodelet<LaserScorerRos>
{
};
}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::LaserScorerNodelet, nodelet::Nodelet)
