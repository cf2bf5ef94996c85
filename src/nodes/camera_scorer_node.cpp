// camera_scorer_node: the same CameraScorerRos class as CameraScorerNodelet, as a plain node.
#include "reliability_fusion/ros/camera_scorer_ros.h"
#include "reliability_fusion/ros/wrapper_nodelet.h"

int main(int argc, char** argv)
{
  return reliability_fusion::runNode<reliability_fusion::CameraScorerRos>(argc, argv, "camera_scorer");
}
