// CloudScorer on scenes made by the test: a floor, walls, people and distractors of person-like
// size but the wrong shape, scanned as a LiDAR would.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "reliability_fusion/cloud/cloud_scorer.h"
#include "reliability_fusion/cloud/synthetic_scene.h"

using namespace reliability_fusion;

namespace
{
const Eigen::Vector3f kSensor(0, 0, 1.7f);  // a LiDAR 1.7 m above the ground

std::vector<Eigen::Vector3f> scan(const SyntheticScene& s, const LidarModel& l = LidarModel(), unsigned seed = 1,
                                  const Eigen::Vector3f& sensor = kSensor)
{
  std::mt19937 rng(seed);
  return scanScene(s, l, sensor, rng);
}

const ClusterScore* clusterNear(const CloudScore& r, float x, float y)
{
  const ClusterScore* best = nullptr;
  float d = 0.6f;
  for (const auto& c : r.clusters)
  {
    const float e = std::hypot(c.centroid.x() - x, c.centroid.y() - y);
    if (e < d)
    {
      d = e;
      best = &c;
    }
  }
  return best;
}
}  // namespace

TEST(CloudScorer, ThePersonScoresAboveEveryDistractor)
{
  SyntheticScene s;
  s.wall_y = 3.0f;
  s.addPerson(5.0f, 0.5f);
  s.addPole(4.0f, -1.5f);                  // person-tall, far too thin, no head
  s.addBox(7.0f, 1.5f, 0.5f, 0.5f, 1.2f);  // person-wide, does not narrow at the top
  s.addBlob(3.0f, -2.0f);                  // chair height
  CloudScorer scorer{ CloudScorerParameters() };
  const CloudScore r = scorer.process(scan(s));
  ASSERT_TRUE(r.ground_found);
  // ground z = -1.7 in the sensor frame: n = (0, 0, 1), d = 1.7
  EXPECT_NEAR(r.ground[2], 1.0f, 1e-3f);
  EXPECT_NEAR(r.ground[3], 1.7f, 0.03f);
  const ClusterScore* person = clusterNear(r, 5.0f, 0.5f);
  const ClusterScore* pole = clusterNear(r, 4.0f, -1.5f);
  const ClusterScore* box = clusterNear(r, 7.0f, 1.5f);
  const ClusterScore* blob = clusterNear(r, 3.0f, -2.0f);
  ASSERT_TRUE(person && pole && box && blob);
  EXPECT_GT(person->score, 0.8f);
  EXPECT_NEAR(person->top, 1.75f, 0.1f);
  EXPECT_LT(person->bottom, 0.3f);
  for (const ClusterScore* d : { pole, box, blob })
    EXPECT_LT(d->score, 0.5f * person->score) << "distractor at " << d->centroid.transpose();
  for (const auto& c : r.clusters)
  {
    if (&c != person)
    {
      EXPECT_LT(c.score, person->score);
    }
  }
  // the tracked person is the person
  EXPECT_TRUE(r.detected);
  EXPECT_NEAR(r.position.x(), 5.0f, 0.2f);
  EXPECT_NEAR(r.position.y(), 0.5f, 0.2f);
  EXPECT_EQ(r.points, person->points);
}

TEST(CloudScorer, TheScoreFallsWithRangeAsTheClusterThins)
{
  LidarModel sparse;  // a 16-beam LiDAR: people thin out quickly with range
  sparse.beams = 16;
  sparse.min_elevation_deg = -15.0f;
  sparse.max_elevation_deg = 15.0f;
  sparse.azimuth_steps = 900;
  float previous = 2.0f;
  int previous_points = 1 << 30;
  for (float x : { 6.0f, 8.0f, 10.0f, 12.0f, 14.0f })  // from 6 m the 16-beam fan covers the whole body
  {
    SyntheticScene s;
    s.addPerson(x, 0.0f);
    CloudScorer scorer{ CloudScorerParameters() };
    const CloudScore r = scorer.process(scan(s, sparse));
    const ClusterScore* c = clusterNear(r, x, 0.0f);
    const float score = c ? c->score : 0.0f;
    const int points = c ? c->points : 0;
    EXPECT_LE(score, previous + 1e-6f) << "at " << x << " m";
    EXPECT_LE(points, previous_points) << "at " << x << " m";  // (the voxel grid keeps some equal)
    previous = score;
    previous_points = points;
  }
  EXPECT_LT(previous, 0.5f) << "a person 14 m away seen by 16 beams is not reliable";
}

TEST(CloudScorer, TheTrackKeepsItsIdAndIsReacquiredAfterAnOcclusion)
{
  CloudScorer scorer{ CloudScorerParameters() };
  std::uint32_t id = 0;
  for (int k = 0; k < 12; ++k)
  {
    SyntheticScene s;
    s.addPole(8.0f, -2.0f);
    if (k < 6 || k > 7)  // frames 6 and 7: hidden
      s.addPerson(8.0f - 0.2f * k, 0.3f);
    const CloudScore r = scorer.process(scan(s, LidarModel(), static_cast<unsigned>(k + 1)));
    if (k == 6 || k == 7)
    {
      EXPECT_FALSE(r.detected) << "frame " << k;
      EXPECT_EQ(r.track_id, id) << "the track coasts through the occlusion";
      EXPECT_NEAR(r.position.x(), 8.0f - 0.2f * k, 0.3f) << "the prediction walks on";
      continue;
    }
    ASSERT_TRUE(r.detected) << "frame " << k;
    if (k == 0)
      id = r.track_id;
    EXPECT_EQ(r.track_id, id) << "frame " << k;
    EXPECT_NEAR(r.position.x(), 8.0f - 0.2f * k, 0.2f);
  }
}

TEST(CloudScorer, ANewTrackStartsOnTheNearestPersonInTheFieldOfView)
{
  SyntheticScene s;
  s.addPerson(9.0f, 0.0f);
  s.addPerson(-4.0f, 0.0f);  // nearer, but behind the robot
  CloudScorerParameters p;
  p.fov_min_deg = -90.0f;
  p.fov_max_deg = 90.0f;
  CloudScorer scorer(p);
  const CloudScore r = scorer.process(scan(s));
  ASSERT_TRUE(r.detected);
  EXPECT_NEAR(r.position.x(), 9.0f, 0.2f);
  p.fov_min_deg = -180.0f;  // all around
  p.fov_max_deg = 180.0f;
  CloudScorer all(p);
  EXPECT_NEAR(all.process(scan(s)).position.x(), -4.0f, 0.2f);
  CloudScorer forward_half{ CloudScorerParameters() };  // the default: the robot's forward half
  EXPECT_NEAR(forward_half.process(scan(s)).position.x(), 9.0f, 0.2f);
}

TEST(CloudScorer, AnRgbdCameraInItsOpticalFrame)
{
  // a camera 1.0 m above the ground looking along the scene's x: optical z = x, x = -y, y = -z
  SyntheticScene s;
  s.addPerson(3.0f, 0.3f);
  s.addBox(4.0f, -1.0f, 0.5f, 0.5f, 1.2f);
  LidarModel depth;  // a depth camera's field of view, densely sampled
  depth.beams = 120;
  depth.min_elevation_deg = -22.0f;
  depth.max_elevation_deg = 22.0f;
  depth.azimuth_steps = 1600;
  depth.min_azimuth_deg = -29.0f;
  depth.max_azimuth_deg = 29.0f;
  const auto body = scan(s, depth, 1, Eigen::Vector3f(0, 0, 1.0f));
  std::vector<Eigen::Vector3f> optical;
  for (const auto& q : body)
    optical.emplace_back(-q.y(), -q.z(), q.x());
  CloudScorerParameters p;
  p.up_axis = "-y";
  CloudScorer scorer(p);
  const CloudScore r = scorer.process(optical);
  ASSERT_TRUE(r.ground_found);
  EXPECT_NEAR(r.ground[1], -1.0f, 1e-2f);  // up = -y
  EXPECT_NEAR(r.ground[3], 1.0f, 0.03f);   // the camera is 1 m above the ground
  ASSERT_TRUE(r.detected);
  EXPECT_NEAR(r.position.z(), 3.0f, 0.25f);   // forward
  EXPECT_NEAR(r.position.x(), -0.3f, 0.2f);   // right = -left
  const ClusterScore& c = r.clusters[static_cast<std::size_t>(r.tracked)];
  EXPECT_NEAR(c.top, 1.75f, 0.1f);
  EXPECT_GT(c.score, 0.7f);
}

TEST(CloudScorer, WithATransformIntoAZUpBaseFrame)
{
  SyntheticScene s;
  s.addPerson(5.0f, 0.0f);
  const auto pts = scan(s);
  const Eigen::Isometry3f sensor_to_base(Eigen::Translation3f(0, 0, 1.7f));
  for (const char* method : { "ransac", "height_band" })
  {
    CloudScorerParameters p;
    p.ground_method = method;
    CloudScorer scorer(p);
    const CloudScore r = scorer.process(pts, sensor_to_base);
    ASSERT_TRUE(r.detected) << method;
    const ClusterScore& c = r.clusters[static_cast<std::size_t>(r.tracked)];
    EXPECT_NEAR(c.top, 1.75f, 0.1f) << method;
    EXPECT_NEAR(r.position.x(), 5.0f, 0.2f);
    EXPECT_NEAR(r.position.z(), -0.8f, 0.3f) << "position stays in the input (sensor) frame";
  }
}

TEST(CloudScorer, EuclideanClusteringFindsTheSamePerson)
{
  SyntheticScene s;
  s.wall_y = 3.0f;
  s.addPerson(5.0f, 0.5f);
  s.addPole(4.0f, -1.5f);
  CloudScorerParameters p;
  p.clustering = "euclidean";
  p.cluster_tolerance = 0.25f;
  CloudScorer scorer(p);
  const CloudScore r = scorer.process(scan(s));
  ASSERT_TRUE(r.detected);
  EXPECT_NEAR(r.position.x(), 5.0f, 0.2f);
  EXPECT_GT(r.score, 0.8f);
}

TEST(CloudScorer, EmptyAndNaNCloudsDoNotCrash)
{
  CloudScorer scorer{ CloudScorerParameters() };
  EXPECT_FALSE(scorer.process({}).detected);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> junk(1000, Eigen::Vector3f(nan, 0, 0));
  junk.emplace_back(std::numeric_limits<float>::infinity(), 1, 1);
  const CloudScore r = scorer.process(junk);
  EXPECT_FALSE(r.detected);
  EXPECT_EQ(r.valid_points, 0);
  // NaN points mixed into a real scan are skipped
  SyntheticScene s;
  s.addPerson(4.0f, 0.0f);
  auto pts = scan(s);
  const std::size_t n = pts.size();
  pts.insert(pts.end(), 500, Eigen::Vector3f(nan, nan, nan));
  const CloudScore m = scorer.process(pts);
  EXPECT_TRUE(m.detected);
  EXPECT_EQ(m.valid_points, static_cast<int>(n));
}

TEST(CloudScorer, ParametersAreValidated)
{
  auto expectError = [](void (*change)(CloudScorerParameters&), const std::string& name) {
    CloudScorerParameters p;
    change(p);
    try
    {
      CloudScorer s(p);
      ADD_FAILURE() << name << " accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_EQ(std::string(e.what()).rfind(name + " = ", 0), 0u) << e.what();
    }
  };
  expectError([](CloudScorerParameters& p) { p.max_range = 0; }, "max_range");
  expectError([](CloudScorerParameters& p) { p.min_range = 40; }, "min_range");
  expectError([](CloudScorerParameters& p) { p.ground_cell = -1; }, "ground_cell");
  expectError([](CloudScorerParameters& p) { p.ground_max_step = 0; }, "ground_max_step");
  expectError([](CloudScorerParameters& p) { p.calibration_slope = 0; }, "calibration_slope");
  expectError([](CloudScorerParameters& p) { p.switch_clouds = 0; }, "switch_clouds");
  expectError([](CloudScorerParameters& p) { p.visible_min = 0; }, "visible_min");
  expectError([](CloudScorerParameters& p) { p.voxel_size = -1; }, "voxel_size");
  expectError([](CloudScorerParameters& p) { p.ground_method = "magic"; }, "ground_method");
  expectError([](CloudScorerParameters& p) { p.clustering = "dbscan"; }, "clustering");
  expectError([](CloudScorerParameters& p) { p.up_axis = "x"; }, "up_axis");
  expectError([](CloudScorerParameters& p) { p.cluster_tolerance = 0; }, "cluster_tolerance");
  expectError([](CloudScorerParameters& p) { p.fov_min_deg = 100; p.fov_max_deg = 50; }, "fov_min_deg");
  expectError([](CloudScorerParameters& p) { p.lost_clouds = -1; }, "lost_clouds");
  expectError([](CloudScorerParameters& p) { p.start_gate = -0.1f; }, "start_gate");
  expectError([](CloudScorerParameters& p) { p.start_gate = 11.0f; }, "start_gate");
  expectError([](CloudScorerParameters& p) { p.start_gate = std::numeric_limits<float>::quiet_NaN(); }, "start_gate");
  expectError([](CloudScorerParameters& p) { p.ground_sample = 5; }, "ground_sample");
  expectError([](CloudScorerParameters& p) { p.ground_fallback_percentile = 80; }, "ground_fallback_percentile");
  EXPECT_NO_THROW(CloudScorer ok{ CloudScorerParameters() });
}

TEST(CloudScorer, PeopleShoulderToShoulderAreSplitAtTheirHeads)
{
  SyntheticScene s;
  s.addPerson(5.0f, -0.3f);
  s.addPerson(5.0f, 0.3f);  // 0.6 m apart: one connected cluster
  CloudScorerParameters p;
  CloudScorer scorer(p);
  const CloudScore r = scorer.process(scan(s));
  const ClusterScore* a = clusterNear(r, 5.0f, -0.3f);
  const ClusterScore* b = clusterNear(r, 5.0f, 0.3f);
  ASSERT_TRUE(a && b);
  EXPECT_NE(a, b) << "one cluster for two people";
  EXPECT_GT(a->score, 0.5f);
  EXPECT_GT(b->score, 0.5f);
  p.split_extent = 0.0f;  // without splitting: one wide cluster that does not look like a person
  CloudScorer unsplit(p);
  const CloudScore u = unsplit.process(scan(s));
  const ClusterScore* m = clusterNear(u, 5.0f, 0.0f);
  ASSERT_TRUE(m);
  EXPECT_GT(m->extent, 0.9f);
  EXPECT_LT(m->score, 0.5f);
}

TEST(CloudScorer, ScoresAreCalibratedConfidencesNeverExactlyZeroOrOne)
{
  SyntheticScene s;
  s.wall_y = 3.0f;
  s.addPerson(5.0f, 0.5f);
  s.addPole(4.0f, -1.5f);
  s.addBox(7.0f, 1.5f, 0.5f, 0.5f, 1.2f);
  CloudScorer scorer{ CloudScorerParameters() };
  const CloudScore r = scorer.process(scan(s));
  ASSERT_GE(r.clusters.size(), 3u);
  for (const auto& c : r.clusters)
  {
    EXPECT_GT(c.score, 0.0f);
    EXPECT_LT(c.score, 1.0f);
    EXPECT_FLOAT_EQ(c.score, calibratedScore(c.likeness, scorer.parameters()));
  }
  // a perfect-looking person: likeness 1, calibrated to 0.92 (what the labelled scans support)
  const ClusterScore* person = clusterNear(r, 5.0f, 0.5f);
  ASSERT_TRUE(person);
  EXPECT_NEAR(person->likeness, 1.0f, 1e-5f);
  EXPECT_NEAR(person->score, 0.917f, 0.002f);
}

TEST(CloudScorer, ACyclistScoresAsAPerson)
{
  SyntheticScene s;
  s.addPerson(12.0f, 2.0f, 1.7f);
  s.addBox(12.0f, 2.0f, 0.08f, 1.8f, 0.9f);  // the bicycle under the rider, 1.8 m long, seen side-on
  CloudScorer scorer{ CloudScorerParameters() };
  const CloudScore r = scorer.process(scan(s));
  const ClusterScore* c = clusterNear(r, 12.0f, 2.0f);
  ASSERT_TRUE(c);
  EXPECT_GT(c->extent, 1.6f);
  EXPECT_GT(c->score, 0.5f);
}

TEST(CloudScorer, APersonHalfHiddenBehindACarIsFound)
{
  SyntheticScene s;
  s.addBox(8.0f, 0.0f, 1.8f, 4.0f, 1.1f);  // a car across the view, 1.1 m high
  s.addPerson(12.0f, 0.0f);
  CloudScorerParameters p;
  CloudScorer scorer(p);
  const CloudScore r = scorer.process(scan(s));
  const ClusterScore* c = clusterNear(r, 12.0f, 0.0f);
  ASSERT_TRUE(c);
  EXPECT_GT(c->bottom, 0.7f) << "only the upper body is in view";
  EXPECT_GT(c->hidden_below, c->bottom - 0.2f) << "the car hides the rest (to a scan line)";
  EXPECT_GT(c->score, 0.5f);
  ASSERT_TRUE(r.detected);
  EXPECT_NEAR(r.position.x(), 12.0f, 0.3f);
  // the same upper body floating in the open is not a person
  SyntheticScene open;
  open.cylinders.push_back({ { 12.0f, 0.0f }, 0.19f, 1.0f, 1.45f });
  open.spheres.push_back({ { 12.0f, 0.0f, 1.64f }, 0.11f });
  const CloudScore o = scorer.process(scan(open));
  const ClusterScore* f = clusterNear(o, 12.0f, 0.0f);
  ASSERT_TRUE(f);
  EXPECT_LT(f->hidden_below, 0.5f);
  EXPECT_LT(f->score, 0.3f);
}

TEST(CloudScorer, HeightsFollowASlopedStreet)
{
  // the street rises 6% from 5 m ahead: 1.2 m higher at 25 m; a person stands there
  SyntheticScene s;
  s.addPerson(25.0f, 1.0f);
  auto pts = scan(s);
  auto rise = [](float x) { return 0.06f * std::max(0.0f, x - 5.0f); };
  for (auto& q : pts)
    q.z() += rise(q.x());
  CloudScorer local{ CloudScorerParameters() };
  const CloudScore r = local.process(pts);
  const ClusterScore* c = clusterNear(r, 25.0f, 1.0f);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->top, 1.75f, 0.2f);
  EXPECT_GT(c->score, 0.5f);
  CloudScorerParameters plane;
  plane.ground_cell = 0.0f;  // the plane alone: the person seems 1.2 m taller
  CloudScorer flat(plane);
  const CloudScore f = flat.process(pts);
  const ClusterScore* d = clusterNear(f, 25.0f, 1.0f);
  if (d)
  {
    EXPECT_GT(d->top, 2.2f);
  }
}

TEST(CloudScorer, TheTrackStaysOnAPedestrianWhileTheSensorDrivesPastAt10MetresPerSecond)
{
  // a street: the LiDAR on a car driving 1 m per cloud (10 m/s at 10 Hz) past a pedestrian at the
  // kerb, with posts along it; the scene is scanned from the car's position each cloud
  CloudScorer scorer{ CloudScorerParameters() };
  std::uint32_t id = 0;
  for (int k = 0; k < 14; ++k)
  {
    SyntheticScene s;
    s.addPerson(22.0f, 3.0f);
    for (float x = 6.0f; x < 40.0f; x += 8.0f)
      s.addPole(x, 4.5f, 3.0f, 0.06f);
    const Eigen::Vector3f sensor(static_cast<float>(k), 0.0f, 1.7f);
    std::vector<Eigen::Vector3f> cloud = scan(s, LidarModel(), static_cast<unsigned>(k + 1), sensor);
    const CloudScore r = scorer.process(cloud);  // in the sensor's frame, which moves with the car
    ASSERT_TRUE(r.detected) << "cloud " << k;
    if (k == 0)
      id = r.track_id;
    EXPECT_EQ(r.track_id, id) << "cloud " << k;
    EXPECT_NEAR(r.position.x(), 22.0f - static_cast<float>(k), 0.3f) << "cloud " << k;
    EXPECT_NEAR(r.position.y(), 3.0f, 0.3f) << "cloud " << k;
  }
}
