// reliability_fusion/FusionNodelet: the fusion in a nodelet manager (zero-copy inputs).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "reliability_fusion/fusion_ros.h"

namespace reliability_fusion
{

class FusionNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    fusion_.reset(new FusionRos(getNodeHandle(), getPrivateNodeHandle(), getName()));
    try
    {
      fusion_->initialize();
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("%s: refusing to start: %s", getName().c_str(), e.what());
      fusion_.reset();
      throw;  // the manager reports "Failed to initialize nodelet NAME: <message>" and unloads it
    }
  }

  std::unique_ptr<FusionRos> fusion_;
};

}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::FusionNodelet, nodelet::Nodelet)
