// cloud_scorer_node: the same CloudScorerRos class as CloudScorerNodelet, as a plain node.
#include <ros/ros.h>

#include "reliability_fusion/cloud_scorer_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "cloud_scorer");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  reliability_fusion::CloudScorerRos scorer(nh, pnh, ros::this_node::getName());
  try
  {
    scorer.initialize();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("%s: refusing to start: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
