#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "reliability_fusion/fusion/modality_channel.h"

using namespace reliability_fusion;

namespace
{
ScoreInput score(double stamp, double value)
{
  ScoreInput in;
  in.stamp = stamp;
  in.score = value;
  return in;
}
}  // namespace

TEST(ModalityChannel, QueuesAcceptedScoresUntilTaken)
{
  ModalityChannel c("camera", 5, 1e-6);
  EXPECT_EQ(c.add(score(1.0, 0.4), 1.0, 1.0, false), InputStatus::Accepted);
  EXPECT_EQ(c.add(score(1.1, 1.4), 1.1, 1.0, false), InputStatus::Clamped);
  EXPECT_EQ(c.pendingCount(), 2u);
  EXPECT_EQ(c.window().fill(), 0u) << "the window is the estimator's to fill";
  const auto& pending = c.pending();
  ASSERT_EQ(pending.size(), 2u);
  EXPECT_DOUBLE_EQ(pending[1].score, 1.0);
  EXPECT_DOUBLE_EQ(pending[1].stamp, 1.1);
  c.clearPending();
  EXPECT_EQ(c.pendingCount(), 0u);
  EXPECT_EQ(c.counters().clamped, 1u);
}

TEST(ModalityChannel, FreshnessAndAge)
{
  ModalityChannel c("cloud", 5, 1e-6);
  EXPECT_FALSE(c.fresh(0.0, 0.5));
  EXPECT_DOUBLE_EQ(c.age(3.0), -1.0);
  c.add(score(2.0, 0.5), 2.0, 1.0, false);
  EXPECT_TRUE(c.fresh(2.5, 0.5));
  EXPECT_FALSE(c.fresh(2.51, 0.5));
  EXPECT_DOUBLE_EQ(c.age(2.25), 0.25);
}

TEST(ModalityChannel, NotDetectedKeepsItFreshAndQueuesZeroOnlyWhenAsked)
{
  ModalityChannel c("camera", 5, 1e-6);
  ScoreInput nobody = score(4.0, 0.7);
  nobody.detected = false;
  nobody.has_position = true;
  EXPECT_EQ(c.add(nobody, 4.0, 1.0, false), InputStatus::NotDetected);
  EXPECT_EQ(c.pendingCount(), 0u);
  EXPECT_TRUE(c.fresh(4.0, 0.5));
  EXPECT_FALSE(c.hasPosition());
  nobody.stamp = 4.1;
  EXPECT_EQ(c.add(nobody, 4.1, 1.0, true), InputStatus::NotDetected);
  ASSERT_EQ(c.pendingCount(), 1u);
  EXPECT_DOUBLE_EQ(c.pending()[0].score, 0.0);
  EXPECT_EQ(c.counters().not_detected, 2u);
}

TEST(ModalityChannel, StampRules)
{
  ModalityChannel c("camera", 5, 1e-6);
  EXPECT_EQ(c.add(score(10.0, 0.5), 10.0, 1.0, false), InputStatus::Accepted);
  EXPECT_EQ(c.add(score(9.99, 0.5), 10.0, 1.0, false), InputStatus::RejectedOutOfOrder);
  EXPECT_EQ(c.add(score(10.0, 0.5), 10.0, 1.0, false), InputStatus::Accepted) << "equal stamps are in order";
  EXPECT_EQ(c.add(score(11.5, 0.5), 10.0, 1.0, false), InputStatus::RejectedFuture);
  EXPECT_EQ(c.add(score(std::nan(""), 0.5), 10.0, 1.0, false), InputStatus::RejectedFuture);
  EXPECT_EQ(c.add(score(10.5, std::nan("")), 10.5, 1.0, false), InputStatus::RejectedNonFinite);
  EXPECT_DOUBLE_EQ(c.newestStamp(), 10.0) << "rejected scores leave the newest stamp alone";
  EXPECT_EQ(c.counters().out_of_order, 1u);
  EXPECT_EQ(c.counters().rejected_future, 2u);
  EXPECT_EQ(c.counters().rejected_nonfinite, 1u);
  EXPECT_TRUE(isRejected(InputStatus::RejectedFuture));
  EXPECT_FALSE(isRejected(InputStatus::NotDetected));
}

TEST(ModalityChannel, PositionOfTheNewestScore)
{
  ModalityChannel c("cloud", 5, 1e-6);
  ScoreInput in = score(1.0, 0.8);
  in.has_position = true;
  in.position = Eigen::Vector3d(1, 2, 3);
  c.add(in, 1.0, 1.0, false);
  ASSERT_TRUE(c.hasPosition());
  EXPECT_EQ(c.position(), Eigen::Vector3d(1, 2, 3));
  in.stamp = 1.1;
  in.position.z() = std::numeric_limits<double>::infinity();
  c.add(in, 1.1, 1.0, false);
  EXPECT_FALSE(c.hasPosition());
  EXPECT_EQ(c.counters().bad_positions, 1u);
}

TEST(ModalityChannel, ResetAndWindowChanges)
{
  ModalityChannel c("camera", 3, 1e-6);
  for (double s : { 0.1, 0.2, 0.3 })
    c.window().add(s);
  c.setWindow(2, 1e-6);
  EXPECT_EQ(c.window().samples(), (std::vector<double>{ 0.2, 0.3 }));
  c.setWindow(4, 1e-3);
  EXPECT_DOUBLE_EQ(c.window().epsilon(), 1e-3);
  EXPECT_EQ(c.window().samples(), (std::vector<double>{ 0.2, 0.3 }));
  c.add(score(5.0, 0.5), 5.0, 1.0, false);
  c.reset();
  EXPECT_EQ(c.window().fill(), 0u);
  EXPECT_EQ(c.pendingCount(), 0u);
  EXPECT_FALSE(c.hasNewest());
  EXPECT_EQ(c.counters().accepted, 1u) << "counters keep the history";
}

TEST(ModalityChannel, SanitizeScore)
{
  bool clamped = false;
  double s = 1.5;
  EXPECT_TRUE(sanitizeScore(s, clamped));
  EXPECT_TRUE(clamped);
  EXPECT_DOUBLE_EQ(s, 1.0);
  s = 0.25;
  EXPECT_TRUE(sanitizeScore(s, clamped));
  EXPECT_FALSE(clamped);
  s = std::nan("");
  EXPECT_FALSE(sanitizeScore(s, clamped));
}
