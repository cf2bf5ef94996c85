// The nodelet and the plain node of a ROS wrapper class W (FusionRos, CameraScorerRos,
// CloudScorerRos): W(nh, pnh, name), W::initialize() throwing std::invalid_argument on a bad
// parameter. Node and nodelet run the same class (node/nodelet parity).
#pragma once

#include <memory>

#include <nodelet/nodelet.h>
#include <ros/ros.h>

namespace reliability_fusion
{

template <class W>
class WrapperNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    wrapper_.reset(new W(getNodeHandle(), getPrivateNodeHandle(), getName()));
    try
    {
      wrapper_->initialize();
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("%s: refusing to start: %s", getName().c_str(), e.what());
      wrapper_.reset();
      throw;  // the manager's load fails; the nodelet is unloaded
    }
  }

  std::unique_ptr<W> wrapper_;
};

/// main() of the plain node: exit status 1 with the message when a parameter is bad.
template <class W>
int runNode(int argc, char** argv, const char* default_name)
{
  ros::init(argc, argv, default_name);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  W wrapper(nh, pnh, ros::this_node::getName());
  try
  {
    wrapper.initialize();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("%s: refusing to start: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
  ros::spin();
  return 0;
}

}  // namespace reliability_fusion
