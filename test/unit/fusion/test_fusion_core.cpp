// FusionCore in thesis mode: eqs. 7-12 exactly, frame-synchronous (every score stamped at the step
// that fuses it). The rules both modes share: test_fusion_core_rules.cpp; robot mode:
// test_robot_mode.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "reliability_fusion/fusion/fusion_core.h"

#include "core_frames.h"

using namespace reliability_fusion;

using core_frames::Frames;
using core_frames::kEps;
using core_frames::thesisParameters;

TEST(FusionCore, FirstSampleIsMissingAndGivesThePrior)
{
  FusionCore core(thesisParameters(), { "camera", "cloud" });
  Frames f(core);
  f.add(0, 0.8);
  f.add(1, 0.2);
  const FusionResult r = f.step();
  EXPECT_EQ(r.step, 1u);
  EXPECT_EQ(r.num_present, 0u);
  EXPECT_DOUBLE_EQ(r.fused, 0.5);
  EXPECT_DOUBLE_EQ(r.prior_weight, 1.0);
  EXPECT_DOUBLE_EQ(r.prior_variance, 0.0025);
  EXPECT_DOUBLE_EQ(r.variance, 0.0025);
  EXPECT_FALSE(r.modalities[0].present);
  EXPECT_TRUE(r.modalities[0].delivered);
  EXPECT_DOUBLE_EQ(r.modalities[0].weight, 0.0);
  // the baselines use the delivered latest scores
  EXPECT_DOUBLE_EQ(r.average, 0.5);
  EXPECT_DOUBLE_EQ(r.maximum, 0.8);
}

TEST(FusionCore, TwoModalitiesByHand)
{
  FusionCore core(thesisParameters(), { "camera", "cloud" });
  Frames f(core);
  f.add(0, 0.8);
  f.add(1, 0.2);
  f.step();
  f.add(0, 0.9);
  f.add(1, 0.4);
  const FusionResult r = f.step();
  // camera {0.8, 0.9}: mean 0.85, variance 0.005 + eps; cloud {0.2, 0.4}: mean 0.3, variance 0.02 + eps
  const double pc = 1.0 / (0.005 + kEps);
  const double pl = 1.0 / (0.02 + kEps);
  const double pp = 1.0 / 0.0025;
  const double d = pc + pl + pp;
  EXPECT_EQ(r.num_present, 2u);
  EXPECT_NEAR(r.modalities[0].mean, 0.85, 1e-15);
  EXPECT_NEAR(r.modalities[0].variance, 0.005 + kEps, 1e-15);
  EXPECT_NEAR(r.modalities[1].mean, 0.3, 1e-15);
  EXPECT_NEAR(r.modalities[1].variance, 0.02 + kEps, 1e-15);
  EXPECT_NEAR(r.fused, (0.85 * pc + 0.3 * pl + 0.5 * pp) / d, 1e-12);
  EXPECT_NEAR(r.variance, 1.0 / d, 1e-15);
  EXPECT_NEAR(r.modalities[0].weight, pc / d, 1e-12);
  EXPECT_NEAR(r.modalities[1].weight, pl / d, 1e-12);
  EXPECT_NEAR(r.prior_weight, pp / d, 1e-12);
  EXPECT_DOUBLE_EQ(r.prior_mean, 0.5);
  EXPECT_DOUBLE_EQ(r.average, 0.65);
  EXPECT_DOUBLE_EQ(r.maximum, 0.9);
  // prior update, eqs. 10-11
  EXPECT_NEAR(core.estimate().mean, r.fused, 1e-15);
  EXPECT_NEAR(core.estimate().variance, 1.0 / d, 1e-15);
}

TEST(FusionCore, OneModalityMissingFollowsTheOther)
{
  FusionCore core(thesisParameters(), { "camera", "cloud" });
  Frames f(core);
  f.add(0, 0.8);
  f.add(1, 0.2);
  f.step();
  f.add(0, 0.9);
  f.add(1, 0.4);
  const FusionResult r1 = f.step();
  f.add(1, 0.4);  // camera missing; cloud window {0.4, 0.4}: variance = eps
  const FusionResult r2 = f.step();
  EXPECT_FALSE(r2.modalities[0].present);
  EXPECT_FALSE(r2.modalities[0].delivered);
  EXPECT_TRUE(r2.modalities[1].present);
  EXPECT_DOUBLE_EQ(r2.modalities[1].variance, kEps);
  const double pp = 1.0 / r1.variance;
  const double pl = 1.0 / kEps;
  EXPECT_NEAR(r2.prior_mean, r1.fused, 1e-15);
  EXPECT_NEAR(r2.fused, (0.4 * pl + r1.fused * pp) / (pl + pp), 1e-12);
  EXPECT_DOUBLE_EQ(r2.average, 0.4);
  EXPECT_DOUBLE_EQ(r2.maximum, 0.4);
  EXPECT_DOUBLE_EQ(r2.modalities[0].weight, 0.0);
}

TEST(FusionCore, BothMissingKeepsThePrior)
{
  FusionCore core(thesisParameters(), { "camera", "cloud" });
  Frames f(core);
  for (double s : { 0.9, 0.7 })
  {
    f.add(0, s);
    f.add(1, s);
    f.step();
  }
  const double mean = core.estimate().mean;
  const double var = core.estimate().variance;
  const FusionResult r = f.step();
  EXPECT_EQ(r.num_present, 0u);
  EXPECT_DOUBLE_EQ(r.fused, mean);
  EXPECT_DOUBLE_EQ(r.prior_variance, var);
  EXPECT_DOUBLE_EQ(r.variance, var);
  EXPECT_DOUBLE_EQ(r.prior_weight, 1.0);
  EXPECT_TRUE(std::isnan(r.average));
  EXPECT_TRUE(std::isnan(r.maximum));
}

TEST(FusionCore, EqualVariancesGiveEqualWeights)
{
  FusionCore core(thesisParameters(3), { "a", "b" });
  Frames f(core);
  const double a[] = { 0.2, 0.4, 0.6 };
  const double b[] = { 0.5, 0.7, 0.9 };  // same spread, shifted
  FusionResult r;
  for (int i = 0; i < 3; ++i)
  {
    f.add(0, a[i]);
    f.add(1, b[i]);
    r = f.step();
  }
  EXPECT_NEAR(r.modalities[0].variance, r.modalities[1].variance, 1e-15);
  EXPECT_NEAR(r.modalities[0].weight, r.modalities[1].weight, 1e-15);
  EXPECT_NEAR(r.modalities[0].variance, 0.04 + kEps, 1e-15);
}

TEST(FusionCore, DecisionAndLevels)
{
  FusionParameters p = thesisParameters();
  p.prior_mean = 0.75;  // the prior alone sits on the threshold: I >= theta
  FusionCore core(p, { "camera" });
  Frames f(core);
  FusionResult r = f.step();
  EXPECT_TRUE(r.detected);
  EXPECT_EQ(r.level, Level::Brake);
  p.prior_mean = 0.7499;
  core.setParameters(p);
  r = f.step();
  EXPECT_FALSE(r.detected);
  p.prior_mean = 0.1;
  core.setParameters(p);
  r = f.step();
  EXPECT_EQ(r.level, Level::Clear);
}

TEST(FusionCore, NamesAreValidated)
{
  EXPECT_THROW(FusionCore(thesisParameters(), {}), std::invalid_argument);
  EXPECT_THROW(FusionCore(thesisParameters(), { "camera", "" }), std::invalid_argument);
  try
  {
    FusionCore core(thesisParameters(), { "camera", "camera" });
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("modalities"), std::string::npos);
  }
  FusionCore eight(thesisParameters(), { "a", "b", "c", "d", "e", "f", "g", "h" });
  EXPECT_EQ(eight.size(), 8u);
  EXPECT_EQ(eight.indexOf("e"), 4u);
  EXPECT_EQ(eight.indexOf("zz"), 8u);
}

TEST(FusionCore, BadParametersAreRejectedAtConstruction)
{
  FusionParameters p;
  p.window = 1;
  try
  {
    FusionCore core(p, { "camera" });
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("window"), std::string::npos);
  }
  p = FusionParameters();
  p.prior_std = 0.0;
  EXPECT_THROW(FusionCore(p, { "camera" }), std::invalid_argument);
}

TEST(FusionCore, ProcessNoiseIsAddedBeforeEachStep)
{
  FusionParameters p = thesisParameters();
  p.process_noise = 0.001;
  FusionCore core(p, { "camera" });
  Frames f(core);
  FusionResult r = f.step();  // nothing present: the prior random-walks
  EXPECT_NEAR(r.prior_variance, 0.0025 + 0.001, 1e-15);
  EXPECT_NEAR(r.variance, 0.0035, 1e-15);
  r = f.step();
  EXPECT_NEAR(r.prior_variance, 0.0045, 1e-15);
  f.add(0, 0.6);
  f.add(0, 0.8);  // mean 0.7, variance 0.02 + eps
  r = f.step();
  const double pp = 1.0 / 0.0055;
  const double pc = 1.0 / (0.02 + kEps);
  EXPECT_NEAR(r.prior_variance, 0.0055, 1e-15);
  EXPECT_NEAR(r.fused, (0.7 * pc + 0.5 * pp) / (pc + pp), 1e-12);
  EXPECT_NEAR(r.variance, 1.0 / (pc + pp), 1e-15);
}

TEST(FusionCore, PropertiesOnRandomSequences)
{
  for (double q : { 0.0, 1e-4 })
  {
    FusionParameters p = thesisParameters(5);
    p.process_noise = q;
    FusionCore core(p, { "a", "b", "c" });
    Frames f(core);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double previous_prior_variance = core.estimate().variance;
    for (int t = 0; t < 5000; ++t)
    {
      for (std::size_t m = 0; m < 3; ++m)
      {
        if (u(rng) < 0.7)
          f.add(m, m == 2 ? u(rng) : std::clamp(0.5 + 0.3 * m + 0.05 * (u(rng) - 0.5), 0.0, 1.0));
      }
      const double prior_mean = core.estimate().mean;
      const FusionResult r = f.step();
      double sum = r.prior_weight;
      double lo = prior_mean, hi = prior_mean;
      for (const auto& mr : r.modalities)
      {
        sum += mr.weight;
        if (mr.present)
        {
          lo = std::min(lo, mr.mean);
          hi = std::max(hi, mr.mean);
        }
      }
      ASSERT_NEAR(sum, 1.0, 1e-12) << "t " << t;
      ASSERT_GE(r.fused, lo - 1e-12);
      ASSERT_LE(r.fused, hi + 1e-12);
      if (q == 0.0)
      {
        ASSERT_LE(r.variance, previous_prior_variance * (1 + 1e-12)) << "prior variance grew at t " << t;
      }
      else
      {
        ASSERT_GT(r.variance, 0.0);
      }
      previous_prior_variance = r.variance;
    }
    if (q > 0.0)
    {
      // Bounded below by a positive value: with precisions P of the present modalities, the prior
      // variance v settles where v = 1 / (P + 1 / (v + q)), i.e. v >= v* of the largest P the
      // windows can give (every window variance >= epsilon, so P <= 3 / epsilon).
      const double P = 3.0 / 1e-6;
      const double v_star = (-q + std::sqrt(q * q + 4.0 * q / P)) / 2.0;  // root of v^2 + q v - q / P
      EXPECT_GE(core.estimate().variance, v_star * (1 - 1e-9));
      EXPECT_GT(v_star, 0.0);
    }
  }
}

TEST(FusionCore, ResetRestartsWindowsAndPrior)
{
  FusionCore core(thesisParameters(), { "camera" });
  Frames f(core);
  f.add(0, 0.9);
  f.add(0, 0.95);
  f.step();
  ASSERT_NE(core.estimate().mean, 0.5);
  core.reset();
  EXPECT_DOUBLE_EQ(core.estimate().mean, 0.5);
  EXPECT_DOUBLE_EQ(core.estimate().variance, 0.0025);
  EXPECT_EQ(core.window(0).fill(), 0u);
  EXPECT_EQ(core.stepCount(), 0u);
  EXPECT_EQ(f.step().step, 1u);
}

TEST(FusionCore, SetParametersResizesWindowsAndRestartsThePrior)
{
  FusionCore core(thesisParameters(5), { "camera" });
  Frames f(core);
  for (double s : { 0.1, 0.2, 0.3, 0.4 })
    f.add(0, s);
  f.step();
  const double prior_mean = core.estimate().mean;
  FusionParameters p = core.parameters();
  p.window = 2;
  p.threshold = 0.5;
  core.setParameters(p);
  EXPECT_EQ(core.window(0).samples(), (std::vector<double>{ 0.3, 0.4 }));
  EXPECT_DOUBLE_EQ(core.estimate().mean, prior_mean);  // prior untouched
  p.prior_mean = 0.2;
  core.setParameters(p);
  EXPECT_DOUBLE_EQ(core.estimate().mean, 0.2);
  EXPECT_DOUBLE_EQ(core.estimate().variance, 0.0025);
  p.window = 0;  // refused: nothing changes
  EXPECT_THROW(core.setParameters(p), std::invalid_argument);
  EXPECT_EQ(core.parameters().window, 2u);
  EXPECT_DOUBLE_EQ(core.parameters().threshold, 0.5);
}

