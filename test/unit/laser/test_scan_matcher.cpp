// The scan matcher recovers the laser's own motion between two scans of a room.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "reliability_fusion/laser/scan_matcher.h"
#include "reliability_fusion/laser/scan_segmentation.h"
#include "reliability_fusion/laser/synthetic_scan.h"

using namespace reliability_fusion;

namespace
{
// A room with furniture, seen from the laser at `pose` (the room's frame).
std::vector<Eigen::Vector2f> view(const Eigen::Isometry2f& pose, unsigned seed)
{
  PlanarScene room;
  const Eigen::Vector2f corners[4] = { { -3, -4 }, { 8, -4 }, { 8, 5 }, { -3, 5 } };
  std::vector<PlanarScene::Wall> walls;
  for (int i = 0; i < 4; ++i)
    walls.push_back({ corners[i], corners[(i + 1) % 4] });
  walls.push_back({ { 4, 2 }, { 6, 2 } });  // a shelf
  PlanarScene::Circle furniture[] = { { { 2.5f, -1.5f }, 0.2f }, { { 5.0f, -2.5f }, 0.05f }, { { 1.0f, 3.0f }, 0.3f } };
  // the scene in the laser's frame
  const Eigen::Isometry2f to_laser = pose.inverse();
  for (const auto& w : walls)
    room.walls.push_back({ to_laser * w.a, to_laser * w.b });
  for (const auto& c : furniture)
    room.circles.push_back({ to_laser * c.centre, c.radius });
  LaserModel laser;
  laser.fov_deg = 360.0f;
  laser.beams = 1440;
  std::mt19937 rng(seed);
  std::vector<Eigen::Vector2f> points;
  for (const auto& s : segmentScan(scanPlanarScene(room, laser, rng), SegmentationParameters()))
    points.insert(points.end(), s.points.begin(), s.points.end());
  return points;
}

Eigen::Isometry2f pose(float x, float y, float deg)
{
  return Eigen::Translation2f(x, y) * Eigen::Rotation2Df(deg * static_cast<float>(M_PI) / 180.0f);
}
}  // namespace

TEST(ScanMatcher, TheFirstScanHasNoMotion)
{
  ScanMatcher m{ ScanMatcherParameters() };
  EXPECT_FALSE(m.match(view(pose(0, 0, 0), 1)).valid);
}

TEST(ScanMatcher, ADriveAndATurnAreRecovered)
{
  ScanMatcher m{ ScanMatcherParameters() };
  const Eigen::Isometry2f a = pose(0.0f, 0.0f, 0.0f), b = pose(0.12f, 0.03f, 4.0f);
  m.match(view(a, 1));
  const ScanMotion motion = m.match(view(b, 2));
  ASSERT_TRUE(motion.valid);
  // current_to_previous maps b's frame into a's: a^-1 b
  const Eigen::Isometry2f truth = a.inverse() * b;
  EXPECT_NEAR(motion.current_to_previous.translation().x(), truth.translation().x(), 0.01f);
  EXPECT_NEAR(motion.current_to_previous.translation().y(), truth.translation().y(), 0.01f);
  EXPECT_NEAR(Eigen::Rotation2Df(motion.current_to_previous.linear()).angle() * 180.0f / M_PI, 4.0f, 0.3f);
  EXPECT_LT(motion.rms, 0.03f) << "range noise 0.01 m";
  EXPECT_GT(motion.pairs, 200);
}

TEST(ScanMatcher, StandingStillIsNoMotion)
{
  ScanMatcher m{ ScanMatcherParameters() };
  m.match(view(pose(1, 1, 30), 1));
  const ScanMotion motion = m.match(view(pose(1, 1, 30), 2));
  ASSERT_TRUE(motion.valid);
  EXPECT_LT(motion.current_to_previous.translation().norm(), 0.005f);
}

TEST(ScanMatcher, TooFewPointsGiveNoEstimate)
{
  ScanMatcher m{ ScanMatcherParameters() };
  m.match(view(pose(0, 0, 0), 1));
  const std::vector<Eigen::Vector2f> few = { { 1, 0 }, { 1, 0.1f } };
  EXPECT_FALSE(m.match(few).valid);
  ScanMatcherParameters bad;
  bad.min_distance = 2.0f * bad.max_distance;
  EXPECT_THROW(ScanMatcher{ bad }, std::invalid_argument);
}
