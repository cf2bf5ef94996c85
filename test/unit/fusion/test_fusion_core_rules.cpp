// FusionCore: the rules of its data path that both modes share (docs/method.md sections 1 and 6):
// not-detected messages, hygiene, freshness, stamps, clock jumps, positions. The thesis' equations:
// test_fusion_core.cpp; robot mode: test_robot_mode.cpp.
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

TEST(FusionCoreRules, NotDetectedIsMissingInThesisModeAndZeroOnRequest)
{
  for (NoDetection policy : { NoDetection::Auto, NoDetection::Missing, NoDetection::Zero })
  {
    FusionParameters p = thesisParameters();
    p.no_detection = policy;
    FusionCore core(p, { "camera" });
    ScoreInput nobody;
    nobody.detected = false;
    nobody.score = 0.9;  // ignored
    FusionResult r;
    for (double t : { 1.0, 1.1 })
    {
      nobody.stamp = t;
      EXPECT_EQ(core.addScore(0, nobody, t), InputStatus::NotDetected);
      r = core.step(t);
    }
    EXPECT_EQ(core.channel(0).counters().not_detected, 2u);
    EXPECT_FALSE(r.modalities[0].stale) << "a not-detected message keeps the modality fresh";
    if (policy == NoDetection::Zero)
    {
      EXPECT_TRUE(r.modalities[0].present);
      EXPECT_DOUBLE_EQ(r.modalities[0].mean, 0.0);
      EXPECT_DOUBLE_EQ(r.modalities[0].variance, kEps);
      EXPECT_LT(r.fused, 0.01);
    }
    else
    {
      EXPECT_FALSE(r.modalities[0].present);
      EXPECT_EQ(r.modalities[0].window_fill, 0u);
      EXPECT_DOUBLE_EQ(r.fused, 0.5);  // the prior alone
    }
  }
}

TEST(FusionCoreRules, ScoreHygieneIsCountedPerModality)
{
  FusionCore core(thesisParameters(), { "camera" });
  ScoreInput in;
  in.stamp = 5.0;
  for (double bad : { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                      -std::numeric_limits<double>::infinity() })
  {
    in.score = bad;
    EXPECT_EQ(core.addScore(0, in, 5.0), InputStatus::RejectedNonFinite);
  }
  in.score = 7.5;
  EXPECT_EQ(core.addScore(0, in, 5.0), InputStatus::Clamped);
  in.score = -0.2;
  EXPECT_EQ(core.addScore(0, in, 5.0), InputStatus::Clamped);
  in.score = 0.5;
  EXPECT_EQ(core.addScore(0, in, 5.0), InputStatus::Accepted);
  EXPECT_EQ(core.addScore(3, in, 5.0), InputStatus::UnknownModality);
  const FusionResult r = core.step(5.0);
  const ModalityCounters& c = core.channel(0).counters();
  EXPECT_EQ(c.rejected_nonfinite, 3u);
  EXPECT_EQ(c.clamped, 2u);
  EXPECT_EQ(c.accepted, 3u);
  EXPECT_EQ(core.window(0).samples(), (std::vector<double>{ 0.0, 0.5 }));  // window 2: 1.0 left
  EXPECT_EQ(r.modalities[0].new_samples, 3u);
}

TEST(FusionCoreRules, AModalityIsStaleAfterTheTimeoutAndMissingInThesisMode)
{
  FusionParameters p = thesisParameters();
  p.timeout = 0.5;
  FusionCore core(p, { "camera", "cloud" });
  ScoreInput in;
  for (double t : { 10.0, 10.1 })
  {
    in.stamp = t;
    in.score = 0.8;
    core.addScore(0, in, t);
    core.addScore(1, in, t);
    core.step(t);
  }
  in.stamp = 10.2;
  core.addScore(1, in, 10.2);
  FusionResult r = core.step(10.2);
  EXPECT_FALSE(r.modalities[0].stale);  // 0.1 s old, but no new score: missing in thesis mode
  EXPECT_FALSE(r.modalities[0].present);
  EXPECT_NEAR(r.modalities[0].age, 0.1, 1e-9);
  // a score that arrives late (stamped 0.7 s ago) is stale at once
  in.stamp = 10.3;
  core.addScore(0, in, 11.0);
  in.stamp = 11.0;
  core.addScore(1, in, 11.0);
  r = core.step(11.0);
  EXPECT_TRUE(r.modalities[0].stale);
  EXPECT_FALSE(r.modalities[0].present);
  EXPECT_EQ(r.modalities[0].new_samples, 1u);  // it still entered the window
  EXPECT_TRUE(r.modalities[1].present);
  EXPECT_FALSE(r.blind);
  r = core.step(12.0);
  EXPECT_TRUE(r.blind);
}

TEST(FusionCoreRules, OneOldScoreIsDroppedAndResetsNothing)
{
  FusionCore core(thesisParameters(5), { "camera", "cloud" });
  ScoreInput in;
  in.score = 0.8;
  for (double t : { 50.0, 50.1, 50.2 })
  {
    in.stamp = t;
    core.addScore(0, in, t);
    core.addScore(1, in, t);
    core.step(t);
  }
  const Estimate before = core.estimate();
  in.stamp = 3.0;  // 47 s older than its previous one: a stray publisher, not a clock jump
  EXPECT_EQ(core.addScore(0, in, 50.3), InputStatus::RejectedOutOfOrder);
  in.stamp = 50.15;  // slightly out of order
  EXPECT_EQ(core.addScore(1, in, 50.3), InputStatus::RejectedOutOfOrder);
  const FusionResult r = core.step(50.3);
  EXPECT_EQ(core.timeJumps(), 0u);
  EXPECT_EQ(r.step, 4u);
  EXPECT_EQ(core.window(0).fill(), 3u);
  EXPECT_DOUBLE_EQ(r.prior_mean, before.mean);
  EXPECT_EQ(core.channel(0).counters().out_of_order, 1u);
  EXPECT_EQ(core.channel(1).counters().out_of_order, 1u);
}

TEST(FusionCoreRules, StampsTooFarInTheFutureAreRejected)
{
  FusionParameters p = thesisParameters();
  p.timeout = 0.5;  // tolerance max(timeout, 1 s) = 1 s
  FusionCore core(p, { "camera" });
  ScoreInput in;
  in.score = 0.5;
  in.stamp = 20.9;
  EXPECT_EQ(core.addScore(0, in, 20.0), InputStatus::Accepted);
  in.stamp = 21.2;
  EXPECT_EQ(core.addScore(0, in, 20.0), InputStatus::RejectedFuture);
  in.stamp = std::numeric_limits<double>::infinity();
  EXPECT_EQ(core.addScore(0, in, 20.0), InputStatus::RejectedFuture);
  in.stamp = 4294967295.0;
  EXPECT_EQ(core.addScore(0, in, 20.0), InputStatus::RejectedFuture);
  EXPECT_EQ(core.channel(0).counters().rejected_future, 3u);
}

TEST(FusionCoreRules, TheClockGoingBackwardsResetsEverythingOnce)
{
  FusionCore core(thesisParameters(), { "camera" });
  ScoreInput in;
  in.score = 0.9;
  for (double t : { 100.0, 100.1 })
  {
    in.stamp = t;
    core.addScore(0, in, t);
    core.step(t);
  }
  ASSERT_NE(core.estimate().mean, 0.5);
  in.stamp = 5.0;
  core.addScore(0, in, 5.0);  // the score arrives first: it sees the jump
  EXPECT_EQ(core.timeJumps(), 1u);
  const FusionResult r = core.step(5.0);
  EXPECT_TRUE(r.time_jump);
  EXPECT_EQ(r.step, 1u);
  EXPECT_EQ(r.modalities[0].window_fill, 1u);
  EXPECT_DOUBLE_EQ(r.prior_mean, 0.5);
  EXPECT_DOUBLE_EQ(r.prior_variance, 0.0025);
  EXPECT_FALSE(core.step(5.1).time_jump);
  EXPECT_EQ(core.timeJumps(), 1u);
}

TEST(FusionCoreRules, PositionsAreFusedByWeight)
{
  FusionCore core(thesisParameters(), { "camera", "cloud" });
  ScoreInput cam, cld;
  cam.has_position = cld.has_position = true;
  cam.position = Eigen::Vector3d(1.0, 0.0, 1.0);
  cld.position = Eigen::Vector3d(2.0, 1.0, 0.0);
  FusionResult r;
  const double camera[] = { 0.80, 0.81, 0.82 }, cloud[] = { 0.7, 0.6, 0.7 };
  for (int k = 0; k < 3; ++k)
  {
    cam.stamp = cld.stamp = 1.0 + 0.1 * k;
    cam.score = camera[k];
    cld.score = cloud[k];
    core.addScore(0, cam, cam.stamp);
    core.addScore(1, cld, cld.stamp);
    r = core.step(cam.stamp);
  }
  ASSERT_TRUE(r.has_position);
  const double wc = r.modalities[0].weight, wl = r.modalities[1].weight;
  EXPECT_NEAR(r.position.x(), (wc * 1.0 + wl * 2.0) / (wc + wl), 1e-12);
  EXPECT_NEAR(r.position.y(), wl / (wc + wl), 1e-12);
  // a non-finite position is counted and dropped; the score is kept
  cld.stamp = 1.3;
  cld.position.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(core.addScore(1, cld, 1.3), InputStatus::Accepted);
  EXPECT_EQ(core.channel(1).counters().bad_positions, 1u);
  cam.stamp = 1.3;
  core.addScore(0, cam, 1.3);
  r = core.step(1.3);
  EXPECT_FALSE(r.modalities[1].has_position);
  ASSERT_TRUE(r.has_position);
  EXPECT_DOUBLE_EQ(r.position.x(), 1.0);
}
