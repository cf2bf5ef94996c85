// The thesis' equations one by one, by hand (eqs. 7-12), and the robot mode's predict and update.
#include <gtest/gtest.h>

#include "reliability_fusion/fusion/inverse_variance_fusion.h"

using namespace reliability_fusion;

TEST(InverseVarianceFusion, Eqs7To9ByHand)
{
  // camera mu 0.85 var 0.005, cloud mu 0.3 var 0.02, prior 0.5 var 0.0025
  const Integration i = integrate({ { 0.85, 0.005 }, { 0.3, 0.02 } }, { 0.5, 0.0025 });
  const double d = 200.0 + 50.0 + 400.0;
  EXPECT_NEAR(i.denominator, d, 1e-9);
  EXPECT_NEAR(i.fused, (0.85 * 200.0 + 0.3 * 50.0 + 0.5 * 400.0) / d, 1e-12);
  EXPECT_NEAR(weightOf(0.005, d), 200.0 / d, 1e-15);
  EXPECT_NEAR(weightOf(0.0025, d), 400.0 / d, 1e-15);
}

TEST(InverseVarianceFusion, NoModalityGivesThePrior)
{
  const Integration i = integrate({}, { 0.42, 0.01 });
  EXPECT_DOUBLE_EQ(i.fused, 0.42);
  EXPECT_DOUBLE_EQ(i.denominator, 100.0);
}

TEST(InverseVarianceFusion, PriorUpdateIsEqs10And11)
{
  const Estimate p = priorUpdate({ 0.61, 250.0 });
  EXPECT_DOUBLE_EQ(p.mean, 0.61);
  EXPECT_DOUBLE_EQ(p.variance, 0.004);
}

TEST(InverseVarianceFusion, DecisionIsEq12)
{
  EXPECT_TRUE(decide(0.75, 0.75));
  EXPECT_FALSE(decide(0.7499, 0.75));
}

TEST(InverseVarianceFusion, PredictGrowsTheVarianceWithTimeUpToACap)
{
  const Estimate e{ 0.3, 0.01 };
  EXPECT_DOUBLE_EQ(predict(e, 2.0, 0.05, 0.25).variance, 0.11);
  EXPECT_DOUBLE_EQ(predict(e, 2.0, 0.05, 0.25).mean, 0.3);
  EXPECT_DOUBLE_EQ(predict(e, 2.0, 10.0, 0.25).variance, 0.25);
  EXPECT_DOUBLE_EQ(predict(e, 2.0, -1.0, 0.25).variance, 0.01) << "no prediction backwards in time";
  EXPECT_DOUBLE_EQ(predict({ 0.3, 0.5 }, 2.0, 1.0, 0.25).variance, 0.5) << "the cap never lowers it";
}

TEST(InverseVarianceFusion, KalmanUpdateByHand)
{
  // sigma2 0.03, R 0.01: K = 0.75
  const Estimate e = kalmanUpdate({ 0.2, 0.03 }, 0.9, 0.01);
  EXPECT_NEAR(e.mean, 0.2 + 0.75 * 0.7, 1e-15);
  EXPECT_NEAR(e.variance, 0.03 * 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(measurementVariance(1e-6, 0.005), 0.005);
  EXPECT_DOUBLE_EQ(measurementVariance(0.04, 0.005), 0.04);
}

TEST(InverseVarianceFusion, TheJumpTestRaisesTheVarianceForAChangeOfTheScene)
{
  // estimate 0.0 +- 0.05 (var 0.0025), a score 0.9 with R 0.06: nu^2 = 0.81 > 2.5^2 * 0.0625 = 0.39
  Estimate e = jumpAdapt({ 0.0, 0.0025 }, 0.9, 0.06, 2.5, 0.25);
  EXPECT_DOUBLE_EQ(e.variance, 0.25) << "nu^2 - R = 0.75, capped at 0.25";
  EXPECT_DOUBLE_EQ(e.mean, 0.0);
  e = jumpAdapt({ 0.0, 0.0025 }, 0.5, 0.06, 2.5, 0.25);  // 0.25 < 0.39: noise, nothing changes
  EXPECT_DOUBLE_EQ(e.variance, 0.0025);
  e = jumpAdapt({ 0.0, 0.0025 }, 0.7, 0.01, 2.5, 0.25);   // 0.49 > 0.08: raised to 0.48 -> cap? no: 0.25
  EXPECT_DOUBLE_EQ(e.variance, 0.25);
  e = jumpAdapt({ 0.2, 0.0025 }, 0.5, 0.001, 2.5, 0.25);  // 0.09 > 0.022: raised to 0.089
  EXPECT_NEAR(e.variance, 0.089, 1e-12);
  EXPECT_DOUBLE_EQ(jumpAdapt({ 0.0, 0.0025 }, 0.9, 0.06, 0.0, 0.25).variance, 0.0025) << "gate 0: off";
}

TEST(InverseVarianceFusion, SimultaneousKalmanUpdatesAreEq7)
{
  // Section 8: fusing scores one after the other with no time between them is eq. 7 with the
  // scores in place of the window means.
  const Estimate prior{ 0.5, 0.0025 };
  Estimate e = kalmanUpdate(prior, 0.85, 0.005);
  e = kalmanUpdate(e, 0.3, 0.02);
  const Integration i = integrate({ { 0.85, 0.005 }, { 0.3, 0.02 } }, prior);
  EXPECT_NEAR(e.mean, i.fused, 1e-12);
  EXPECT_NEAR(e.variance, 1.0 / i.denominator, 1e-15);
}
