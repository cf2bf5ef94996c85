// The synthetic 2-D laser: ray casting against walls and circles, misses, noise and dropouts.
#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/laser/synthetic_scan.h"

using namespace reliability_fusion;

TEST(SyntheticScan, AWallAheadIsAtItsDistanceOverTheCosine)
{
  PlanarScene scene;
  scene.addWall({ 2.0f, -5.0f }, { 2.0f, 5.0f });
  LaserModel laser;
  laser.beams = 181;
  laser.fov_deg = 180.0f;
  laser.range_noise = 0.0f;
  std::mt19937 rng(1);
  const PlanarScan s = scanPlanarScene(scene, laser, rng, 12.5);
  EXPECT_DOUBLE_EQ(s.stamp, 12.5);
  ASSERT_EQ(s.ranges.size(), 181u);
  EXPECT_NEAR(s.angle_increment, M_PI / 180.0, 1e-6);
  EXPECT_EQ(checkScan(s), "");
  for (std::size_t i : { 90u, 60u, 120u, 30u })
  {
    const float a = s.angle(i);
    EXPECT_NEAR(s.ranges[i], 2.0f / std::cos(a), 1e-4f) << i;
  }
  EXPECT_TRUE(std::isinf(s.ranges[0])) << "-90 degrees runs along the wall: no return (+inf, REP 117)";
}

TEST(SyntheticScan, ALegIsSeenFromTheFrontAtItsDistanceLessItsRadius)
{
  PlanarScene scene;
  scene.circles.push_back({ Eigen::Vector2f(3.0f, 0.0f), 0.06f });
  LaserModel laser;
  laser.beams = 721;
  laser.fov_deg = 180.0f;
  laser.range_noise = 0.0f;
  std::mt19937 rng(1);
  const PlanarScan s = scanPlanarScene(scene, laser, rng);
  EXPECT_NEAR(s.ranges[360], 2.94f, 1e-4f);
  int hits = 0;
  for (float r : s.ranges)
    hits += std::isfinite(r) ? 1 : 0;
  // 0.12 m across at 3 m: 2.29 degrees, 0.25-degree beams
  EXPECT_GE(hits, 8);
  EXPECT_LE(hits, 10);
}

TEST(SyntheticScan, PeopleChairsAndTablesAreCirclesWhereTheySay)
{
  PlanarScene scene;
  scene.addPerson(2.0f, 1.0f, 0.0f, 0.3f);
  ASSERT_EQ(scene.circles.size(), 2u);
  EXPECT_NEAR((scene.circles[0].centre - scene.circles[1].centre).norm(), std::hypot(0.2f, 0.3f), 1e-5f);
  EXPECT_NEAR(0.5f * (scene.circles[0].centre + scene.circles[1].centre).x(), 2.0f, 1e-5f);
  scene.addChair(0.0f, 0.0f);
  scene.addTable(5.0f, 5.0f, 1.2f, 0.8f);
  ASSERT_EQ(scene.circles.size(), 10u);
  EXPECT_FLOAT_EQ(scene.circles[2].radius, 0.015f);
  EXPECT_NEAR(scene.circles[9].centre.x(), 5.6f, 1e-5f);
  EXPECT_NEAR(scene.circles[9].centre.y(), 5.4f, 1e-5f);
  scene.addBox(0.0f, 0.0f, 1.0f, 1.0f);
  EXPECT_EQ(scene.walls.size(), 4u);
}

TEST(SyntheticScan, NoiseAndDropoutsAreSeeded)
{
  PlanarScene scene;
  scene.addWall({ 3.0f, -10.0f }, { 3.0f, 10.0f });
  LaserModel laser;
  laser.fov_deg = 90.0f;
  laser.range_noise = 0.02f;
  laser.dropout = 0.1f;
  std::mt19937 a(7), b(7);
  const PlanarScan s = scanPlanarScene(scene, laser, a), t = scanPlanarScene(scene, laser, b);
  int lost = 0;
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < s.ranges.size(); ++i)
  {
    EXPECT_TRUE((std::isnan(s.ranges[i]) && std::isnan(t.ranges[i])) || s.ranges[i] == t.ranges[i]);
    if (std::isnan(s.ranges[i]))
    {
      ++lost;
      continue;
    }
    const double e = s.ranges[i] - 3.0 / std::cos(s.angle(i));
    sum += e;
    sum2 += e * e;
    ++n;
  }
  EXPECT_NEAR(static_cast<double>(lost) / s.ranges.size(), 0.1, 0.04);
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.004);
}
