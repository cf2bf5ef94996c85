// fusion_node: the same FusionRos class as FusionNodelet, as a plain node.
#include "reliability_fusion/ros/fusion_ros.h"
#include "reliability_fusion/ros/wrapper_nodelet.h"

int main(int argc, char** argv)
{
  return reliability_fusion::runNode<reliability_fusion::FusionRos>(argc, argv, "fusion");
}
