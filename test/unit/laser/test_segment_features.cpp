// Segment features on ideal shapes with known geometry, and the calibrated leg logit ordering
// legs above chair legs, table legs and walls.
#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/laser/segment_features.h"
#include "reliability_fusion/laser/synthetic_scan.h"

using namespace reliability_fusion;

namespace
{
// The segment nearest to (x, y) in a noise-free scan of the scene (0.25-degree beams).
struct Seen
{
  Segment segment;
  SegmentFeatures features;
};

Seen seen(const PlanarScene& scene, float x, float y, float noise = 0.0f)
{
  LaserModel laser;
  laser.beams = 1081;
  laser.range_noise = noise;
  std::mt19937 rng(5);
  const PlanarScan s = scanPlanarScene(scene, laser, rng);
  const auto segments = segmentScan(s, SegmentationParameters());
  Seen best;
  float d = 1e9f;
  for (const auto& seg : segments)
  {
    const float e = (seg.centroid() - Eigen::Vector2f(x, y)).norm();
    if (e < d)
    {
      d = e;
      best.segment = seg;
    }
  }
  best.features = computeFeatures(best.segment, s.angle_increment);
  return best;
}
}  // namespace

TEST(SegmentFeatures, ALegIsAnArcOfItsRadius)
{
  PlanarScene scene;
  scene.circles.push_back({ Eigen::Vector2f(2.0f, 0.0f), 0.06f });
  const Seen leg = seen(scene, 2.0f, 0.0f);
  const SegmentFeatures& f = leg.features;
  EXPECT_NEAR(f.radius, 0.06f, 0.005f);
  EXPECT_LT(f.circularity, 0.002f);
  EXPECT_GT(f.linearity, 0.008f) << "an arc is not a line";
  EXPECT_NEAR(f.range, 1.96f, 0.03f) << "the visible half of the leg";
  EXPECT_NEAR(f.width, 0.103f, 0.005f) << "a little less than the diameter: the beams beside it graze it";
  EXPECT_NEAR(f.scaled_points, f.width, 0.02f) << "points * range * increment: the width covered";
  EXPECT_GT(f.bulge, 0.015f) << "it bulges towards the sensor";
  EXPECT_FLOAT_EQ(f.occlusion_min, 1.0f) << "free space on both sides";
}

TEST(SegmentFeatures, AWallIsALine)
{
  PlanarScene scene;
  scene.addWall({ 3.0f, -1.0f }, { 3.0f, 1.0f });
  const SegmentFeatures f = seen(scene, 3.0f, 0.0f).features;
  EXPECT_NEAR(f.width, 2.0f, 0.03f);
  EXPECT_LT(f.linearity, 1e-3f);
  EXPECT_FLOAT_EQ(f.radius, 2.0f) << "capped";
  EXPECT_NEAR(f.bulge, 0.0f, 1e-3f);
  EXPECT_NEAR(f.spread, 2.0f / std::sqrt(12.0f), 0.015f) << "about uniform points along 2 m";
}

TEST(SegmentFeatures, AnOccludedSegmentHasANearerNeighbour)
{
  PlanarScene scene;
  scene.addWall({ 3.0f, -1.0f }, { 3.0f, 1.0f });
  scene.circles.push_back({ Eigen::Vector2f(1.5f, 0.3f), 0.06f });  // in front of the wall's left part
  LaserModel laser;
  laser.beams = 1081;
  laser.range_noise = 0.0f;
  std::mt19937 rng(5);
  const PlanarScan s = scanPlanarScene(scene, laser, rng);
  const auto segments = segmentScan(s, SegmentationParameters());
  bool found = false;
  for (const auto& seg : segments)
  {
    const SegmentFeatures f = computeFeatures(seg, s.angle_increment);
    if (seg.centroid().x() > 2.5f && seg.centroid().y() < 0.0f)
    {
      // the right part of the wall ends at the leg's shadow: the neighbour there is nearer
      EXPECT_LT(f.occlusion_min, -1.0f + 1e-6f) << "clamped at -1 m";
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(SegmentFeatures, TermsAreClampedAndFinite)
{
  SegmentFeatures f;  // all zero: a degenerate segment
  const auto x = legFeatureVector(f);
  EXPECT_FLOAT_EQ(x[0], 1.0f);
  EXPECT_FLOAT_EQ(x[1], std::log(0.01f)) << "width clamped to 1 cm";
  for (float v : x)
    EXPECT_TRUE(std::isfinite(v));
}

TEST(SegmentFeatures, TheCalibratedModelPrefersLegsToFurnitureAndWalls)
{
  PlanarScene scene;
  scene.circles.push_back({ Eigen::Vector2f(2.0f, 0.0f), 0.06f });    // a leg
  scene.circles.push_back({ Eigen::Vector2f(2.0f, 1.0f), 0.015f });   // a chair leg
  scene.circles.push_back({ Eigen::Vector2f(2.0f, -1.0f), 0.25f });   // a bin
  scene.addWall({ 4.0f, -1.0f }, { 4.0f, 1.0f });                     // a wall
  const LegModel model = defaultLegModel();
  const float leg = legLogit(seen(scene, 2.0f, 0.0f, 0.01f).features, model);
  const float chair = legLogit(seen(scene, 2.0f, 1.0f, 0.01f).features, model);
  const float bin = legLogit(seen(scene, 2.0f, -1.0f, 0.01f).features, model);
  const float wall = legLogit(seen(scene, 4.0f, 0.0f, 0.01f).features, model);
  EXPECT_GT(leg, 1.0f) << "a leg: P(leg) above 0.73";
  EXPECT_LT(chair, leg - 1.0f);
  EXPECT_LT(bin, leg - 2.0f);
  EXPECT_LT(wall, -5.0f);
  EXPECT_GE(wall, -20.0f) << "clamped";
}
