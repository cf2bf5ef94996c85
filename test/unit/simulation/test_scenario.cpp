#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/simulation/scenario.h"

using namespace reliability_fusion;

TEST(Scenario, PhasesAndStreams)
{
  const Scenario s = makeRobotScenario();
  ASSERT_EQ(s.phases.size(), 7u);
  EXPECT_DOUBLE_EQ(s.duration, 45.0);
  EXPECT_EQ(s.phaseAt(4.99)->kind, SceneKind::Nobody);
  EXPECT_EQ(s.phaseAt(5.0)->kind, SceneKind::Person);
  EXPECT_EQ(s.phaseAt(99.0)->kind, SceneKind::NoisyAndSteady);
  EXPECT_EQ(s.phaseAt(-1.0), nullptr);
  std::size_t camera = 0, cloud = 0, in_blind = 0, person_detected = 0, person_frames = 0;
  double previous = -1.0;
  for (const auto& e : s.events)
  {
    ASSERT_GE(e.input.stamp, previous) << "events are sorted";
    previous = e.input.stamp;
    (e.modality == 0 ? camera : cloud) += 1;
    const SceneKind k = s.phaseAt(e.input.stamp)->kind;
    in_blind += k == SceneKind::Blind ? 1 : 0;
    if (k == SceneKind::Person)
    {
      ++person_frames;
      person_detected += e.input.detected ? 1 : 0;
    }
    if (k == SceneKind::Nobody || k == SceneKind::Gone || k == SceneKind::Return)
    {
      EXPECT_FALSE(e.input.detected);
    }
    EXPECT_GE(e.input.score, 0.0);
    EXPECT_LE(e.input.score, 1.0);
  }
  EXPECT_EQ(in_blind, 0u) << "blind: nothing is sent";
  // 45 s minus 4 s blind, at 15 and 10 Hz
  EXPECT_NEAR(static_cast<double>(camera), 41 * 15.0, 10.0);
  EXPECT_NEAR(static_cast<double>(cloud), 41 * 10.0, 10.0);
  EXPECT_NEAR(static_cast<double>(person_detected) / person_frames, 0.935, 0.05);
}

TEST(Scenario, FalseAlarmsInTheirShareOfCameraFrames)
{
  const Scenario s = makeRobotScenario();
  std::size_t frames = 0, alarms = 0;
  for (const auto& e : s.events)
  {
    if (s.phaseAt(e.input.stamp)->kind != SceneKind::FalseAlarms)
      continue;
    if (e.modality == 1)
    {
      EXPECT_FALSE(e.input.detected) << "the cloud steadily sees nobody";
      continue;
    }
    ++frames;
    alarms += e.input.detected ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(alarms) / frames, 0.15, 0.05);
}

TEST(Scenario, SeedsAreDeterministic)
{
  ScenarioOptions a, b;
  b.seed = 2;
  const Scenario s1 = makeRobotScenario(a), s2 = makeRobotScenario(a), s3 = makeRobotScenario(b);
  ASSERT_EQ(s1.events.size(), s2.events.size());
  for (std::size_t i = 0; i < s1.events.size(); ++i)
    ASSERT_EQ(s1.events[i].input.score, s2.events[i].input.score);
  EXPECT_NE(s1.events[100].input.stamp, s3.events[100].input.stamp);
}

TEST(Scenario, VerdictByHand)
{
  const Scenario s = makeRobotScenario();
  std::vector<ScenarioStep> steps;
  for (int k = 0; k < 450; ++k)
  {
    const double t = k * 0.1;
    const SceneKind kind = s.phaseAt(t)->kind;
    ScenarioStep st{ t, 0.0, Level::Clear, { 0.2, 0.3 } };
    if (kind == SceneKind::Person && t >= 5.3)
      st.level = Level::Brake;  // onset 0.3 s (5.0 + 0.3, to rounding)
    if (kind == SceneKind::Person && t < 5.3)
      st.level = Level::Slow;
    if (kind == SceneKind::Gone && t < 12.8)
      st.level = Level::Slow;
    if (kind == SceneKind::Blind && t >= 18.4)
      st.level = Level::Slow;
    if (kind == SceneKind::FalseAlarms && k % 20 == 0)
      st.level = Level::Brake;  // 5 of 100 steps
    steps.push_back(st);
  }
  const ScenarioVerdict v = judgeScenario(s, steps);
  EXPECT_NEAR(v.onset, 0.3, 1e-9);
  EXPECT_NEAR(v.gone_clear, 0.8, 1e-9);
  EXPECT_NEAR(v.blind_not_clear, 0.4, 1e-9);
  EXPECT_NEAR(v.return_clear, 0.0, 1e-9);
  EXPECT_NEAR(v.false_brake_share, 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(v.nobody_clear_share, 1.0);
  EXPECT_DOUBLE_EQ(v.steady_weight_share, 1.0);
  EXPECT_TRUE(v.meetsTargets()) << v.describe();
  steps[200].weights = { 0.5, 0.4 };  // t = 20 s: blind, not judged
  steps[400].weights = { 0.5, 0.4 };  // t = 40 s: the noisy camera outweighs the steady cloud once
  const ScenarioVerdict w = judgeScenario(s, steps);
  EXPECT_LT(w.steady_weight_share, 1.0);
  EXPECT_FALSE(w.meetsTargets());
  EXPECT_NE(w.describe().find("MISSED"), std::string::npos);
}
