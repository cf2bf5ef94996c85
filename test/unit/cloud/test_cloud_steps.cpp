// The point-cloud scorer's steps one by one (ground, clustering, splitting, features, visibility,
// calibration, file reading) on inputs the test makes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

#include "reliability_fusion/cloud/cloud_files.h"
#include "reliability_fusion/cloud/cloud_scorer.h"
#include "reliability_fusion/cloud/cluster_splitting.h"
#include "reliability_fusion/cloud/clustering.h"
#include "reliability_fusion/cloud/ground.h"
#include "reliability_fusion/cloud/person_features.h"
#include "reliability_fusion/cloud/synthetic_scene.h"
#include "reliability_fusion/cloud/visibility.h"

using namespace reliability_fusion;

namespace
{
GroundFrame flatGround(float max_range = 10.0f)
{
  GroundFrame g;
  g.found = true;
  g.offset = 1.7f;  // the sensor 1.7 m above z = -1.7
  g.cell = 1.0f;
  g.half = static_cast<int>(std::ceil(max_range / g.cell)) + 1;
  return g;
}

std::vector<Eigen::Vector3f> floorGrid(float max_range, float z_of_x_slope = 0.0f)
{
  std::vector<Eigen::Vector3f> pts;
  for (float x = -max_range; x <= max_range; x += 0.25f)
    for (float y = -max_range; y <= max_range; y += 0.25f)
      pts.emplace_back(x, y, -1.7f + z_of_x_slope * std::max(0.0f, x));
  return pts;
}
}  // namespace

TEST(Ground, LocalGroundFollowsASlopeAndIgnoresWhatStandsOnIt)
{
  GroundFrame g = flatGround();
  auto pts = floorGrid(10.0f, 0.1f);  // rising 0.1 m per metre ahead
  for (float z = 0.8f; z < 1.8f; z += 0.05f)
    pts.emplace_back(-6.0f, 0.5f, -1.7f + z);  // behind: an upper body with no ground under it in view
  for (float x = -6.5f; x < -5.0f; x += 0.25f)  // and no floor around it: a car's shadow
    for (float y = -0.5f; y < 1.5f; y += 0.25f)
      pts.erase(std::remove_if(pts.begin(), pts.end(), [&](const Eigen::Vector3f& q) {
                  return std::fabs(q.x() - x) < 1e-3f && std::fabs(q.y() - y) < 1e-3f;
                }),
                pts.end());
  estimateLocalGround(pts, 1.0f, 10.0f, 0.2f, g);
  ASSERT_EQ(g.local.size(), static_cast<std::size_t>((2 * g.half + 1) * (2 * g.half + 1)));
  EXPECT_NEAR(g.localGround(Eigen::Vector3f(0.5f, 0.0f, 0.0f)), 0.0f, 0.01f);
  EXPECT_NEAR(g.localGround(Eigen::Vector3f(8.5f, 0.0f, 0.0f)), 0.8f, 0.06f) << "the slope is followed";
  EXPECT_NEAR(g.height(Eigen::Vector3f(8.5f, 0.0f, -1.7f + 0.85f + 1.75f)), 1.75f, 0.08f);
  EXPECT_NEAR(g.localGround(Eigen::Vector3f(-6.0f, 0.5f, 0.0f)), 0.0f, 0.01f)
      << "a body's lowest point 0.8 m up is not the ground";
}

TEST(Ground, FindGroundOnAGeneratedScanAndAxes)
{
  SyntheticScene s;
  s.addPerson(5.0f, 0.0f);
  std::mt19937 rng(3);
  const auto pts = scanScene(s, LidarModel(), Eigen::Vector3f(0, 0, 1.7f), rng);
  CloudScorerParameters p;
  const GroundFrame g = findGround(pts, Eigen::Vector3f::Zero(), false, p);
  ASSERT_TRUE(g.found);
  EXPECT_FALSE(g.fallback);
  EXPECT_NEAR(g.up.z(), 1.0f, 1e-3f);
  EXPECT_NEAR(g.offset, 1.7f, 0.03f);
  EXPECT_NEAR(g.forward.x(), 1.0f, 1e-3f);
  EXPECT_NEAR(g.left.y(), 1.0f, 1e-3f);
  EXPECT_FALSE(g.local.empty());
  const Eigen::Vector4f plane = groundInInputFrame(g, Eigen::Isometry3f::Identity());
  EXPECT_NEAR(plane[3], 1.7f, 0.03f);
  // a table-top plane alone is not a floor: nothing but the floor below it is allowed
  std::vector<Eigen::Vector3f> table;
  for (float x = 1.0f; x < 3.0f; x += 0.05f)
    for (float y = -1.0f; y < 1.0f; y += 0.05f)
    {
      table.emplace_back(x, y, -0.9f);  // a table 0.8 m up
      table.emplace_back(x + 2.0f, y, -1.7f);  // the floor beyond it
    }
  GroundFrame t;
  ASSERT_TRUE(ransacGround(table, Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), p, t));
  EXPECT_NEAR(t.offset, 1.7f, 0.05f) << "the floor, not the table";
}

TEST(Clustering, GridComponentsSplitAtAGapOfMoreThanOneCell)
{
  GroundFrame g = flatGround();
  std::vector<Eigen::Vector3f> pts;
  for (int k = 0; k < 10; ++k)
  {
    pts.emplace_back(3.0f + 0.01f * k, 0.0f, 0.0f);
    pts.emplace_back(3.0f + 0.01f * k, 0.5f, 0.0f);  // 0.5 m aside: two cells of 0.2 m away
    pts.emplace_back(3.0f + 0.01f * k, 0.7f, 0.0f);  // touching the second
  }
  pts.emplace_back(6.0f, 6.0f, 0.0f);  // a lone point: below min_points
  const auto clusters = gridClusters(pts, Eigen::Vector3f::Zero(), g, 0.2f, 10.0f, 5, 1000);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0].size() + clusters[1].size(), 30u);
  EXPECT_TRUE(clusters[0].size() == 10u || clusters[1].size() == 10u);
}

TEST(Clustering, OffGroundPointsUseTheBandAndTheHeightLimit)
{
  GroundFrame g = flatGround();
  CloudScorerParameters p;
  const std::vector<Eigen::Vector3f> pts = { { 2, 0, -1.7f }, { 2, 0, -1.5f }, { 2, 0, 0.9f }, { 2, 0, 0.5f } };
  const OffGroundPoints o = offGroundPoints(pts, g, p);
  ASSERT_EQ(o.points.size(), 2u);  // 0.2 m and 2.2 m up; the floor and 2.6 m (above max_height) are not
  EXPECT_NEAR(o.heights[0], 0.2f, 1e-5f);
  EXPECT_NEAR(o.heights[1], 2.2f, 1e-5f);
}

TEST(Splitting, HeadPeaksNeedDistanceAndADip)
{
  CloudScorerParameters p;
  // two heads 0.6 m apart with shoulders 0.3 m lower between them
  const std::vector<float> two = { 1.4f, 1.7f, 1.75f, 1.7f, 1.45f, 1.4f, 1.45f, 1.7f, 1.8f, 1.7f, 1.4f };
  EXPECT_EQ(headPeaks(two, 0.1f, p), (std::vector<int>{ 2, 8 }));
  // the same without a dip: one wide top
  const std::vector<float> flat = { 1.7f, 1.72f, 1.75f, 1.74f, 1.73f, 1.72f, 1.73f, 1.74f, 1.76f, 1.7f };
  EXPECT_EQ(headPeaks(flat, 0.1f, p).size(), 1u);
  // lower than top_min: no head at all
  EXPECT_TRUE(headPeaks(std::vector<float>(8, 0.8f), 0.1f, p).empty());
}

// Points of people standing side by side across the sensor's view (y), 2.5 m ahead, with a
// little depth: a head 0.2 m wide at `head` and shoulders at 1.45 m out to 0.22 m from the centre.
OffGroundPoints peopleSideBySide(const std::vector<float>& centres, float head = 1.75f)
{
  OffGroundPoints o;
  for (float c : centres)
    for (float dy = -0.22f; dy <= 0.2201f; dy += 0.02f)
    {
      const float top = std::fabs(dy) <= 0.1f ? head : 1.45f;
      for (float h = 0.1f; h <= top + 1e-4f; h += 0.05f)
        for (float dx : { 0.0f, 0.1f })
        {
          o.points.emplace_back(2.5f + dx + 0.02f * dy, c + dy, h - 1.7f);
          o.heights.push_back(h);
        }
    }
  return o;
}

std::vector<ClusterIndices> splitAll(const OffGroundPoints& o)
{
  ClusterIndices all(o.points.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    all[i] = static_cast<int>(i);
  return splitAtHeadPeaks({ all }, o, flatGround(), CloudScorerParameters());
}

TEST(Splitting, AGroupIsSplitHeadByHeadAndASinglePersonIsNot)
{
  // four people shoulder to shoulder (0.45 m apart, 1.8 m across): the group splits at two heads
  // 0.9 m apart, each half again at its own heads, four parts of one person each
  const auto four = splitAll(peopleSideBySide({ -0.675f, -0.225f, 0.225f, 0.675f }));
  ASSERT_EQ(four.size(), 4u);
  const OffGroundPoints o = peopleSideBySide({ -0.675f, -0.225f, 0.225f, 0.675f });
  std::vector<float> centres;
  for (const auto& part : four)
  {
    float y = 0.0f;
    for (int i : part)
      y += o.points[static_cast<std::size_t>(i)].y();
    centres.push_back(y / static_cast<float>(part.size()));
  }
  std::sort(centres.begin(), centres.end());
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(centres[k], -0.675f + 0.45f * static_cast<float>(k), 0.1f) << "each part is one person (0.44 m wide)";
  // two people alone, as close, heads clear of the shoulders: two parts
  EXPECT_EQ(splitAll(peopleSideBySide({ -0.225f, 0.225f })).size(), 2u);
  // one person, narrower than split_extent: never split
  EXPECT_EQ(splitAll(peopleSideBySide({ 0.0f })).size(), 1u);
  // a group wider than a group (a hedge with bumps 2.7 m across): left whole
  EXPECT_EQ(splitAll(peopleSideBySide({ -1.125f, -0.675f, -0.225f, 0.225f, 0.675f, 1.125f })).size(), 1u);
}

TEST(PersonFeatures, BandExtentAndCalibration)
{
  EXPECT_FLOAT_EQ(band(0.5f, 0.2f, 0.6f, 0.3f), 1.0f);
  EXPECT_NEAR(band(0.75f, 0.2f, 0.6f, 0.3f), 0.5f, 1e-5f);
  EXPECT_FLOAT_EQ(band(2.0f, 0.2f, 0.6f, 0.3f), 0.0f);
  const std::vector<Eigen::Vector2f> rect = { { 0, 0 }, { 1.0f, 0 }, { 1.0f, 0.2f }, { 0, 0.2f } };
  EXPECT_NEAR(principalExtent(rect), 1.0f, 1e-4f);
  CloudScorerParameters p;
  float previous = 0.0f;
  for (float l = 0.0f; l <= 1.0f; l += 0.1f)
  {
    const float s = calibratedScore(l, p);
    EXPECT_GT(s, previous);
    EXPECT_LT(s, 1.0f);
    previous = s;
  }
  EXPECT_NEAR(calibratedScore(0.0f, p), 1.0f / (1.0f + std::exp(3.6f)), 1e-6f);
  EXPECT_NEAR(calibratedScore(1.0f, p), 1.0f / (1.0f + std::exp(-2.4f)), 1e-6f);
  p.calibration_slope = 100.0f;
  EXPECT_LT(calibratedScore(1.0f, p), 1.0f) << "the logit is clamped: never exactly 1";
}

TEST(PersonFeatures, AHiddenBottomAndACutTopAreNotHeldAgainstACluster)
{
  CloudScorerParameters p;
  ClusterScore c;
  c.top = 1.75f;
  c.bottom = 1.2f;  // only the upper body in view
  c.width = 0.45f;
  c.extent = 0.5f;
  c.torso = 0.4f;
  c.points = 60;
  const float open = personLikeness(c, p);
  c.hidden_below = 1.15f;
  const float hidden = personLikeness(c, p);
  EXPECT_LT(open, 0.05f);
  EXPECT_GT(hidden, 0.8f);
  ClusterScore near;  // a person 1.5 m from a low sensor: the head above the highest beam
  near.top = 0.9f;
  near.bottom = 0.1f;
  near.width = 0.45f;
  near.extent = 0.5f;
  near.torso = 0.4f;
  near.points = 200;
  const float cut_off = personLikeness(near, p);
  near.top_cut = true;
  EXPECT_GT(personLikeness(near, p), cut_off + 0.2f);
}

TEST(Visibility, ACarShadowsThePersonBehindIt)
{
  SyntheticScene s;
  s.addBox(8.0f, 0.0f, 1.8f, 4.0f, 1.4f);
  s.addPerson(12.0f, 0.0f);
  std::mt19937 rng(1);
  const auto pts = scanScene(s, LidarModel(), Eigen::Vector3f(0, 0, 1.7f), rng);
  CloudScorerParameters p;
  const GroundFrame g = findGround(pts, Eigen::Vector3f::Zero(), false, p);
  ASSERT_TRUE(g.found);
  const ViewLimits v = viewLimits(pts, g);
  EXPECT_NEAR(v.sensor_height, 1.7f, 0.05f);
  EXPECT_NEAR(v.min_elevation, -25.0f * static_cast<float>(M_PI) / 180.0f, 0.02f);  // the lowest beam
  // at 2 m the lowest beam passes 1.7 - 2 tan(25 deg) = 0.77 m up
  EXPECT_NEAR(rayHeight(v, v.min_elevation, 2.0f), 0.77f, 0.05f);
  const OffGroundPoints o = offGroundPoints(pts, g, p);
  ClusterIndices person;
  for (std::size_t i = 0; i < o.points.size(); ++i)
    if (o.points[i].x() > 11.5f)
      person.push_back(static_cast<int>(i));
  ASSERT_GT(person.size(), 20u);
  // the ray over the car's roof edge (8.9 m, 1.4 m) reaches 11.8 m at about 1.3 m
  EXPECT_NEAR(hiddenBelow(person, o, polarCoordinates(o, g), v), 1.3f, 0.15f);
  EXPECT_FALSE(v.top_edge) << "nothing but the person reaches the highest beam";
  EXPECT_FALSE(topCut(1.75f, 11.8f, v));
  ViewLimits edge = v;
  edge.top_edge = true;  // a view whose highest beam sees walls all around
  EXPECT_TRUE(topCut(rayHeight(edge, edge.max_elevation, 11.8f), 11.8f, edge));
}

TEST(CloudFiles, KittiAndNuscenesBinariesAreRead)
{
  const std::string kitti = ::testing::TempDir() + "rf_cloud.bin", nus = ::testing::TempDir() + "rf_cloud.pcd.bin";
  {
    std::ofstream k(kitti, std::ios::binary), n(nus, std::ios::binary);
    const float a[] = { 1, 2, 3, 0.5f, -4, 5, -6, 0.25f };      // x y z i, two points
    const float b[] = { 7, 8, 9, 0.5f, 31, -1, -2, -3, 1, 0 };  // x y z i ring, two points
    k.write(reinterpret_cast<const char*>(a), sizeof(a));
    n.write(reinterpret_cast<const char*>(b), sizeof(b));
  }
  EXPECT_EQ(cloudFormatFromName(kitti), "kitti");
  EXPECT_EQ(cloudFormatFromName(nus), "nuscenes");
  EXPECT_EQ(cloudFormatFromName("x.pcd"), "pcd");
  EXPECT_EQ(cloudFormatFromName("x.ply"), "");
  const auto k = readBinaryCloud(kitti, floatsPerPoint("kitti"));
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[1], Eigen::Vector3f(-4, 5, -6));
  const auto n = readBinaryCloud(nus, floatsPerPoint("nuscenes"));
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(n[1], Eigen::Vector3f(-1, -2, -3));
  EXPECT_THROW(readBinaryCloud(nus, 4), std::runtime_error) << "40 bytes are not whole 16-byte points";
  EXPECT_THROW(readBinaryCloud(::testing::TempDir() + "rf_missing.bin", 4), std::runtime_error);
  EXPECT_THROW(floatsPerPoint("ply"), std::invalid_argument);
  std::remove(kitti.c_str());
  std::remove(nus.c_str());
}

TEST(Ground, TheUpAxisOfACloudWithoutATransform)
{
  using reliability_fusion::inferUpAxis;
  std::vector<Eigen::Vector3f> camera, lidar;
  for (int i = 0; i < 200; ++i)
  {
    camera.emplace_back(0.01f * i - 1.0f, 0.005f * i - 0.5f, 1.0f + 0.02f * i);  // all in front along z
    lidar.emplace_back(0.05f * i - 5.0f, 1.0f, i % 2 ? 0.5f : -1.7f);            // the ground below
  }
  EXPECT_EQ(inferUpAxis("head_rgbd_sensor_rgb_frame", camera), "-y") << "what the sensor sees";
  EXPECT_EQ(inferUpAxis("camera_color_optical_frame", lidar), "-y") << "what the name says";
  EXPECT_EQ(inferUpAxis("velodyne", lidar), "z");
  EXPECT_EQ(inferUpAxis("velodyne", std::vector<Eigen::Vector3f>(camera.begin(), camera.begin() + 50)), "z")
      << "too few points to tell";
}
