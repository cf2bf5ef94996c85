// ScoreSimulator: the thesis' simulated modality (docs/method.md section 7) as a ModalityScore stream:
// four phases of ~phase_length frames with scores clamp(mu + sigma z, 0, 1), mu and sigma from the
// pattern's levels for the four letters of ~means and ~stds, z from the simulated modality's seeded
// generator (simulation/simulated_modality.h, identical on every machine); the four phases repeat.
#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/ros/parameters.h"
#include "reliability_fusion/simulation/simulated_modality.h"

namespace reliability_fusion
{

class ScoreSimulatorNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try
    {
      readParameter(pnh, "modality", modality_, "a non-empty name");
      readParameter(pnh, "pattern", condition_.pattern, "1 or 2");
      readParameter(pnh, "means", condition_.means, "four letters of l, m, h");
      readParameter(pnh, "stds", condition_.stds, "four letters of l, m, h");
      readParameter(pnh, "phase_length", phase_length_, ">= 1");
      int seed = 1;
      readParameter(pnh, "seed", seed, ">= 0");
      double rate = 15.0;
      readParameter(pnh, "rate", rate, "in (0, 1000] Hz");
      readParameter(pnh, "frame_id", frame_id_, "a frame id");
      XmlRpc::XmlRpcValue position;
      if (pnh.getParam("position", position))
      {
        if (position.getType() != XmlRpc::XmlRpcValue::TypeArray || position.size() != 3)
          throw std::invalid_argument(parameterError("~position", describe(position), "[x, y, z]"));
        for (int i = 0; i < 3; ++i)
        {
          if (position[i].getType() != XmlRpc::XmlRpcValue::TypeDouble &&
              position[i].getType() != XmlRpc::XmlRpcValue::TypeInt)
            throw std::invalid_argument(parameterError("~position", describe(position), "[x, y, z] numbers"));
          position_.resize(3);
          position_[i] = position[i].getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<int>(position[i])
                                                                                : static_cast<double>(position[i]);
        }
      }
      if (modality_.empty())
        throw std::invalid_argument(parameterError("~modality", "''", "a non-empty name"));
      try
      {
        validateCondition(condition_);
      }
      catch (const std::invalid_argument& e)
      {
        throw std::invalid_argument(parameterError("~pattern/~means/~stds", condition_.label(),
                                                   "pattern 1 or 2 and four letters of l, m, h each"));
      }
      if (phase_length_ < 1)
        throw std::invalid_argument(parameterError("~phase_length", std::to_string(phase_length_), "an integer >= 1"));
      if (!(rate > 0.0 && rate <= 1000.0))
        throw std::invalid_argument(parameterError("~rate", rate, "in (0, 1000] Hz"));
      if (seed < 0)
        throw std::invalid_argument(parameterError("~seed", std::to_string(seed), "an integer >= 0"));
      random_ = std::make_unique<SeededRandom>(simulatedSeed(static_cast<std::uint64_t>(seed)));
      pub_ = nh.advertise<ModalityScore>(modality_ + "/score", 10);
      timer_ = nh.createTimer(ros::Duration(1.0 / rate), [this](const ros::TimerEvent&) { tick(); });
    }
    catch (const std::exception& e)
    {
      NODELET_FATAL("%s: refusing to start: %s", getName().c_str(), e.what());
      throw;
    }
  }

  void tick()
  {
    const std::size_t phase = static_cast<std::size_t>((frame_ / phase_length_) % 4);
    const double z = random_->normal();
    const double score = std::clamp(phaseMean(condition_, phase) + phaseStd(condition_, phase) * z, 0.0, 1.0);
    ModalityScore::Ptr m(new ModalityScore);
    m->header.stamp = ros::Time::now();
    m->header.frame_id = frame_id_;
    m->modality = modality_;
    m->detected = true;
    m->score = static_cast<float>(score);
    m->track_id = 1;
    if (position_.size() == 3)
    {
      m->has_position = true;
      m->position.x = position_[0];
      m->position.y = position_[1];
      m->position.z = position_[2];
    }
    pub_.publish(m);
    ++frame_;
  }

  std::string modality_ = "sim", frame_id_ = "base_link";
  Condition condition_{ 1, "llhh", "hhll" };
  int phase_length_ = 140;
  std::vector<double> position_;
  std::unique_ptr<SeededRandom> random_;
  ros::Publisher pub_;
  ros::Timer timer_;
  long frame_ = 0;
};

}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::ScoreSimulatorNodelet, nodelet::Nodelet)
