// laser_scorer_node: the same LaserScorerRos class as LaserScorerNodelet, as a plain node.
#include "reliability_fusion/ros/laser_scorer_ros.h"
#include "reliability_fusion/ros/wrapper_nodelet.h"

int main(int argc, char** argv)
{
  return reliability_fusion::runNode<reliability_fusion::LaserScorerRos>(argc, argv, "laser_scorer");
}
