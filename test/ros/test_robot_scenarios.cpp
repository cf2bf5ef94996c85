// The robot-mode scenario suite (docs/method.md section 8) through fusion.launch with its defaults:
// nobody -> a person appears -> leaves -> both sensors die -> they return seeing nobody -> camera
// false alarms against a steady cloud -> a noisy camera beside a steady cloud. The test drives
// /clock in steps of the fusion's period and sends every score when the clock has passed its
// stamp plus a sensor latency, as real scorers would.
#include <gtest/gtest.h>

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include "reliability_fusion/FusedScore.h"
#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/simulation/scenario.h"

using reliability_fusion::FusedScore;
using reliability_fusion::ModalityScore;

namespace
{
constexpr double kLatency = 0.03;   // s from a sensor's stamp to its score reaching the fusion
const ros::Time kStart(1000.0);     // the scenario's t = 0 on the simulated clock

class Player
{
public:
  Player()
  {
    clock_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    scores_[0] = nh_.advertise<ModalityScore>("/camera/score", 1000);
    scores_[1] = nh_.advertise<ModalityScore>("/cloud/score", 1000);
    fused_ = nh_.subscribe<FusedScore>("/fused", 10000, [this](const FusedScore::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex_);
      received_.push_back(m);
      cv_.notify_all();
    });
  }

  bool connect()
  {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
    while (ros::WallTime::now() < deadline)
    {
      if (scores_[0].getNumSubscribers() > 0 && scores_[1].getNumSubscribers() > 0 && fused_.getNumPublishers() > 0 &&
          clock_.getNumSubscribers() > 0)
        return true;
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }

  void setClock(const ros::Time& t)
  {
    rosgraph_msgs::Clock c;
    c.clock = t;
    clock_.publish(c);
  }

  /// Waits for the FusedScore stamped `t`.
  bool waitFor(const ros::Time& t, double seconds)
  {
    std::unique_lock<std::mutex> l(mutex_);
    return cv_.wait_for(l, std::chrono::duration<double>(seconds), [&] {
      for (auto it = received_.rbegin(); it != received_.rend(); ++it)
        if ((*it)->header.stamp == t)
          return true;
      return false;
    });
  }

  void send(const reliability_fusion::ScenarioEvent& e, const std::vector<std::string>& names)
  {
    ModalityScore::Ptr m(new ModalityScore);
    m->header.stamp = kStart + ros::Duration(e.input.stamp);
    m->header.frame_id = "base_link";
    m->modality = names[e.modality];
    m->detected = e.input.detected;
    m->score = static_cast<float>(e.input.score);
    m->has_position = e.input.has_position;
    m->position.x = e.input.position.x();
    m->position.y = e.input.position.y();
    m->position.z = e.input.position.z();
    scores_[e.modality].publish(m);
  }

  std::vector<FusedScore::ConstPtr> received()
  {
    std::lock_guard<std::mutex> l(mutex_);
    return received_;
  }

private:
  ros::NodeHandle nh_;
  ros::Publisher clock_, scores_[2];
  ros::Subscriber fused_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<FusedScore::ConstPtr> received_;
};
}  // namespace

TEST(RobotScenarios, TheDefaultFusionMeetsTheRobotTargets)
{
  Player player;
  ASSERT_TRUE(player.connect()) << "fusion.launch did not come up";
  const reliability_fusion::Scenario s = reliability_fusion::makeRobotScenario();
  // The fusion's timer fires at the first clock value and every period after it (~rate 15 Hz).
  ros::Time clock = kStart;
  player.setClock(clock);
  ASSERT_TRUE(player.waitFor(clock, 20.0)) << "no FusedScore at the first clock tick";
  const ros::Duration period(1.0 / 15.0);
  std::size_t next = 0;
  std::size_t steps = 0;
  while ((clock - kStart).toSec() < s.duration)
  {
    clock += period;
    const double t = (clock - kStart).toSec();
    bool sent = false;
    for (; next < s.events.size() && s.events[next].input.stamp + kLatency <= t; ++next, sent = true)
      player.send(s.events[next], s.modalities);
    if (sent)
      ros::WallDuration(0.01).sleep();  // the scores travel before the clock ticks
    player.setClock(clock);
    ASSERT_TRUE(player.waitFor(clock, 10.0)) << "no FusedScore at t = " << t << " s";
    ++steps;
  }

  std::vector<reliability_fusion::ScenarioStep> judged;
  std::size_t sent_total = 0, scores_fused = 0;
  for (const auto& m : player.received())
  {
    EXPECT_EQ(m->mode, "robot");
    ASSERT_EQ(m->modalities.size(), 2u);
    const double t = (m->header.stamp - kStart).toSec();
    reliability_fusion::ScenarioStep step{ t, m->score, static_cast<reliability_fusion::Level>(m->level), {} };
    for (const auto& st : m->modalities)
    {
      step.weights.push_back(st.weight);
      scores_fused += st.new_scores;
    }
    const auto* phase = s.phaseAt(t);
    if (phase && phase->kind == reliability_fusion::SceneKind::Blind && t > phase->start + 0.6)
    {
      EXPECT_TRUE(m->blind) << "t = " << t;
    }
    judged.push_back(step);
  }
  for (const auto& e : s.events)
    sent_total += e.input.stamp + kLatency <= s.duration ? 1 : 0;
  const reliability_fusion::ScenarioVerdict v = reliability_fusion::judgeScenario(s, judged);
  std::printf("robot scenario suite through fusion.launch, %zu steps, %zu of %zu scores fused:\n%s", steps,
              scores_fused, sent_total, v.describe().c_str());
  EXPECT_TRUE(v.meetsTargets()) << v.describe();
  EXPECT_GE(scores_fused + 5, sent_total) << "scores were lost on the way";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_robot_scenarios");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
