// reliability_fusion/CloudScorerNodelet: The point-cloud scorer in a nodelet manager (zero-copy inputs).
#include <pluginlib/class_list_macros.hpp>

#include "reliability_fusion/ros/cloud_scorer_ros.h"
#include "reliability_fusion/ros/wrapper_nodelet.h"

namespace reliability_fusion
{
class CloudScorerNodelet : public WrapperNodelet<CloudScorerRos>
{
};
}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::CloudScorerNodelet, nodelet::Nodelet)
