// Jump-distance segmentation on scans the test builds beam by beam and on ray-cast scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "reliability_fusion/laser/scan_segmentation.h"
#include "reliability_fusion/laser/synthetic_scan.h"

using namespace reliability_fusion;

namespace
{
constexpr float kInf = std::numeric_limits<float>::infinity();

// A 1-degree scan over [-90, 90] degrees with all ranges `r`.
PlanarScan flat(float r)
{
  PlanarScan s;
  s.angle_increment = static_cast<float>(M_PI / 180.0);
  s.angle_min = static_cast<float>(-M_PI / 2);
  s.angle_max = static_cast<float>(M_PI / 2);
  s.range_min = 0.05f;
  s.range_max = 20.0f;
  s.ranges.assign(181, r);
  return s;
}
}  // namespace

TEST(ScanSegmentation, AJumpInRangeStartsANewSegment)
{
  PlanarScan s = flat(kInf);
  for (int i = 80; i < 90; ++i)
    s.ranges[static_cast<std::size_t>(i)] = 2.0f;  // an object 2 m away ...
  for (int i = 90; i < 100; ++i)
    s.ranges[static_cast<std::size_t>(i)] = 2.5f;  // ... in front of one 0.5 m behind it
  const auto segments = segmentScan(s, SegmentationParameters());
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[0].first_beam, 80);
  EXPECT_EQ(segments[0].last_beam, 89);
  EXPECT_EQ(segments[1].first_beam, 90);
  EXPECT_EQ(segments[1].last_beam, 99);
  EXPECT_EQ(segments[0].points.size(), 10u);
  EXPECT_TRUE(std::isinf(segments[0].range_before)) << "free space before it";
  EXPECT_FLOAT_EQ(segments[0].range_after, 2.5f);
  EXPECT_FLOAT_EQ(segments[1].range_before, 2.0f);
  EXPECT_NEAR(segments[0].centroid().norm(), 2.0f, 0.01f);
}

TEST(ScanSegmentation, FarSurfacesStayWholeWhereBeamsSpreadApart)
{
  // At 10 m, 1-degree beams are 0.175 m apart: more than jump_distance (0.13 m), less than
  // jump_beams (3) beam spacings.
  PlanarScan s = flat(kInf);
  for (int i = 60; i < 120; ++i)
    s.ranges[static_cast<std::size_t>(i)] = 9.5f;
  SegmentationParameters p;
  EXPECT_EQ(segmentScan(s, p).size(), 1u);
  p.jump_beams = 0.0f;
  EXPECT_EQ(segmentScan(s, p).size(), 0u) << "every point alone: below min_points";
}

TEST(ScanSegmentation, OneLostBeamIsBridgedTwoAreNot)
{
  PlanarScan s = flat(kInf);
  for (int i = 50; i < 70; ++i)
    s.ranges[static_cast<std::size_t>(i)] = 3.0f;
  s.ranges[60] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(segmentScan(s, SegmentationParameters()).size(), 1u);
  s.ranges[61] = std::numeric_limits<float>::quiet_NaN();
  const auto two = segmentScan(s, SegmentationParameters());
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].last_beam, 59);
  EXPECT_EQ(two[1].first_beam, 62);
}

TEST(ScanSegmentation, TheRegionOfInterestAndTheSmallestSegment)
{
  PlanarScan s = flat(kInf);
  for (int i = 10; i < 20; ++i)
    s.ranges[static_cast<std::size_t>(i)] = 0.2f;  // the robot's own bumper
  for (int i = 40; i < 42; ++i)
    s.ranges[static_cast<std::size_t>(i)] = 4.0f;  // two points: noise
  for (int i = 100; i < 110; ++i)
    s.ranges[static_cast<std::size_t>(i)] = 12.0f;  // beyond max_range
  const auto segments = segmentScan(s, SegmentationParameters());
  EXPECT_TRUE(segments.empty());
  SegmentationParameters p;
  p.min_range = 0.1f;
  p.max_range = 15.0f;
  p.min_points = 2;
  EXPECT_EQ(segmentScan(s, p).size(), 3u);
}

TEST(ScanSegmentation, TwoLegsAndAWallOfARayCastScene)
{
  PlanarScene scene;
  scene.addPerson(2.0f, 0.0f, 0.0f, 0.0f, 0.06f, 0.3f);  // facing the laser: legs at y = -0.15 and 0.15
  scene.addWall({ 4.0f, -3.0f }, { 4.0f, 3.0f });
  LaserModel laser;
  laser.range_noise = 0.0f;
  std::mt19937 rng(3);
  const auto segments = segmentScan(scanPlanarScene(scene, laser, rng), SegmentationParameters());
  ASSERT_EQ(segments.size(), 5u) << "wall, leg, the wall between the legs' shadows, leg, wall";
  int legs = 0;
  for (const auto& seg : segments)
    if (seg.centroid().x() < 3.0f)
    {
      ++legs;
      EXPECT_NEAR(std::fabs(seg.centroid().y()), 0.15f, 0.01f);
      EXPECT_GT(seg.range_before, 3.9f) << "the wall behind it";
      EXPECT_GT(seg.range_after, 3.9f);
    }
  EXPECT_EQ(legs, 2);
}

TEST(ScanSegmentation, BadParametersAreNamed)
{
  SegmentationParameters p;
  p.jump_distance = 0.0f;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  try
  {
    p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("jump_distance"), std::string::npos);
  }
  p = SegmentationParameters();
  p.max_range = p.min_range;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = SegmentationParameters();
  p.max_gap_beams = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_NO_THROW(SegmentationParameters().validate());
}
