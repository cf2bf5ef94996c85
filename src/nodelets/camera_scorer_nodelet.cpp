// reliability_fusion/CameraScorerNodelet: The camera scorer in a nodelet manager (zero-copy inputs).
#include <pluginlib/class_list_macros.hpp>

#include "reliability_fusion/ros/camera_scorer_ros.h"
#include "reliability_fusion/ros/wrapper_nodelet.h"

namespace reliability_fusion
{
class CameraScorerNodelet : public WrapperNodelet<CameraScorerRos>
{
};
}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::CameraScorerNodelet, nodelet::Nodelet)
