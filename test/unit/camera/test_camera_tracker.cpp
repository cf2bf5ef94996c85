#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/camera/camera_tracker.h"

using namespace reliability_fusion;

namespace
{
Detection det(double x, double y, double w, double h, double s = 0.9)
{
  return { cv::Rect2d(x, y, w, h), s, s, "test" };
}
}  // namespace

TEST(CameraTracker, StartsOnTheLargestConfidentBox)
{
  CameraTracker t;
  const auto u = t.update({ det(0, 0, 20, 40), det(100, 0, 50, 100), det(300, 0, 80, 160, 0.3) });
  EXPECT_TRUE(u.detected);
  EXPECT_EQ(u.track_id, 1u);
  EXPECT_EQ(u.index, 1);  // the 80x160 box is not confident enough
}

TEST(CameraTracker, VisibleAreaDecidesWhenAFrameIsGiven)
{
  CameraTracker t;
  // a body estimate reaching far below a 100 px tall frame vs a smaller box fully inside
  const auto u = t.update({ det(0, 60, 40, 400), det(100, 0, 30, 90) }, {}, cv::Size(200, 100));
  EXPECT_EQ(u.index, 1);
}

TEST(CameraTracker, PrefersTheDetectionContainingTheTarget)
{
  CameraTracker t;
  const auto u = t.update({ det(0, 0, 50, 100), det(100, 0, 20, 40) }, cv::Point2d(110, 20));
  EXPECT_EQ(u.index, 1);
  CameraTracker t2;
  const auto v = t2.update({ det(0, 0, 50, 100), det(100, 0, 20, 40) }, cv::Point2d(90, 50));  // in neither
  EXPECT_EQ(v.index, 1);  // nearest centre
}

TEST(CameraTracker, KeepsItsIdWhileThePersonWalks)
{
  CameraTracker t;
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

TEST(CameraTracker, CoastsThenLosesTheTrackAndStartsANewOne)
{
  CameraTrackerParameters params;
  params.lost_frames = 3;
  params.velocity_smoothing = 1.0;  // velocity = the last displacement exactly
  CameraTracker t(params);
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

TEST(CameraTracker, ReacquiresWithinTheGateAfterAShortOcclusion)
{
  CameraTracker t;
  for (int k = 0; k < 5; ++k)
    t.update({ det(100 + 5 * k, 50, 40, 80) });
  t.update({});
  t.update({});
  const auto u = t.update({ det(100 + 5 * 7, 50, 40, 80), det(300, 50, 60, 120) });
  EXPECT_TRUE(u.detected);
  EXPECT_EQ(u.track_id, 1u);
  EXPECT_EQ(u.index, 0);  // not the bigger newcomer
}

TEST(CameraTracker, ANonFiniteTargetFallsBackToTheAreaRule)
{
  CameraTracker t;
  const auto u = t.update({ det(0, 0, 20, 40), det(100, 0, 50, 100) }, cv::Point2d(NAN, NAN));
  EXPECT_TRUE(u.detected);
  EXPECT_EQ(u.index, 1);
}

TEST(CameraTracker, AnEarlierFramesScanIsShiftedByTheTracksMotionBeforeItIsMatched)
{
  // The whole-frame scan ran on the frame where the track was at x = 100 and saw the person at
  // (104, 52); three frames later (walking 10 px a frame, then one miss) it is merged.
  CameraTracker t;
  t.update({ det(100, 50, 40, 100) });
  const cv::Point2d at_scan(100 + 20, 50 + 50);  // the track's box centre in the scanned frame
  for (int k = 1; k <= 3; ++k)
    t.update({ det(100 + 10 * k, 50, 40, 100) });  // velocity 5, 7.5, 8.75 (smoothing 0.5)
  const auto coasting = t.update({});
  ASSERT_EQ(t.missed(), 1);
  EXPECT_NEAR(coasting.box.x, 138.75, 1e-9);
  const std::vector<Detection> scan{ det(104, 52, 40, 100), det(400, 50, 40, 100) };
  const cv::Point2d motion = cv::Point2d(t.box().x + 20, t.box().y + 50) - at_scan;  // (38.75, 0)
  {
    CameraTracker unshifted = t;  // without the shift the scan's box overlaps by IoU 0.07: no match
    EXPECT_EQ(unshifted.merge(scan, cv::Point2d(0, 0)), -1);
    EXPECT_EQ(unshifted.missed(), 1);
  }
  EXPECT_EQ(t.merge(scan, motion), 0);
  EXPECT_EQ(t.missed(), 0) << "the coasting track is re-anchored";
  EXPECT_EQ(t.trackId(), 1u);
  EXPECT_NEAR(t.box().x, 142.75, 1e-9);
  EXPECT_NEAR(t.box().y, 52.0, 1e-9);
  // the next frame continues from there (velocity kept: 8.75 px a frame)
  const auto next = t.update({ det(152, 52, 40, 100) });
  EXPECT_TRUE(next.detected);
  EXPECT_EQ(next.track_id, 1u);
}

TEST(CameraTracker, AMergedScanLeavesAMatchedTrackAndStartsOneWhenThereIsNone)
{
  CameraTracker t;
  t.update({ det(100, 50, 40, 100) });
  t.update({ det(102, 50, 40, 100) });
  const cv::Rect2d before = t.box();
  EXPECT_EQ(t.merge({ det(99, 51, 40, 100) }, cv::Point2d(2, 0)), 0);
  EXPECT_EQ(t.box(), before) << "this frame's region search is newer than the scan";
  CameraTracker empty;
  EXPECT_EQ(empty.merge({ det(0, 0, 20, 40), det(200, 0, 50, 100), det(300, 0, 80, 160, 0.3) }, cv::Point2d(5, 0)), 1);
  EXPECT_TRUE(empty.hasTrack());
  EXPECT_EQ(empty.trackId(), 1u);
  EXPECT_NEAR(empty.box().x, 205.0, 1e-9);  // shifted like every box of the scan
  EXPECT_EQ(CameraTracker().merge({ det(0, 0, 20, 40, 0.3) }, cv::Point2d(0, 0)), -1) << "not confident enough";
}

TEST(CameraTracker, ATrackStartedFromAnOldScanIsReacquiredNearby)
{
  // The scan saw the person at x = 100 many frames ago; now the region search finds them at
  // x = 130 (IoU 0.14 with the scan's box): re-acquired once, by distance.
  CameraTracker t;
  ASSERT_EQ(t.merge({ det(100, 50, 40, 100) }, cv::Point2d(0, 0)), 0);
  const auto u = t.update({ det(300, 50, 40, 100), det(130, 55, 44, 96) });
  EXPECT_TRUE(u.detected);
  EXPECT_EQ(u.track_id, 1u);
  EXPECT_EQ(u.index, 1);
  EXPECT_NEAR(t.predicted()->x, 130.0, 1e-9) << "no velocity from the old scan's box";
  // only once: the next frame needs the IoU gate again
  const auto v = t.update({ det(175, 55, 44, 96) });
  EXPECT_FALSE(v.detected);
  // a track of consecutive frames is never re-acquired by distance; nor a box of another size
  CameraTracker framed;
  framed.update({ det(100, 50, 40, 100) });
  EXPECT_FALSE(framed.update({ det(130, 55, 44, 96) }).detected);
  CameraTracker sized;
  sized.merge({ det(100, 50, 40, 100) }, cv::Point2d(0, 0));
  EXPECT_FALSE(sized.update({ det(110, 50, 80, 200) }).detected) << "twice the height: another person";
}
