// reliability_fusion/CloudScorerNodelet: the point-cloud scorer in a nodelet manager (zero-copy clouds).
#include <memory>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "reliability_fusion/cloud_scorer_ros.h"

namespace reliability_fusion
{

class CloudScorerNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    scorer_.reset(new CloudScorerRos(getNodeHandle(), getPrivateNodeHandle(), getName()));
    try
    {
      scorer_->initialize();
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("%s: refusing to start: %s", getName().c_str(), e.what());
      scorer_.reset();
      throw;
    }
  }

  std::unique_ptr<CloudScorerRos> scorer_;
};

}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::CloudScorerNodelet, nodelet::Nodelet)
