// reliability_fusion/FusionNodelet: Reliability-weighted fusion in a nodelet manager (zero-copy inputs).
#include <pluginlib/class_list_macros.hpp>

#include "reliability_fusion/ros/fusion_ros.h"
#include "reliability_fusion/ros/wrapper_nodelet.h"

namespace reliability_fusion
{
class FusionNodelet : public WrapperNodelet<FusionRos>
{
};
}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::FusionNodelet, nodelet::Nodelet)
