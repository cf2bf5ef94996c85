// The scenario suite for every method (evaluation/scenario_runs.h): the robot mode meets the targets
// of the robot-mode issue, the thesis mode latches, the baselines' levels and values by their rules,
// and the variants.
#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/evaluation/scenario_runs.h"
#include "reliability_fusion/fusion/fusion_core.h"

using namespace reliability_fusion;

namespace
{
std::size_t index(ScenarioMethod m)
{
  return static_cast<std::size_t>(m);
}
}  // namespace

TEST(ScenarioRuns, RobotModeMeetsTheTargetsAndTheThesisModeLatches)
{
  const Scenario s = makeRobotScenario();
  const ScenarioRun run = runScenario(s, 1e-6);
  const std::size_t steps = 674;  // k / 15 < 45 s for k = 1..674
  for (const auto& method : run.steps)
  {
    ASSERT_EQ(method.size(), steps);
  }
  EXPECT_DOUBLE_EQ(run.steps[0][0].stamp, 1.0 / 15.0);
  const ScenarioVerdict robot = judgeScenario(s, run.steps[index(ScenarioMethod::Robot)]);
  EXPECT_TRUE(robot.meetsTargets()) << robot.describe();
  const ScenarioVerdict thesis = judgeScenario(s, run.steps[index(ScenarioMethod::Thesis)]);
  EXPECT_FALSE(thesis.meetsTargets());
  EXPECT_EQ(thesis.nobody_clear_share, 0.0) << "the prior 0.5 is SLOW with every scorer saying not detected";
  EXPECT_TRUE(std::isinf(thesis.gone_clear)) << thesis.describe();
  // The thesis mode's level is the graded level of its fused score.
  for (const ScenarioStep& step : run.steps[index(ScenarioMethod::Thesis)])
  {
    ASSERT_EQ(step.level, levelOf(step.fused, 0.3, 0.7));
    ASSERT_EQ(step.weights.size(), 2u);
  }
}

TEST(ScenarioRuns, BaselinesFollowTheNewestScoresAndHaveNoValueWhenBlind)
{
  const Scenario s = makeRobotScenario();
  const ScenarioRun run = runScenario(s, 0.0);
  const auto& average = run.steps[index(ScenarioMethod::Average)];
  const auto& maximum = run.steps[index(ScenarioMethod::Maximum)];
  const ScenarioPhase& blind = s.phase(SceneKind::Blind);
  for (std::size_t i = 0; i < average.size(); ++i)
  {
    ASSERT_TRUE(average[i].weights.empty());
    if (average[i].stamp > blind.start + 0.6 && average[i].stamp < blind.end)
    {
      EXPECT_TRUE(std::isnan(average[i].fused)) << average[i].stamp;  // every modality stale
      EXPECT_EQ(average[i].level, Level::Clear);
    }
    if (!std::isnan(average[i].fused))
    {
      ASSERT_LE(average[i].fused, maximum[i].fused);
      ASSERT_EQ(maximum[i].level, levelOf(maximum[i].fused, 0.3, 0.7));
    }
  }
  const ScenarioVerdict a = judgeScenario(s, average), m = judgeScenario(s, maximum);
  EXPECT_EQ(a.nobody_clear_share, 1.0) << "not detected = 0: the baselines say CLEAR with nobody in view";
  EXPECT_TRUE(std::isinf(a.blind_not_clear)) << "no value when blind: CLEAR";
  EXPECT_EQ(a.false_brake_share, 0.0) << "(alarm + 0) / 2 < 0.7";
  EXPECT_GT(m.false_brake_share, 0.05) << "max brakes on the camera's false alarms";
  EXPECT_EQ(a.steady_weight_share, 0.0);
}

TEST(ScenarioRuns, VariantsAndSeeds)
{
  const std::vector<ScenarioVariant> variants = scenarioVariants();
  ASSERT_EQ(variants.size(), 2u);
  EXPECT_DOUBLE_EQ(variants[0].options.camera_detect, ScenarioOptions().camera_detect);
  EXPECT_DOUBLE_EQ(variants[1].options.camera_detect, 0.92);
  EXPECT_DOUBLE_EQ(variants[1].options.cloud_detect, 0.95);
  const ScenarioEvaluation ev = evaluateScenarios(3, 4, 1e-6);
  ASSERT_EQ(ev.variants.size(), 2u);
  EXPECT_EQ(ev.variants[0].options.seed, 4u);
  for (const ScenarioVariant& v : ev.variants)
  {
    for (const auto& verdicts : v.verdicts)
    {
      EXPECT_EQ(verdicts.size(), 3u);
    }
  }
  ScenarioOptions o;
  o.seed = 5;
  const Scenario s = makeRobotScenario(o);
  const ScenarioVerdict direct = judgeScenario(s, runScenario(s, 1e-6).steps[0]);
  EXPECT_DOUBLE_EQ(ev.variants[0].verdicts[0][1].onset, direct.onset);
  EXPECT_TRUE(evaluateScenarios(0, 1, 0.0).variants.empty());
  EXPECT_EQ(scenarioMethodKey(index(ScenarioMethod::ThesisWithNoise)), "thesis_q");
  EXPECT_EQ(scenarioMethodKey(99), "unknown");
}
