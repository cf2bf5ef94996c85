#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/cloud/synthetic_scene.h"

using namespace reliability_fusion;

TEST(SyntheticScene, RaysHitTheFloorAtTheSensorHeight)
{
  SyntheticScene scene;
  LidarModel lidar;
  lidar.beams = 1;
  lidar.min_elevation_deg = lidar.max_elevation_deg = -90.0f;  // straight down
  lidar.azimuth_steps = 4;
  lidar.range_noise = 0.0f;
  std::mt19937 rng(1);
  const auto pts = scanScene(scene, lidar, Eigen::Vector3f(0, 0, 1.7f), rng);
  ASSERT_EQ(pts.size(), 4u);
  for (const auto& p : pts)
    EXPECT_NEAR(p.z(), -1.7f, 1e-5f);  // sensor frame: the ground is 1.7 m below
}

TEST(SyntheticScene, APersonIsHitWhereItStands)
{
  SyntheticScene scene;
  scene.floor = false;
  scene.addPerson(5.0f, 0.0f);
  LidarModel lidar;
  lidar.range_noise = 0.0f;
  std::mt19937 rng(1);
  const auto pts = scanScene(scene, lidar, Eigen::Vector3f(0, 0, 1.0f), rng);
  ASSERT_GT(pts.size(), 50u);
  for (const auto& p : pts)
  {
    const Eigen::Vector3f w = p + Eigen::Vector3f(0, 0, 1.0f);
    EXPECT_GT(w.x(), 4.5f);
    EXPECT_LT(w.x(), 5.3f);
    EXPECT_LT(std::fabs(w.y()), 0.35f);
    EXPECT_GE(w.z(), -1e-4f);
    EXPECT_LE(w.z(), 1.76f);
  }
}

TEST(SyntheticScene, OrganizedScansKeepMissesAsNaN)
{
  SyntheticScene scene;
  scene.floor = false;
  scene.addPole(3.0f, 0.0f);
  LidarModel lidar;
  lidar.beams = 8;
  lidar.azimuth_steps = 90;
  std::mt19937 rng(1);
  const auto pts = scanScene(scene, lidar, Eigen::Vector3f(0, 0, 1.0f), rng, true);
  ASSERT_EQ(pts.size(), 8u * 90u);
  std::size_t finite = 0;
  for (const auto& p : pts)
    finite += p.allFinite() ? 1 : 0;
  EXPECT_GT(finite, 0u);
  EXPECT_LT(finite, pts.size());
}

TEST(SyntheticScene, DropoutThinsTheScan)
{
  SyntheticScene scene;
  LidarModel lidar;
  lidar.beams = 16;
  std::mt19937 a(1), b(1);
  const auto full = scanScene(scene, lidar, Eigen::Vector3f(0, 0, 1.0f), a);
  lidar.dropout = 0.5f;
  const auto thin = scanScene(scene, lidar, Eigen::Vector3f(0, 0, 1.0f), b);
  EXPECT_NEAR(static_cast<double>(thin.size()) / full.size(), 0.5, 0.05);
}
