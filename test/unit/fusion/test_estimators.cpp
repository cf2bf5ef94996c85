#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/fusion/estimators.h"

using namespace reliability_fusion;

TEST(ThesisEstimator, StepAddsProcessNoiseThenUpdatesThePrior)
{
  ThesisEstimator e({ 0.5, 0.0025 });
  bool failure = true;
  const auto out = e.step({ { 0.7, 0.02 } }, 0.001, { 0.5, 0.0025 }, failure);
  EXPECT_FALSE(failure);
  EXPECT_DOUBLE_EQ(out.prior.variance, 0.0035);
  const double d = 1.0 / 0.0035 + 50.0;
  EXPECT_NEAR(out.integration.fused, (0.5 / 0.0035 + 0.7 * 50.0) / d, 1e-12);
  EXPECT_NEAR(e.prior().mean, out.integration.fused, 1e-15);
  EXPECT_NEAR(e.prior().variance, 1.0 / d, 1e-15);
}

TEST(ThesisEstimator, ANonFiniteStepRestartsThePrior)
{
  ThesisEstimator e({ 0.5, 0.0025 });
  bool failure = false;
  e.step({ { std::nan(""), 0.01 } }, 0.0, { 0.4, 0.01 }, failure);
  EXPECT_TRUE(failure);
  EXPECT_DOUBLE_EQ(e.prior().mean, 0.4);
  EXPECT_DOUBLE_EQ(e.prior().variance, 0.01);
}

TEST(RobotEstimator, PredictsToEachStampThenUpdates)
{
  RobotEstimator e({ 0.5, 0.25 });
  e.update(10.0, 0.0, 0.01, 2.0, 0.25);  // first score: no time to predict over
  const double k1 = 0.25 / 0.26;
  EXPECT_NEAR(e.latest().mean, 0.5 - k1 * 0.5, 1e-15);
  EXPECT_NEAR(e.latest().variance, 0.25 * (1 - k1), 1e-15);
  const Estimate before = e.latest();
  e.update(10.05, 0.0, 0.01, 2.0, 0.25);  // 0.05 s later: variance + 0.1
  const double p = before.variance + 0.1;
  const double k2 = p / (p + 0.01);
  EXPECT_NEAR(e.latest().mean, before.mean * (1 - k2), 1e-15);
  EXPECT_NEAR(e.latest().variance, p * (1 - k2), 1e-15);
  // the estimate at a later time, without changing the state
  EXPECT_NEAR(e.at(10.1, 2.0, 0.25).variance, e.latest().variance + 0.1, 1e-12);
  EXPECT_NEAR(e.at(10.1, 2.0, 0.25).mean, e.latest().mean, 1e-15);
}

TEST(RobotEstimator, ALateScoreIsFusedAtTheNewestTime)
{
  RobotEstimator e({ 0.5, 0.25 });
  e.update(10.0, 0.2, 0.01, 2.0, 0.25);
  const Estimate before = e.latest();
  e.update(9.9, 0.2, 0.01, 2.0, 0.25);  // older stamp: no prediction, time stays 10.0
  const double k = before.variance / (before.variance + 0.01);
  EXPECT_NEAR(e.latest().variance, before.variance * (1 - k), 1e-15);
  EXPECT_NEAR(e.at(10.0, 2.0, 0.25).variance, e.latest().variance, 1e-15);
}

TEST(RobotEstimator, NeverLocks)
{
  // A scorer that repeats one value at the floor variance for an hour: the variance stays at the
  // steady state where the growth between scores balances the updates, far above zero.
  RobotEstimator e({ 0.5, 0.25 });
  for (int i = 0; i < 15 * 3600; ++i)
    e.update(i / 15.0, 1.0, 0.005, 2.0, 0.25);
  EXPECT_GT(e.latest().variance, 0.003);
  EXPECT_NEAR(e.latest().mean, 1.0, 1e-9);
  e.update(3600.0 + 1.0 / 15.0, 0.0, 0.005, 2.0, 0.25);
  EXPECT_LT(e.latest().mean, 0.5) << "one score still moves it: the estimate follows the sensors";
  e.restart({ 0.5, 0.25 });
  EXPECT_DOUBLE_EQ(e.latest().variance, 0.25);
}
