// cloud_scorer_node: the same CloudScorerRos class as CloudScorerNodelet, as a plain node.
#include "reliability_fusion/ros/cloud_scorer_ros.h"
#include "reliability_fusion/ros/wrapper_nodelet.h"

int main(int argc, char** argv)
{
  return reliability_fusion::runNode<reliability_fusion::CloudScorerRos>(argc, argv, "cloud_scorer");
}
