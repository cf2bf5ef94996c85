// Interface tests of the laser scorer nodelet (real manager) and node: generated scans of a
// person walking, scores with the position in base_link, the target, the debug outputs, node /
// nodelet parity, malformed scans, a missing transform, bad parameters, lazy subscription.
#include <gtest/gtest.h>

#include <map>
#include <mutex>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PointStamped.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include "reliability_fusion/ModalityScore.h"
#include "rostest_harness.h"
#include "reliability_fusion/laser/synthetic_scan.h"

using reliability_fusion::ModalityScore;

namespace
{
// A hallway with a chair and a table, a person walking towards the laser at 1 m/s.
sensor_msgs::LaserScan::Ptr walkingScan(int k, const ros::Time& stamp, const std::string& frame = "laser")
{
  reliability_fusion::PlanarScene s;
  s.addWall({ -1, 3 }, { 9, 3 });
  s.addWall({ -1, -3 }, { 9, -3 });
  s.addChair(2.5f, -1.8f);
  s.addTable(6.0f, 1.8f);
  s.addPerson(5.0f - 0.1f * k, 0.4f, static_cast<float>(M_PI), k % 4 < 2 ? 0.3f : -0.3f);
  std::mt19937 rng(static_cast<unsigned>(k + 1));
  const reliability_fusion::PlanarScan p = reliability_fusion::scanPlanarScene(s, reliability_fusion::LaserModel(), rng);
  sensor_msgs::LaserScan::Ptr m(new sensor_msgs::LaserScan);
  m->header.stamp = stamp;
  m->header.frame_id = frame;
  m->angle_min = p.angle_min;
  m->angle_max = p.angle_max;
  m->angle_increment = p.angle_increment;
  m->range_min = p.range_min;
  m->range_max = p.range_max;
  m->scan_time = 0.1f;
  m->ranges = p.ranges;
  return m;
}

struct Harness
{
  ros::NodeHandle nh;
  reliability_fusion::rostest::Monitor monitor{ nh };
  ros::Publisher scans = nh.advertise<sensor_msgs::LaserScan>("/laser/scan", 10);
  ros::Subscriber score_sub[2], target_sub, segments_sub, markers_sub, diag_sub, log_sub;
  std::mutex mutex;
  std::map<int64_t, ModalityScore::ConstPtr> scores[2];
  std::map<int64_t, geometry_msgs::PointStamped::ConstPtr> targets;
  std::size_t segment_clouds = 0, segment_points = 0, marker_arrays = 0;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> diagnostics;
  std::vector<std::string> logs;

  Harness()
  {
    const char* topics[] = { "/laser/score", "/laser_node/score" };
    for (int i = 0; i < 2; ++i)
      score_sub[i] = nh.subscribe<ModalityScore>(topics[i], 100, [this, i](const ModalityScore::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        scores[i][m->header.stamp.toNSec()] = m;
      });
    target_sub = nh.subscribe<geometry_msgs::PointStamped>("/laser/target", 100,
                                                           [this](const geometry_msgs::PointStamped::ConstPtr& m) {
                                                             std::lock_guard<std::mutex> l(mutex);
                                                             targets[m->header.stamp.toNSec()] = m;
                                                           });
    segments_sub = nh.subscribe<sensor_msgs::PointCloud2>("/laser/segments", 100,
                                                          [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
                                                            std::lock_guard<std::mutex> l(mutex);
                                                            ++segment_clouds;
                                                            segment_points += m->width * m->height;
                                                          });
    markers_sub = nh.subscribe<visualization_msgs::MarkerArray>(
        "/laser/markers", 100, [this](const visualization_msgs::MarkerArray::ConstPtr&) {
          std::lock_guard<std::mutex> l(mutex);
          ++marker_arrays;
        });
    diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mutex);
          for (const auto& s : m->status)
            diagnostics[s.name] = s;
        });
    log_sub = nh.subscribe<rosgraph_msgs::Log>("/rosout", 1000, [this](const rosgraph_msgs::Log::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex);
      logs.push_back(m->msg);
    });
  }

  std::size_t count(int i)
  {
    std::lock_guard<std::mutex> l(mutex);
    return scores[i].size();
  }

  std::string diag(const std::string& node, const std::string& key)
  {
    std::lock_guard<std::mutex> l(mutex);
    for (const auto& kv : diagnostics)
      if (kv.first.find(node + ": laser scorer") != std::string::npos)
        for (const auto& v : kv.second.values)
          if (v.key == key)
            return v.value;
    return "<missing>";
  }

  bool logged(const std::string& text)
  {
    std::lock_guard<std::mutex> l(mutex);
    for (const auto& m : logs)
      if (m.find(text) != std::string::npos)
        return true;
    return false;
  }
};
Harness* h = nullptr;
ros::Time t0;
constexpr int kScans = 30;
}  // namespace

TEST(LaserScorerInterfaces, ScoresAWalkingPersonWithItsPositionInBaseLink)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (h->scans.getNumSubscribers() < 2 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.05).sleep();
  ASSERT_EQ(h->scans.getNumSubscribers(), 2u) << "the scorers subscribe while someone listens";
  ros::WallDuration(1.0).sleep();  // the static transform reaches the listeners
  t0 = ros::Time::now();
  ros::Rate rate(10.0);
  for (int k = 0; k < kScans; ++k)
  {
    h->scans.publish(walkingScan(k, t0 + ros::Duration(0.1 * k)));
    rate.sleep();
  }
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(20.0);
  while ((h->count(0) < kScans || h->count(1) < kScans) && ros::WallTime::now() < until)
    ros::WallDuration(0.05).sleep();
  std::lock_guard<std::mutex> l(h->mutex);
  for (int i = 0; i < 2; ++i)
  {
    ASSERT_EQ(h->scores[i].size(), static_cast<std::size_t>(kScans)) << "a score per scan";
    int k = 0;
    std::uint32_t id = 0;
    double sum = 0.0;
    for (const auto& kv : h->scores[i])
    {
      const auto& s = *kv.second;
      EXPECT_EQ(s.modality, "laser");
      if (k >= 12)  // confirmed, moving, the nearest chair given up
      {
        EXPECT_TRUE(s.detected) << "scan " << k;
        if (k == 12)
          id = s.track_id;
        EXPECT_EQ(s.track_id, id) << "the track keeps its id while the person walks";
        EXPECT_GT(s.score, 0.1f);
        EXPECT_LT(s.score, 0.99f);
        sum += s.score;
        ASSERT_TRUE(s.has_position);
        EXPECT_EQ(s.header.frame_id, "base_link");
        EXPECT_NEAR(s.position.x, 0.3 + 5.0 - 0.1 * k, 0.12) << "laser 0.3 m ahead of base_link";
        EXPECT_NEAR(s.position.y, 0.4, 0.12);
        EXPECT_NEAR(s.position.z, 0.2, 1e-6) << "the laser's height";
      }
      ++k;
    }
    EXPECT_GT(sum / (kScans - 12), 0.5) << "a walking person is more likely a person than not";
  }
  std::size_t with_target = 0;
  for (const auto& kv : h->scores[0])
    with_target += kv.second->detected ? 1 : 0;
  EXPECT_EQ(h->targets.size(), with_target) << "a target for every detection";
  for (const auto& kv : h->targets)
  {
    const auto& s = h->scores[0].at(kv.first);
    EXPECT_DOUBLE_EQ(kv.second->point.x, s->position.x);
    EXPECT_EQ(kv.second->header.frame_id, "base_link");
  }
  EXPECT_EQ(h->segment_clouds, static_cast<std::size_t>(kScans)) << "published while subscribed";
  EXPECT_GT(h->segment_points, static_cast<std::size_t>(kScans * 100));
  EXPECT_EQ(h->marker_arrays, static_cast<std::size_t>(kScans));
}

TEST(LaserScorerInterfaces, NodeAndNodeletGiveTheSameScores)
{
  std::lock_guard<std::mutex> l(h->mutex);
  std::size_t compared = 0;
  for (const auto& kv : h->scores[0])
  {
    const auto it = h->scores[1].find(kv.first);
    if (it == h->scores[1].end())
      continue;
    ++compared;
    EXPECT_EQ(kv.second->detected, it->second->detected);
    EXPECT_FLOAT_EQ(kv.second->score, it->second->score);
    EXPECT_DOUBLE_EQ(kv.second->position.x, it->second->position.x);
    EXPECT_DOUBLE_EQ(kv.second->position.y, it->second->position.y);
  }
  EXPECT_EQ(compared, static_cast<std::size_t>(kScans));
}

TEST(LaserScorerInterfaces, MalformedScansAreSkippedCountedAndSurvived)
{
  const ros::Time base = t0 + ros::Duration(0.1 * kScans);
  std::vector<sensor_msgs::LaserScan::Ptr> bad;
  auto spoilt = [&](int k, void (*spoil)(sensor_msgs::LaserScan&)) {
    auto m = walkingScan(kScans, base + ros::Duration(0.01 * k));
    spoil(*m);
    bad.push_back(m);
  };
  spoilt(1, [](sensor_msgs::LaserScan& m) { m.intensities.assign(m.ranges.size() - 3, 1.0f); });
  spoilt(2, [](sensor_msgs::LaserScan& m) { m.ranges.resize(m.ranges.size() / 2); });
  spoilt(3, [](sensor_msgs::LaserScan& m) { m.angle_increment = 0.0f; });
  spoilt(4, [](sensor_msgs::LaserScan& m) { m.angle_increment = -m.angle_increment; });
  spoilt(5, [](sensor_msgs::LaserScan& m) { m.angle_increment = std::nanf(""); });
  spoilt(6, [](sensor_msgs::LaserScan& m) { m.range_min = m.range_max + 1.0f; });
  spoilt(7, [](sensor_msgs::LaserScan& m) { m.ranges.assign(200000, 1.0f); });  // absurd
  for (const auto& m : bad)
  {
    h->scans.publish(m);
    ros::WallDuration(0.05).sleep();
  }
  // NaN and infinite single ranges are REP 117's "no return": scored, not skipped
  auto holes = walkingScan(kScans, base + ros::Duration(0.1));
  for (std::size_t i = 0; i < holes->ranges.size(); i += 7)
    holes->ranges[i] = i % 2 ? std::numeric_limits<float>::quiet_NaN() : -std::numeric_limits<float>::infinity();
  h->scans.publish(holes);
  ros::WallDuration(2.0).sleep();
  {
    std::lock_guard<std::mutex> l(h->mutex);
    for (int i = 0; i < 2; ++i)
    {
      for (int k = 1; k <= 7; ++k)
        EXPECT_EQ(h->scores[i].count((base + ros::Duration(0.01 * k)).toNSec()), 0u) << "bad scan " << k << " scored";
      EXPECT_EQ(h->scores[i].count((base + ros::Duration(0.1)).toNSec()), 1u) << "the next scan is scored";
    }
  }
  EXPECT_EQ(h->diag("laser/laser_scorer", "bad scans"), "7");
  EXPECT_EQ(h->diag("laser_node/laser_scorer", "bad scans"), "7");
  EXPECT_EQ(h->diag("laser/laser_scorer", "scans"), std::to_string(kScans + 1));
  EXPECT_TRUE(h->logged("skipped a malformed scan"));
}

TEST(LaserScorerInterfaces, AMissingTransformPublishesWithoutPosition)
{
  const ros::Time stamp = t0 + ros::Duration(0.1 * (kScans + 2));
  h->scans.publish(walkingScan(kScans + 1, stamp, "nowhere"));
  ros::WallDuration(1.5).sleep();
  {
    std::lock_guard<std::mutex> l(h->mutex);
    for (int i = 0; i < 2; ++i)
    {
      ASSERT_EQ(h->scores[i].count(stamp.toNSec()), 1u) << "scored all the same";
      const auto& s = *h->scores[i].at(stamp.toNSec());
      EXPECT_TRUE(s.detected) << "the person is still seen";
      EXPECT_FALSE(s.has_position);
      EXPECT_EQ(s.header.frame_id, "nowhere");
    }
    ASSERT_EQ(h->targets.count(stamp.toNSec()), 1u);
    EXPECT_EQ(h->targets.at(stamp.toNSec())->header.frame_id, "nowhere") << "the target in the scan's frame";
  }
  EXPECT_EQ(h->diag("laser/laser_scorer", "transform failures"), "1");
  EXPECT_TRUE(h->logged("no transform nowhere -> base_link"));
}

TEST(LaserScorerInterfaces, BadParametersRefuseToLoad)
{
  XmlRpc::XmlRpcValue short_list;
  short_list[0] = 1.0;
  short_list[1] = 2.0;
  const std::vector<std::pair<std::string, XmlRpc::XmlRpcValue>> cases{
    { "gate", XmlRpc::XmlRpcValue(-1.0) },
    { "fov_min_deg", XmlRpc::XmlRpcValue(200.0) },
    { "confirm_scans", XmlRpc::XmlRpcValue(std::string("three")) },
    { "model_file", XmlRpc::XmlRpcValue(std::string("/nonexistent/model.yaml")) },
    { "leg_weights", short_list } };
  int k = 0;
  for (const auto& c : cases)
  {
    const std::string name = "/bad_laser_" + std::to_string(k++);
    EXPECT_TRUE(reliability_fusion::rostest::refusesToLoad(h->nh, h->monitor, "/manager", "reliability_fusion/LaserScorerNodelet", name, c.first,
                                                           c.second, "~" + c.first));
  }
}

TEST(LaserScorerInterfaces, TheScanIsUnsubscribedWhenNobodyListens)
{
  for (auto* s : { &h->score_sub[0], &h->score_sub[1], &h->target_sub, &h->segments_sub, &h->markers_sub })
    s->shutdown();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (h->scans.getNumSubscribers() > 0 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.05).sleep();
  EXPECT_EQ(h->scans.getNumSubscribers(), 0u);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_laser_scorer_interfaces");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Harness harness;
  h = &harness;
  const int r = RUN_ALL_TESTS();
  spinner.stop();
  return r;
}
