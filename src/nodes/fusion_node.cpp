// fusion_node: the same FusionRos class as FusionNodelet, as a plain node.
#include <ros/ros.h>

#include "reliability_fusion/fusion_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "fusion");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  reliability_fusion::FusionRos fusion(nh, pnh, ros::this_node::getName());
  try
  {
    fusion.initialize();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("%s: refusing to start: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
