// LaserScorer end to end: generated scans of a person walking among chairs, tables and walls,
// furniture passed by a driving robot, malformed scans, and a few real scans (leg_tracker's
// recordings, BSD-3: test/data/laser).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "reliability_fusion/laser/laser_scorer.h"
#include "reliability_fusion/laser/synthetic_scan.h"

using namespace reliability_fusion;

namespace
{
// A hallway with a chair, a table and a person walking towards the laser (7.5 Hz).
PlanarScan hallway(int k, std::mt19937& rng, int beams = 720, bool person = true)
{
  PlanarScene s;
  s.addWall({ -1, 3 }, { 8, 3 });
  s.addWall({ -1, -3 }, { 8, -3 });
  s.addChair(2.5f, -1.5f);
  s.addTable(5.0f, 1.8f);
  s.addChair(1.5f, 1.5f, 0.45f, 0.03f);  // thick chair legs
  if (person)
    s.addPerson(4.0f - 0.1f * k, -0.3f, static_cast<float>(M_PI), k % 4 < 2 ? 0.3f : -0.3f);
  LaserModel laser;
  laser.beams = beams;
  return scanPlanarScene(s, laser, rng, 0.1333 * k);
}

// score_scans' fixture format: stamp, angle_min, angle_max, angle_increment, range_min, range_max, mm...
std::vector<PlanarScan> readScans(const std::string& path)
{
  std::ifstream in(path);
  std::vector<PlanarScan> scans;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    std::stringstream cells(line);
    std::string cell;
    std::vector<std::string> v;
    while (std::getline(cells, cell, ','))
      v.push_back(cell);
    PlanarScan s;
    s.stamp = std::stod(v[0]);
    s.angle_min = std::stof(v[1]);
    s.angle_max = std::stof(v[2]);
    s.angle_increment = std::stof(v[3]);
    s.range_min = std::stof(v[4]);
    s.range_max = std::stof(v[5]);
    for (std::size_t i = 6; i < v.size(); ++i)
      s.ranges.push_back(v[i] == "inf" ? INFINITY : v[i] == "nan" ? NAN : std::stof(v[i]) / 1000.0f);
    scans.push_back(std::move(s));
  }
  return scans;
}
}  // namespace

TEST(LaserScorer, TheWalkingPersonIsTrackedNotTheFurniture)
{
  LaserScorer scorer{ LaserScorerParameters() };
  std::mt19937 rng(1);
  std::uint32_t id = 0;
  for (int k = 0; k < 20; ++k)
  {
    const LaserScore r = scorer.process(hallway(k, rng));
    EXPECT_EQ(r.segments.size(), r.features.size());
    EXPECT_EQ(r.segments.size(), r.leg_probability.size());
    if (k < 8)
      continue;  // the nearest chair first, the walker once confirmed and better (see the tracker's test)
    ASSERT_TRUE(r.detected) << k;
    if (k == 8)
      id = r.track_id;
    EXPECT_EQ(r.track_id, id) << k;
    EXPECT_NEAR(r.position.x(), 4.0f - 0.1f * k, 0.1f) << k;
    EXPECT_NEAR(r.position.y(), -0.3f, 0.1f);
    EXPECT_FLOAT_EQ(r.position.z(), 0.0f);
    EXPECT_GT(r.score, k < 15 ? 0.4f : 0.75f) << k << ": more of a person the longer it walks";
    EXPECT_LT(r.score, 0.95f) << "never saturated";
    EXPECT_NEAR(r.velocity.x(), -0.75f, 0.25f);
    EXPECT_TRUE(r.ego_motion.valid);
    EXPECT_LT(r.ego_motion.current_to_previous.translation().norm(), 0.01f) << "the laser stands still";
    // every other track (the chairs' and the table's legs) is no person (a chair whose legs the
    // walker hides and uncovers pairs up anew and seems to move 0.4 m for a scan: 0.49)
    for (const auto& t : r.tracks)
    {
      if (t.id != r.track_id && t.hits >= 3)
      {
        EXPECT_LT(t.score, 0.5f) << "track " << t.id << " at " << t.position.transpose();
      }
    }
  }
}

TEST(LaserScorer, APersonMissedForAScanIsStillReportedAtThePrediction)
{
  // the walker's legs are missed in scans 14 (one scan, 0.13 s) and 17-18 (0.27 s): within
  // hold_time (0.25 s) the person is reported, with its score, where the track predicts it;
  // beyond it, and with hold_time 0, the person is not detected
  for (const double hold : { 0.25, 0.0 })
  {
    LaserScorerParameters p;
    p.hold_time = hold;
    LaserScorer scorer(p);
    std::mt19937 rng(1);
    float last_score = 0.0f;
    for (int k = 0; k < 20; ++k)
    {
      const bool missed = k == 14 || k == 17 || k == 18;
      const LaserScore r = scorer.process(hallway(k, rng, 720, !missed));
      if (k < 10)
        continue;
      ASSERT_TRUE(r.has_track) << k;
      EXPECT_EQ(r.seen, !missed) << k;
      if (!missed)
      {
        ASSERT_TRUE(r.detected) << k;
        last_score = r.score;
        continue;
      }
      const bool held = hold > 0.0 && k != 18;
      EXPECT_EQ(r.detected, held) << k;
      EXPECT_FLOAT_EQ(r.score, held ? last_score : 0.0f) << k << ": the track's score, unchanged while unseen";
      EXPECT_NEAR(r.position.x(), 4.0f - 0.1f * k, 0.1f) << k << ": the prediction";
      EXPECT_NEAR(r.position.y(), -0.3f, 0.1f);
    }
  }
}

// Furniture more than 1.5 m beside the robot's path. (Passing closer, a chair's legs come in and
// out of view behind each other and a track may hop from its front legs to its back legs: a few
// scans can then score above 0.5; see docs/laser_scorer.md.)
TEST(LaserScorer, FurniturePassedByADrivingRobotIsNoPerson)
{
  LaserScorerParameters p;
  p.tracker.fov_min_deg = -180.0f;  // the whole scan: the furniture behind the robot too
  p.tracker.fov_max_deg = 180.0f;
  LaserScorer scorer(p);
  std::mt19937 rng(2);
  int reported = 0;
  for (int k = 0; k < 40; ++k)
  {
    // the robot drives along the hallway at 0.6 m/s and turns a little
    const float x = 0.08f * k, yaw = 0.01f * k;
    const Eigen::Isometry2f robot = Eigen::Translation2f(x, 0.1f * std::sin(0.2f * k)) * Eigen::Rotation2Df(yaw);
    const Eigen::Isometry2f to_laser = robot.inverse();
    PlanarScene room;
    room.addWall(to_laser * Eigen::Vector2f(-2, 3), to_laser * Eigen::Vector2f(12, 3));
    room.addWall(to_laser * Eigen::Vector2f(-2, -3), to_laser * Eigen::Vector2f(12, -3));
    room.addWall(to_laser * Eigen::Vector2f(12, -3), to_laser * Eigen::Vector2f(12, 3));
    for (const Eigen::Vector2f& c : { Eigen::Vector2f(3, -2.0f), Eigen::Vector2f(6, 1.8f), Eigen::Vector2f(9, -1.8f) })
      for (float dx : { -0.22f, 0.22f })
        for (float dy : { -0.22f, 0.22f })
          room.circles.push_back({ to_laser * Eigen::Vector2f(c.x() + dx, c.y() + dy), 0.03f });
    LaserModel laser;
    const LaserScore r = scorer.process(scanPlanarScene(room, laser, rng, 0.1333 * k));
    reported += r.detected && r.score > 0.5f ? 1 : 0;
    EXPECT_TRUE(k == 0 || r.ego_motion.valid) << k;
  }
  EXPECT_EQ(reported, 0);
}

TEST(LaserScorer, AMalformedScanIsRefusedAndChangesNothing)
{
  LaserScorer scorer{ LaserScorerParameters() }, control{ LaserScorerParameters() };
  std::mt19937 rng(3);
  std::vector<PlanarScan> scans;
  for (int k = 0; k < 14; ++k)
    scans.push_back(hallway(k, rng));
  for (int k = 0; k < 13; ++k)
  {
    scorer.process(scans[static_cast<std::size_t>(k)]);
    control.process(scans[static_cast<std::size_t>(k)]);
  }
  PlanarScan bad = scans[12];
  bad.stamp += 0.05;
  bad.intensities.assign(10, 1.0f);
  try
  {
    scorer.process(bad);
    ADD_FAILURE() << "accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_EQ(std::string(e.what()), "malformed scan: 10 intensities for 720 ranges");
  }
  const LaserScore r = scorer.process(scans[13]), c = control.process(scans[13]);
  EXPECT_TRUE(r.detected);
  EXPECT_EQ(r.track_id, c.track_id);
  EXPECT_FLOAT_EQ(r.score, c.score);
  EXPECT_FLOAT_EQ(r.position.x(), c.position.x());
}

TEST(LaserScorer, ABigScanIsScoredToo)
{
  LaserScorer scorer{ LaserScorerParameters() };
  std::mt19937 rng(4);
  LaserScore r;
  for (int k = 0; k < 15; ++k)
    r = scorer.process(hallway(k, rng, 1440));
  EXPECT_TRUE(r.detected);
  EXPECT_NEAR(r.position.x(), 4.0f - 1.4f, 0.1f);
}

TEST(LaserScorer, RealScansOfPeopleWalking)
{
  // positive_4: people walking in front of a laser; the labels cover +-15 degrees, 5 m
  const auto scans = readScans(std::string(LASER_TEST_DATA_DIR) + "/positive_4_scans.csv");
  ASSERT_EQ(scans.size(), 14u);
  std::vector<std::vector<Eigen::Vector2f>> legs(scans.size());
  std::ifstream in(std::string(LASER_TEST_DATA_DIR) + "/positive_4_scans_legs.csv");
  std::string line;
  while (std::getline(in, line))
  {
    int k;
    float x, y;
    if (std::sscanf(line.c_str(), "%d,%f,%f", &k, &x, &y) == 3)
      legs[static_cast<std::size_t>(k)].emplace_back(x, y);
  }
  LaserScorerParameters p;
  p.tracker.fov_min_deg = -15.0f;
  p.tracker.fov_max_deg = 15.0f;
  p.tracker.fov_range = 5.0f;
  LaserScorer scorer(p);
  int near = 0;
  for (std::size_t k = 0; k < scans.size(); ++k)
  {
    ASSERT_EQ(checkScan(scans[k]), "");
    const LaserScore r = scorer.process(scans[k]);
    if (!r.detected)
    {
      continue;
    }
    for (const auto& l : legs[k])
      if ((r.position.head<2>() - l).norm() <= 0.5f)
      {
        ++near;
        break;
      }
  }
  EXPECT_GE(near, 11) << "of 14: the first two confirm the track";
}

TEST(LaserScorer, RealScansOfAnEmptyRoomFromADrivingRobot)
{
  const auto scans = readScans(std::string(LASER_TEST_DATA_DIR) + "/negative_2_rear_scans.csv");
  ASSERT_EQ(scans.size(), 8u);
  LaserScorerParameters p;
  p.tracker.fov_min_deg = -180.0f;  // the whole scan
  p.tracker.fov_max_deg = 180.0f;
  LaserScorer scorer(p);
  for (const auto& s : scans)
  {
    const LaserScore r = scorer.process(s);
    EXPECT_TRUE(!r.detected || r.score < 0.5f) << "stamp " << std::fixed << s.stamp << " score " << r.score;
    EXPECT_GT(r.segments.size(), 10u);
  }
}

TEST(LaserScorer, BadParametersAreNamed)
{
  LaserScorerParameters p;
  p.segmentation.min_points = 0;
  EXPECT_THROW(LaserScorer{ p }, std::invalid_argument);
  p = LaserScorerParameters();
  p.model.pair_weights.clear();
  EXPECT_THROW(LaserScorer{ p }, std::invalid_argument);
  p = LaserScorerParameters();
  p.scan_matcher.iterations = 0;
  EXPECT_THROW(LaserScorer{ p }, std::invalid_argument);
  for (const double hold : { -0.1, 11.0, static_cast<double>(NAN) })
  {
    p = LaserScorerParameters();
    p.hold_time = hold;
    try
    {
      LaserScorer{ p };
      ADD_FAILURE() << "hold_time " << hold << " accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("hold_time"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("[0, 10]"), std::string::npos) << e.what();
    }
  }
}
