// CloudTracker on cluster lists made by the test: the nearest person in the field of view, kept
// through gaps, and given up for a better one within switch_clouds clouds.
#include <gtest/gtest.h>

#include "reliability_fusion/cloud/cloud_tracker.h"

using namespace reliability_fusion;

namespace
{
ClusterScore cluster(float x, float y, float score, bool in_fov = true)
{
  ClusterScore c;
  c.centroid = Eigen::Vector3f(x, y, 0.0f);
  c.range = std::hypot(x, y);
  c.score = score;
  c.in_fov = in_fov;
  return c;
}

const Eigen::Isometry3f kIdentity = Eigen::Isometry3f::Identity();
const GroundFrame kGround;
}  // namespace

TEST(CloudTracker, StartsOnTheNearestPersonInTheFieldOfViewAndKeepsIt)
{
  CloudTracker t{ CloudScorerParameters() };
  // nearer but out of view; nearer but too weak; the one in view
  const std::vector<ClusterScore> c = { cluster(-3, 0, 0.9f, false), cluster(4, 0, 0.3f), cluster(6, 0, 0.8f),
                                        cluster(9, 1, 0.9f) };
  EXPECT_EQ(t.update(c, kIdentity, kGround), 2);
  const std::uint32_t id = t.id();
  EXPECT_GT(id, 0u);
  for (int k = 1; k < 6; ++k)
  {
    const std::vector<ClusterScore> m = { cluster(6.0f - 0.2f * k, 0, 0.8f), cluster(9, 1, 0.9f) };
    EXPECT_EQ(t.update(m, kIdentity, kGround), 0) << "frame " << k;
    EXPECT_EQ(t.id(), id);
  }
}

TEST(CloudTracker, AWrongStartIsGivenUpForANearerPersonWithinSwitchClouds)
{
  CloudScorerParameters p;
  CloudTracker t(p);
  // frame 0: the only candidate is a person-shaped post at 10 m
  EXPECT_EQ(t.update({ cluster(10, 2, 0.6f) }, kIdentity, kGround), 0);
  const std::uint32_t post = t.id();
  // then the real person appears at 5 m: the post is kept for switch_clouds - 1 clouds
  int k = 0;
  for (; k < 10; ++k)
  {
    const int chosen = t.update({ cluster(10, 2, 0.6f), cluster(5, -1, 0.85f) }, kIdentity, kGround);
    if (t.id() != post)
    {
      EXPECT_EQ(chosen, 1);
      break;
    }
    EXPECT_EQ(chosen, 0);
  }
  EXPECT_EQ(k + 1, p.switch_clouds) << "given up after switch_clouds clouds";
  // and kept: the post is farther now
  EXPECT_EQ(t.update({ cluster(10, 2, 0.6f), cluster(5, -1, 0.85f) }, kIdentity, kGround), 1);
}

TEST(CloudTracker, AWeakOrCoastingTrackIsGivenUpForAPersonInView)
{
  CloudScorerParameters p;
  CloudTracker t(p);
  EXPECT_EQ(t.update({ cluster(4, 0, 0.7f) }, kIdentity, kGround), 0);
  const std::uint32_t first = t.id();
  // its cluster fades below start_score (still matched) while a person stands farther in view
  for (int k = 0; k < p.switch_clouds - 1; ++k)
    EXPECT_EQ(t.update({ cluster(4, 0, 0.3f), cluster(8, 0, 0.9f) }, kIdentity, kGround), 0);
  EXPECT_EQ(t.update({ cluster(4, 0, 0.3f), cluster(8, 0, 0.9f) }, kIdentity, kGround), 1);
  EXPECT_NE(t.id(), first);
  // no better person: a gap of lost_clouds clouds is coasted through
  CloudTracker u(p);
  u.update({ cluster(4, 0, 0.7f) }, kIdentity, kGround);
  const std::uint32_t id = u.id();
  for (int k = 0; k < p.lost_clouds; ++k)
    EXPECT_EQ(u.update({}, kIdentity, kGround), -1);
  EXPECT_TRUE(u.hasTrack());
  EXPECT_EQ(u.update({ cluster(4, 0, 0.7f) }, kIdentity, kGround), 0);
  EXPECT_EQ(u.id(), id);
}

TEST(CloudTracker, APersonTheSensorDrivesPastAt1MetrePerCloudIsKeptFromTheSecondCloudOn)
{
  // a car at 10 m/s, a LiDAR at 10 Hz: a pedestrian standing at the kerb comes 1 m nearer per cloud,
  // beyond `gate` on the second cloud (the velocity is not known yet), then predicted; a
  // person-shaped post 1.5 m beside them and a weak one 2.2 m before them are never taken
  CloudScorerParameters p;
  CloudTracker t(p);
  ASSERT_LT(p.gate, 1.0f);
  std::uint32_t id = 0;
  for (int k = 0; k < 16; ++k)
  {
    const float x = 24.0f - static_cast<float>(k);
    const std::vector<ClusterScore> c = { cluster(x, 4.5f, 0.65f), cluster(x, 3.0f, 0.9f),
                                          cluster(x - 2.2f, 3.0f, 0.3f) };
    EXPECT_EQ(t.update(c, kIdentity, kGround), 1) << "cloud " << k;
    if (k == 0)
      id = t.id();
    EXPECT_EQ(t.id(), id) << "cloud " << k;
  }
}

TEST(CloudTracker, TheSecondSightingGivesTheWholeStepAsTheVelocity)
{
  // 1.8 m per cloud (a car at 18 m/s): half the step as the velocity would predict 0.9 m short
  CloudTracker t{ CloudScorerParameters() };
  EXPECT_EQ(t.update({ cluster(30, 2, 0.9f) }, kIdentity, kGround), 0);
  const std::uint32_t id = t.id();
  for (int k = 1; k < 8; ++k)
  {
    EXPECT_EQ(t.update({ cluster(30.0f - 1.8f * static_cast<float>(k), 2, 0.9f) }, kIdentity, kGround), 0)
        << "cloud " << k;
    EXPECT_EQ(t.id(), id);
  }
}

TEST(CloudTracker, BeyondTheGateOnlyALikelyPersonIsTakenForTheSecondSighting)
{
  CloudScorerParameters p;
  CloudTracker t(p);
  EXPECT_EQ(t.update({ cluster(20, 2, 0.9f) }, kIdentity, kGround), 0);
  const std::uint32_t id = t.id();
  // the person is not seen in the next cloud; a post (0.3 < start_score) stands 1.2 m away: not them
  EXPECT_EQ(t.update({ cluster(18.8f, 2, 0.3f) }, kIdentity, kGround), -1);
  EXPECT_EQ(t.id(), id);
  // two clouds on, 2.4 m nearer: within twice start_gate, taken, and the step per cloud is 1.2 m
  EXPECT_EQ(t.update({ cluster(17.6f, 2, 0.9f), cluster(18.8f, 2, 0.3f) }, kIdentity, kGround), 0);
  EXPECT_EQ(t.id(), id);
  EXPECT_EQ(t.update({ cluster(16.4f, 2, 0.9f), cluster(17.6f, 2.9f, 0.9f) }, kIdentity, kGround), 0);
  EXPECT_EQ(t.id(), id);
  // the gate grows once only: a track missed for two clouds is not taken 3 x start_gate away
  CloudTracker u(p);
  EXPECT_EQ(u.update({ cluster(20, 2, 0.9f) }, kIdentity, kGround), 0);
  EXPECT_EQ(u.update({}, kIdentity, kGround), -1);
  EXPECT_EQ(u.update({}, kIdentity, kGround), -1);
  EXPECT_EQ(u.update({ cluster(14.5f, 2, 0.9f) }, kIdentity, kGround), -1);
}
