// FusionCore in robot mode (docs/method.md section 8): by hand, then the scenario suite with the
// default parameters against the targets of the robot-mode issue.
#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/fusion/fusion_core.h"
#include "reliability_fusion/simulation/scenario.h"

using namespace reliability_fusion;

namespace
{
ScoreInput score(double stamp, double value, bool detected = true)
{
  ScoreInput in;
  in.stamp = stamp;
  in.score = value;
  in.detected = detected;
  return in;
}

FusionParameters robot(std::size_t window = 3)
{
  FusionParameters p = FusionParameters::robotDefaults();
  p.window = window;
  return p;
}

/// Runs the fusion over a scenario with steps at `rate` Hz; scores reach it `latency` s after
/// their stamp, as from real scorers.
std::vector<ScenarioStep> run(const Scenario& s, const FusionParameters& p, double rate, double latency = 0.03)
{
  FusionCore core(p, s.modalities);
  std::vector<ScenarioStep> steps;
  std::size_t next = 0;
  for (int k = 1; k / rate < s.duration; ++k)
  {
    const double now = k / rate;
    for (; next < s.events.size() && s.events[next].input.stamp + latency <= now; ++next)
      core.addScore(s.events[next].modality, s.events[next].input, s.events[next].input.stamp + latency);
    const FusionResult r = core.step(now);
    ScenarioStep step{ now, r.fused, r.level, {} };
    for (const auto& m : r.modalities)
      step.weights.push_back(m.weight);
    steps.push_back(step);
  }
  return steps;
}
}  // namespace

TEST(RobotMode, TwoScoresByHand)
{
  FusionCore core(robot(), { "camera" });
  core.addScore(0, score(1.0, 0.8), 1.0);
  core.addScore(0, score(1.05, 0.9), 1.05);
  const FusionResult r = core.step(1.1);
  // first score: one sample, R = 1/12; no time to predict over; K = 0.25 / (0.25 + 1/12) = 0.75
  const double mu1 = 0.5 + 0.75 * 0.3, p1 = 0.25 * 0.25;
  // second, 0.05 s later: variance + q * 0.05; window {0.8, 0.9}: R = 0.005 + 1e-6; the innovation
  // 0.175 is well inside the jump gate (2.5 stds of sqrt(p2 + r2) = 0.30)
  const double q = FusionParameters::robotDefaults().process_noise_rate;
  const double p2 = p1 + q * 0.05, r2 = 0.005 + 1e-6, k2 = p2 / (p2 + r2);
  const double mu2 = mu1 + k2 * (0.9 - mu1), post = p2 * (1 - k2);
  EXPECT_EQ(r.mode, FusionMode::Robot);
  EXPECT_NEAR(r.fused, mu2, 1e-12);
  EXPECT_NEAR(r.variance, post + q * 0.05, 1e-12) << "predicted to the step";
  const double d = 1.0 / 0.25 + 1.0 / r2;  // the prior predicted to the step (no score before it) and R
  EXPECT_NEAR(r.posterior_variance, 1.0 / d, 1e-12) << "eq. 11's form with the measurement variance";
  EXPECT_NEAR(r.upper_bound, mu2 + 2.0 * std::sqrt(1.0 / d), 1e-12);
  EXPECT_DOUBLE_EQ(r.prior_mean, 0.5);
  EXPECT_DOUBLE_EQ(r.prior_variance, 0.25);
  EXPECT_EQ(r.modalities[0].new_samples, 2u);
  EXPECT_TRUE(r.modalities[0].present);
  EXPECT_NEAR(r.modalities[0].variance, r2, 1e-15);
  EXPECT_NEAR(r.modalities[0].weight, (1.0 / r2) / d, 1e-12);
  EXPECT_NEAR(r.prior_weight, 4.0 / d, 1e-12);
  EXPECT_EQ(r.level, Level::Brake);
}

TEST(RobotMode, EachScoreEntersOnceAndAStepBetweenFramesKeepsTheModality)
{
  FusionCore core(robot(), { "camera", "cloud" });
  core.addScore(0, score(1.0, 0.8), 1.0);
  core.addScore(1, score(1.0, 0.7), 1.0);
  core.addScore(0, score(1.05, 0.82), 1.05);
  core.addScore(1, score(1.05, 0.72), 1.05);
  const FusionResult a = core.step(1.066);
  const FusionResult b = core.step(1.133);  // no new score: between frames
  EXPECT_EQ(b.modalities[0].new_samples, 0u);
  EXPECT_TRUE(b.modalities[0].present);
  EXPECT_TRUE(b.modalities[1].present);
  EXPECT_GT(b.modalities[0].weight, 0.0);
  EXPECT_DOUBLE_EQ(b.fused, a.fused) << "no score, no change of the mean";
  EXPECT_GT(b.variance, a.variance) << "only the uncertainty grows";
  EXPECT_EQ(b.modalities[0].window_fill, 2u) << "the window is not counted again";
  EXPECT_EQ(b.num_present, 2u);
}

TEST(RobotMode, NotDetectedIsEvidenceOfAbsence)
{
  FusionCore core(robot(), { "camera" });
  for (int k = 0; k < 10; ++k)
    core.addScore(0, score(1.0 + 0.1 * k, 0.0, false), 1.0 + 0.1 * k);
  const FusionResult r = core.step(2.0);
  EXPECT_TRUE(r.modalities[0].present);
  EXPECT_DOUBLE_EQ(r.modalities[0].mean, 0.0);
  EXPECT_DOUBLE_EQ(r.modalities[0].variance, 0.005) << "a constant window sits on the floor";
  EXPECT_LT(r.fused, 0.01);
  EXPECT_EQ(r.level, Level::Clear);
}

TEST(RobotMode, ARepeatedScoreIsNotInfinitelyReliable)
{
  FusionCore core(robot(5), { "camera", "cloud" });
  FusionResult r;
  for (int k = 0; k < 100; ++k)
  {
    const double t = 1.0 + k / 10.0;
    core.addScore(0, score(t, 1.0), t);  // prints 1.000 frame after frame
    core.addScore(1, score(t, 0.0, false), t);
    r = core.step(t);
  }
  EXPECT_DOUBLE_EQ(r.modalities[0].variance, 0.005);
  EXPECT_NEAR(r.modalities[0].weight, r.modalities[1].weight, 1e-12) << "both sit on the floor";
  EXPECT_NEAR(r.fused, 0.5, 0.05) << "two equally reliable modalities disagree: the middle";
  // the cloud now sees the person too: the fused score follows at once, it has not locked
  for (int k = 0; k < 3; ++k)
  {
    const double t = 11.0 + k / 10.0;
    core.addScore(0, score(t, 1.0), t);
    core.addScore(1, score(t, 0.95), t);
    r = core.step(t);
  }
  EXPECT_GT(r.fused, 0.7);
}

TEST(RobotMode, BlindIsNeverClearAndTheWindowsStartAgain)
{
  FusionParameters p = robot();
  FusionCore core(p, { "camera" });
  FusionResult r;
  for (int k = 0; k < 10; ++k)
  {
    core.addScore(0, score(1.0 + 0.1 * k, 0.0, false), 1.0 + 0.1 * k);
    r = core.step(1.0 + 0.1 * k);
  }
  ASSERT_EQ(r.level, Level::Clear);
  r = core.step(2.3);  // 0.4 s since the newest score: still fresh
  EXPECT_EQ(r.level, Level::Clear);
  EXPECT_FALSE(r.blind);
  r = core.step(2.5);  // 0.6 s: stale
  EXPECT_TRUE(r.blind);
  EXPECT_EQ(r.level, Level::Slow);
  EXPECT_EQ(r.modalities[0].window_fill, 0u) << "a reliability must be earned again";
  EXPECT_EQ(r.num_present, 0u);
  p.blind_level = Level::Brake;
  core.setParameters(p);
  EXPECT_EQ(core.step(3.0).level, Level::Brake);
}

TEST(RobotMode, AJumpOfTheSceneIsBelievedAtOnceNoiseIsNot)
{
  // Nobody for a second (steady zeros, R on the floor), then one score of 0.9: far outside the
  // estimate's spread, so the variance is raised first and the estimate jumps; with the jump gate
  // off the same score moves it only a little.
  for (const double gate : { 2.5, 0.0 })
  {
    FusionParameters p = robot(12);
    p.jump_gate = gate;
    FusionCore core(p, { "cloud" });
    for (int k = 0; k < 10; ++k)
      core.addScore(0, score(1.0 + 0.1 * k, 0.0, false), 1.0 + 0.1 * k);
    const FusionResult before = core.step(1.95);
    core.addScore(0, score(2.0, 0.9), 2.0);
    const FusionResult r = core.step(2.0);
    if (gate > 0)
      EXPECT_GT(r.fused, 0.6) << "a person appeared: believed at once";
    else
      EXPECT_LT(r.fused, 0.5) << "without the gate: the steady zeros weigh more";
    EXPECT_LT(before.fused, 0.01);
  }
}

TEST(RobotMode, BeforeAnyScoreTheLevelIsSlow)
{
  FusionCore core(robot(), { "camera", "cloud" });
  const FusionResult r = core.step(0.0);
  EXPECT_TRUE(r.blind);
  EXPECT_EQ(r.level, Level::Slow);
  EXPECT_DOUBLE_EQ(r.fused, 0.5);
}

TEST(RobotMode, TheScenarioSuiteMeetsTheTargetsWithTheDefaults)
{
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
  {
    ScenarioOptions o;
    o.seed = seed;
    const Scenario s = makeRobotScenario(o);
    const ScenarioVerdict v = judgeScenario(s, run(s, FusionParameters::robotDefaults(), 15.0));
    EXPECT_TRUE(v.meetsTargets()) << "seed " << seed << "\n" << v.describe();
    EXPECT_LE(v.onset, 0.5);
    EXPECT_LE(v.gone_clear, 1.5);
    EXPECT_LE(v.blind_not_clear, 1.0);
    EXPECT_LT(v.false_brake_share, 0.1);
    EXPECT_DOUBLE_EQ(v.steady_weight_share, 1.0);
  }
}

TEST(RobotMode, BehaviourDoesNotDependOnTheFusionRate)
{
  const Scenario s = makeRobotScenario();
  for (double rate : { 10.0, 15.0, 30.0, 50.0 })
  {
    const ScenarioVerdict v = judgeScenario(s, run(s, FusionParameters::robotDefaults(), rate));
    EXPECT_TRUE(v.meetsTargets()) << rate << " Hz\n" << v.describe();
  }
}

TEST(RobotMode, TheThesisModeLatchesOnTheSameSuite)
{
  // The reason for the robot mode: with the thesis' estimator the fused score stays up after the
  // person has left (not detected = missing) and it is never CLEAR with nobody in view.
  FusionParameters p = FusionParameters::thesisDefaults();
  p.window = 10;
  const Scenario s = makeRobotScenario();
  const ScenarioVerdict v = judgeScenario(s, run(s, p, 15.0));
  EXPECT_FALSE(v.meetsTargets());
  EXPECT_EQ(v.nobody_clear_share, 0.0) << v.describe();
  EXPECT_TRUE(std::isinf(v.gone_clear)) << v.describe();
}
