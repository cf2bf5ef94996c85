#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/camera/person_tracker.h"

using namespace reliability_fusion;

namespace
{
Detection det(double x, double y, double w, double h, double s = 0.9)
{
  return { cv::Rect2d(x, y, w, h), s, s, "test" };
}
}  // namespace

TEST(PersonTracker, StartsOnTheLargestConfidentBox)
{
  PersonTracker t;
  const auto u = t.update({ det(0, 0, 20, 40), det(100, 0, 50, 100), det(300, 0, 80, 160, 0.3) });
  EXPECT_TRUE(u.detected);
  EXPECT_EQ(u.track_id, 1u);
  EXPECT_EQ(u.index, 1);  // the 80x160 box is not confident enough
}

TEST(PersonTracker, VisibleAreaDecidesWhenAFrameIsGiven)
{
  PersonTracker t;
  // a body estimate reaching far below a 100 px tall frame vs a smaller box fully inside
  const auto u = t.update({ det(0, 60, 40, 400), det(100, 0, 30, 90) }, {}, cv::Size(200, 100));
  EXPECT_EQ(u.index, 1);
}

TEST(PersonTracker, PrefersTheDetectionContainingTheTarget)
{
  PersonTracker t;
  const auto u = t.update({ det(0, 0, 50, 100), det(100, 0, 20, 40) }, cv::Point2d(110, 20));
  EXPECT_EQ(u.index, 1);
  PersonTracker t2;
  const auto v = t2.update({ det(0, 0, 50, 100), det(100, 0, 20, 40) }, cv::Point2d(90, 50));  // in neither
  EXPECT_EQ(v.index, 1);  // nearest centre
}

TEST(PersonTracker, KeepsItsIdWhileThePersonWalks)
{
  PersonTracker t;
  std::uint32_t id = 0;
  for (int k = 0; k < 20; ++k)
  {
    // the person walks right by 6 px per frame; a distractor stays put
    const auto u = t.update({ det(400, 10, 30, 60), det(100 + 6 * k, 50, 40, 80) });
    ASSERT_TRUE(u.detected);
    if (k == 0)
      id = u.track_id;
    EXPECT_EQ(u.track_id, id) << "frame " << k;
    EXPECT_EQ(u.index, 1);  // never the distractor
  }
  // the prediction follows the walk at constant velocity
  const auto p = t.predicted();
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 100 + 6 * 20, 1.0);
}

TEST(PersonTracker, CoastsThenLosesTheTrackAndStartsANewOne)
{
  TrackerParameters params;
  params.lost_frames = 3;
  params.velocity_smoothing = 1.0;  // velocity = the last displacement exactly
  PersonTracker t(params);
  for (int k = 0; k < 5; ++k)
    t.update({ det(100 + 10 * k, 50, 40, 80) });
  for (int k = 0; k < 3; ++k)
  {
    const auto u = t.update({});
    EXPECT_FALSE(u.detected);
    EXPECT_TRUE(u.has_track);
    EXPECT_EQ(u.track_id, 1u);
    EXPECT_NEAR(u.box.x, 100 + 10 * (5 + k), 1.0);  // coasting on the prediction
  }
  const auto lost = t.update({});
  EXPECT_FALSE(lost.has_track);
  EXPECT_EQ(lost.track_id, 0u);
  const auto again = t.update({ det(0, 0, 40, 80) });
  EXPECT_TRUE(again.detected);
  EXPECT_EQ(again.track_id, 2u);
}

TEST(PersonTracker, ReacquiresWithinTheGateAfterAShortOcclusion)
{
  PersonTracker t;
  for (int k = 0; k < 5; ++k)
    t.update({ det(100 + 5 * k, 50, 40, 80) });
  t.update({});
  t.update({});
  const auto u = t.update({ det(100 + 5 * 7, 50, 40, 80), det(300, 50, 60, 120) });
  EXPECT_TRUE(u.detected);
  EXPECT_EQ(u.track_id, 1u);
  EXPECT_EQ(u.index, 0);  // not the bigger newcomer
}

TEST(PersonTracker, ANonFiniteTargetFallsBackToTheAreaRule)
{
  PersonTracker t;
  const auto u = t.update({ det(0, 0, 20, 40), det(100, 0, 50, 100) }, cv::Point2d(NAN, NAN));
  EXPECT_TRUE(u.detected);
  EXPECT_EQ(u.index, 1);
}
