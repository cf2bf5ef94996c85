// The experiment (evaluation/experiment.h): one run of every method by hand (thesis mode eqs. 7-11
// with and without process noise, robot mode of docs/method.md section 8), the baselines where
// Table 2 does not depend on the RGB trace, the grid, and determinism of a whole evaluation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "reliability_fusion/evaluation/experiment.h"

using namespace reliability_fusion;

namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST(RunMethods, ThreeFramesByHandInThesisMode)
{
  FusionParameters p;  // prior 0.5 / 0.05, epsilon 1e-6
  p.window = 2;
  const double eps = 1e-6;
  const RunTrace r = runMethods(p, { 0.0, 1e-3 }, { kNaN, 0.8, 0.9 }, { 0.2, 0.2, 0.4 });
  ASSERT_EQ(r.fused.size(), 2u);
  // Frame 0: one sample of the simulated modality only: missing; I = prior mean.
  EXPECT_DOUBLE_EQ(r.fused[0][0], 0.5);
  EXPECT_DOUBLE_EQ(r.average[0], 0.2);
  EXPECT_DOUBLE_EQ(r.maximum[0], 0.2);
  // Frame 1: simulated {0.2, 0.2}: variance eps; modality 1 has one sample (missing in eq. 7,
  // delivered for the baselines).
  const double pp = 1.0 / 0.0025, ps1 = 1.0 / eps;
  const double i1 = (0.2 * ps1 + 0.5 * pp) / (ps1 + pp);
  EXPECT_NEAR(r.fused[0][1], i1, 1e-12);
  EXPECT_DOUBLE_EQ(r.average[1], 0.5);
  EXPECT_DOUBLE_EQ(r.maximum[1], 0.8);
  // Frame 2: modality 1 {0.8, 0.9}: mean 0.85, variance 0.005 + eps; simulated {0.2, 0.4}: 0.3, 0.02 + eps;
  // prior (i1, 1 / (ps1 + pp)).
  const double pm = 1.0 / (0.005 + eps), ps2 = 1.0 / (0.02 + eps), pp2 = ps1 + pp;
  const double i2 = (0.85 * pm + 0.3 * ps2 + i1 * pp2) / (pm + ps2 + pp2);
  EXPECT_NEAR(r.fused[0][2], i2, 1e-12);
  EXPECT_DOUBLE_EQ(r.average[2], 0.65);
  EXPECT_DOUBLE_EQ(r.maximum[2], 0.9);
  // With process noise q the prior variance grows by q before each step: frame 0 leaves it at
  // 0.0025 + q (no modality present), frame 1 enters with 0.0025 + 2 q.
  const double q = 1e-3;
  const double pq = 1.0 / (0.0025 + 2.0 * q);
  const double j1 = (0.2 * ps1 + 0.5 * pq) / (ps1 + pq);
  EXPECT_DOUBLE_EQ(r.fused[1][0], 0.5);
  EXPECT_NEAR(r.fused[1][1], j1, 1e-12);
  const double pq2 = 1.0 / (1.0 / (ps1 + pq) + q);
  EXPECT_NEAR(r.fused[1][2], (0.85 * pm + 0.3 * ps2 + j1 * pq2) / (pm + ps2 + pq2), 1e-12);
  EXPECT_THROW(runMethods(p, {}, { 0.1 }, { 0.1 }), std::invalid_argument);
  EXPECT_THROW(runMethods(p, { 0.0 }, { 0.1 }, { 0.1, 0.2 }), std::invalid_argument);
}

TEST(RunMethods, TwoFramesByHandInRobotMode)
{
  FusionParameters p;
  p.window = 2;
  const RunTrace r = runMethods(p, { 0.0 }, { kNaN, 0.8 }, { 0.2, 0.2 });
  // Frame 0 (t = 0): modality 1 "not detected" is a score of 0, then the simulated 0.2, both with one
  // sample in the window: R = 1/12 (a score spread over [0, 1]); no time to predict over.
  const double r1 = 1.0 / 12.0;
  double mu = 0.5, var = 0.0025;
  double k = var / (var + r1);
  mu += k * (0.0 - mu);
  var *= 1.0 - k;
  k = var / (var + r1);
  mu += k * (0.2 - mu);
  var *= 1.0 - k;
  EXPECT_NEAR(r.robot[0], mu, 1e-12);
  // Frame 1 (t = 1/15 s): predict by the default rate x 1/15 s; modality 1's window {0, 0.8}: R = 0.32
  // + eps; the simulated {0.2, 0.2}: R = the floor 0.005. Both windows held one score before, so the
  // jump test applies (docs/method.md section 8.2): nu^2 > 2.5^2 (var + R) raises var to nu^2 - R.
  const FusionParameters robot = FusionParameters::robotDefaults();
  const auto jump = [&](double x, double r) {
    const double nu = x - mu;
    if (nu * nu > robot.jump_gate * robot.jump_gate * (var + r))
      var = std::min(std::max(var, nu * nu - r), 0.25);
  };
  var += robot.process_noise_rate / 15.0;
  jump(0.8, 0.32 + 1e-6);
  k = var / (var + 0.32 + 1e-6);
  mu += k * (0.8 - mu);
  var *= 1.0 - k;
  jump(0.2, 0.005);
  k = var / (var + 0.005);
  mu += k * (0.2 - mu);
  EXPECT_NEAR(r.robot[1], mu, 1e-12);
  // The baselines stay the thesis mode's: modality 1's missing frame is not a score there.
  EXPECT_DOUBLE_EQ(r.average[0], 0.2);
}

TEST(RunMethods, RobotParametersKeepTheConfiguration)
{
  FusionParameters thesis;
  thesis.window = 10;
  thesis.prior_mean = 0.2;
  thesis.threshold = 0.85;
  thesis.epsilon = 1e-4;
  const FusionParameters r = robotParametersFor(thesis);
  EXPECT_EQ(r.mode, FusionMode::Robot);
  EXPECT_EQ(r.window, 10u);
  EXPECT_DOUBLE_EQ(r.prior_mean, 0.2);
  EXPECT_DOUBLE_EQ(r.prior_std, 0.05);
  EXPECT_DOUBLE_EQ(r.threshold, 0.85);
  EXPECT_DOUBLE_EQ(r.epsilon, 1e-4);
  EXPECT_DOUBLE_EQ(r.process_noise_rate, FusionParameters::robotDefaults().process_noise_rate);
  EXPECT_DOUBLE_EQ(r.variance_floor, FusionParameters::robotDefaults().variance_floor);
}

TEST(Baselines, HeadlineCellP1LlllHhhh)
{
  // p = 1, llll/hhhh, theta 0.75: the simulated modality (N(0.15, 0.13)) is never reliable, so the
  // positives are modality 1's stable part (260 of 560). The average reaches 0.75 only when
  // modality 1 + simulated >= 1.5: Table 2 prints Acc 0.54, Prec 0.00, Rec 0.00, Spec 1.00.
  const Condition c{ 1, "llll", "hhhh" };
  FusionParameters p;  // W 5, prior (0.5, 0.05), theta 0.75
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
  {
    const Modality1Trace m1 = syntheticModality1(SyntheticModality1(), seed);
    const std::vector<double> sim = simulateModality(c, standardNormals(seed));
    const std::vector<bool> truth = groundTruth(c, 0.75, m1.stable_from);
    const RunTrace run = runMethods(p, { 0.0 }, m1.scores, sim);
    const Confusion avg = confusion(decide(run.average, 0.75), truth);
    const Metrics a = metricsOf(avg);
    EXPECT_EQ(avg.fp, 0u) << seed;
    EXPECT_DOUBLE_EQ(a.specificity, 1.0) << seed;
    if (avg.tp == 0)
    {
      // The average never reached theta: the thesis' cell exactly (precision 0 by convention).
      EXPECT_DOUBLE_EQ(a.precision, 0.0) << seed;
      EXPECT_DOUBLE_EQ(a.recall, 0.0) << seed;
      EXPECT_DOUBLE_EQ(a.accuracy, 300.0 / 560.0) << seed;
    }
    else
    {
      // A rare crossing needs a 3.5-sigma simulated draw next to modality 1's stable ~0.9.
      for (std::size_t t = 0; t < 560; ++t)
      {
        if (run.average[t] >= 0.75)
        {
          EXPECT_GE(t, 300u);
          EXPECT_GE(sim[t], 0.5);
        }
      }
      EXPECT_DOUBLE_EQ(a.precision, 1.0) << seed;
    }
    // Max: recall 1 (modality 1 stable and high); its false positives are modality 1's unstable
    // frames >= 0.75 (the simulated modality stays below 0.75).
    const Confusion mx = confusion(decide(run.maximum, 0.75), truth);
    std::size_t high_unstable = 0;
    for (std::size_t t = 0; t < 300; ++t)
    {
      high_unstable += m1.scores[t] >= 0.75;
    }
    EXPECT_DOUBLE_EQ(metricsOf(mx).recall, 1.0) << seed;
    EXPECT_EQ(mx.fp, high_unstable) << seed;
    // The method (thesis mode) raises no false alarm here: Spec 1.00, Prec 1.00 as in Table 2.
    const Metrics o = metricsOf(confusion(decide(run.fused[0], 0.75), truth));
    EXPECT_DOUBLE_EQ(o.specificity, 1.0) << seed;
    EXPECT_DOUBLE_EQ(o.precision, 1.0) << seed;
  }
}

TEST(Experiment, GridAndConfigurations)
{
  const ThesisData data = loadThesisData(defaultDataDirectory());
  const std::vector<Configuration> grid = evaluationGrid(data.table);
  EXPECT_EQ(grid.size(), 2u * 8u * 3u * 2u * 3u);
  EXPECT_EQ(grid.front().stem(), "p1_mhhh_mmmm_theta0.65_W5_prior0.50-0.05");
  const Configuration row12 = configurationOf(data.table[11]);
  EXPECT_EQ(row12.stem(), "p2_lmhh_hmll_theta0.85_W5_prior0.20-0.05");
  EXPECT_EQ(std::count(grid.begin(), grid.end(), row12), 1);
  const FusionParameters p = parametersOf(row12, 1e-5);
  EXPECT_EQ(p.mode, FusionMode::Thesis);
  EXPECT_DOUBLE_EQ(p.prior_mean, 0.2);
  EXPECT_DOUBLE_EQ(p.threshold, 0.85);
  EXPECT_DOUBLE_EQ(p.epsilon, 1e-5);
  EXPECT_DOUBLE_EQ(p.process_noise, 0.0);
}

TEST(Experiment, EvaluateTable2RowsIsDeterministic)
{
  EvaluationOptions o;
  o.grid = false;
  o.seeds = 2;
  o.sweep = { 0.0, 1e-5 };
  o.scenario_seeds = 1;
  const Evaluation a = evaluate(o), b = evaluate(o);
  ASSERT_EQ(a.results.size(), 16u);  // the readable rows
  EXPECT_EQ(a.process_noises, (std::vector<double>{ 0.0, 1e-6, 1e-5 }));
  EXPECT_EQ(a.noiseIndex(1e-5), 2u);
  EXPECT_EQ(a.noiseIndex(0.5), 3u);
  for (std::size_t i = 0; i < a.results.size(); ++i)
  {
    EXPECT_EQ(a.results[i].robot.mean.accuracy, b.results[i].robot.mean.accuracy);
    EXPECT_EQ(a.results[i].fused[0].mean.recall, b.results[i].fused[0].mean.recall);
    EXPECT_EQ(a.results[i].robot.runs, 2u);
  }
  // Row 7 (p = 1, llll/hhhh): the positives are modality 1's stable part.
  const ConfigurationResult& r7 = a.results[a.find(configurationOf(a.thesis.table[6]))];
  EXPECT_EQ(r7.positives, 260u);
  ASSERT_EQ(a.scenarios.variants.size(), 2u);
  EXPECT_EQ(a.scenarios.variants[1].verdicts[0].size(), 1u);
  o.data_dir = "/nonexistent";
  EXPECT_THROW(evaluate(o), std::runtime_error);
}
