// Interface tests of the point-cloud scorer nodelet (real manager) and node: generated LiDAR
// clouds of a person walking, scores with the position in base_link, the target, person_cloud,
// malformed clouds, a missing transform, bad parameters, node/nodelet parity.
#include <gtest/gtest.h>

#include <map>
#include <mutex>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PointStamped.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include "reliability_fusion/ModalityScore.h"
#include "rostest_harness.h"
#include "reliability_fusion/cloud/synthetic_scene.h"

using reliability_fusion::ModalityScore;

namespace
{
sensor_msgs::PointCloud2::Ptr toCloud(const std::vector<Eigen::Vector3f>& pts, const ros::Time& stamp,
                                      const std::string& frame)
{
  sensor_msgs::PointCloud2::Ptr c(new sensor_msgs::PointCloud2);
  c->header.stamp = stamp;
  c->header.frame_id = frame;
  sensor_msgs::PointCloud2Modifier m(*c);
  m.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z", 1,
                         sensor_msgs::PointField::FLOAT32, "intensity", 1, sensor_msgs::PointField::FLOAT32);
  m.resize(pts.size());
  sensor_msgs::PointCloud2Iterator<float> x(*c, "x"), y(*c, "y"), z(*c, "z"), i(*c, "intensity");
  for (const auto& p : pts)
  {
    *x = p.x();
    *y = p.y();
    *z = p.z();
    *i = 100.0f;
    ++x, ++y, ++z, ++i;
  }
  return c;
}

std::vector<Eigen::Vector3f> walkingScene(int k)
{
  reliability_fusion::SyntheticScene s;
  s.wall_y = 3.0f;
  s.addPerson(8.0f - 0.15f * k, 0.5f);
  s.addPole(4.0f, -1.5f);
  s.addBox(6.0f, 1.8f, 0.5f, 0.5f, 1.2f);
  std::mt19937 rng(static_cast<unsigned>(k + 1));
  return reliability_fusion::scanScene(s, reliability_fusion::LidarModel(), Eigen::Vector3f(0, 0, 1.7f), rng);
}

struct Harness
{
  ros::NodeHandle nh;
  reliability_fusion::rostest::Monitor monitor{ nh };
  ros::Publisher points = nh.advertise<sensor_msgs::PointCloud2>("/lidar/points", 10);
  ros::Subscriber score_sub[2], target_sub, person_sub, diag_sub, log_sub;
  std::mutex mutex;
  std::map<int64_t, ModalityScore::ConstPtr> scores[2];
  std::map<int64_t, geometry_msgs::PointStamped::ConstPtr> targets;
  std::size_t person_clouds = 0, person_points = 0;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> diagnostics;
  std::vector<std::string> logs;

  Harness()
  {
    const char* topics[] = { "/lidar/score", "/lidar_node/score" };
    for (int i = 0; i < 2; ++i)
      score_sub[i] = nh.subscribe<ModalityScore>(topics[i], 100, [this, i](const ModalityScore::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        scores[i][m->header.stamp.toNSec()] = m;
      });
    target_sub = nh.subscribe<geometry_msgs::PointStamped>(
        "/lidar/target", 100, [this](const geometry_msgs::PointStamped::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mutex);
          targets[m->header.stamp.toNSec()] = m;
        });
    person_sub = nh.subscribe<sensor_msgs::PointCloud2>("/lidar/person_cloud", 100,
                                                        [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
                                                          std::lock_guard<std::mutex> l(mutex);
                                                          ++person_clouds;
                                                          person_points += m->width * m->height;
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

  std::string diag(const std::string& key)
  {
    std::lock_guard<std::mutex> l(mutex);
    for (const auto& kv : diagnostics)
      if (kv.first.find("/lidar/cloud_scorer: cloud scorer") != std::string::npos ||
          kv.first.find("lidar/cloud_scorer: cloud scorer") == 0)
        for (const auto& v : kv.second.values)
          if (v.key == key)
            return v.value;
    return "<missing>";
  }
};
Harness* h = nullptr;
ros::Time t0;
constexpr int kClouds = 20;
}  // namespace

TEST(CloudScorerInterfaces, ScoresAWalkingPersonWithItsPositionInBaseLink)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (h->points.getNumSubscribers() < 2 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.05).sleep();
  ASSERT_EQ(h->points.getNumSubscribers(), 2u) << "the scorers subscribe while someone listens";
  ros::WallDuration(1.0).sleep();  // the static transform reaches the listeners
  t0 = ros::Time::now();
  ros::Rate rate(10.0);
  for (int k = 0; k < kClouds; ++k)
  {
    h->points.publish(toCloud(walkingScene(k), t0 + ros::Duration(0.1 * k), "lidar"));
    rate.sleep();
  }
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(20.0);
  while ((h->count(0) < kClouds || h->count(1) < kClouds) && ros::WallTime::now() < until)
    ros::WallDuration(0.05).sleep();
  std::lock_guard<std::mutex> l(h->mutex);
  for (int i = 0; i < 2; ++i)
  {
    ASSERT_EQ(h->scores[i].size(), static_cast<std::size_t>(kClouds)) << "a score per cloud";
    int k = 0;
    std::uint32_t id = 0;
    for (const auto& kv : h->scores[i])
    {
      const auto& s = *kv.second;
      EXPECT_EQ(s.modality, "cloud");
      ASSERT_TRUE(s.detected) << "cloud " << k;
      EXPECT_GT(s.score, 0.8f);
      if (k == 0)
        id = s.track_id;
      EXPECT_EQ(s.track_id, id) << "the track keeps its id while the person walks";
      ASSERT_TRUE(s.has_position);
      EXPECT_EQ(s.header.frame_id, "base_link");
      EXPECT_NEAR(s.position.x, 8.0 - 0.15 * k, 0.25);
      EXPECT_NEAR(s.position.y, 0.5, 0.2);
      EXPECT_NEAR(s.position.z, 0.9, 0.35) << "a centroid about half a person's height above the ground";
      ++k;
    }
  }
  EXPECT_EQ(h->targets.size(), static_cast<std::size_t>(kClouds));
  for (const auto& kv : h->targets)
  {
    const auto& s = h->scores[0].at(kv.first);
    EXPECT_DOUBLE_EQ(kv.second->point.x, s->position.x);
    EXPECT_EQ(kv.second->header.frame_id, "base_link");
  }
  EXPECT_EQ(h->person_clouds, static_cast<std::size_t>(kClouds));
  EXPECT_GT(h->person_points, static_cast<std::size_t>(kClouds * 30));
}

TEST(CloudScorerInterfaces, NodeAndNodeletGiveTheSameScores)
{
  std::lock_guard<std::mutex> l(h->mutex);
  std::size_t compared = 0;
  for (const auto& kv : h->scores[0])
  {
    const auto it = h->scores[1].find(kv.first);
    if (it == h->scores[1].end())
      continue;
    ++compared;
    EXPECT_FLOAT_EQ(kv.second->score, it->second->score);
    EXPECT_DOUBLE_EQ(kv.second->position.x, it->second->position.x);
  }
  EXPECT_EQ(compared, static_cast<std::size_t>(kClouds));
}

TEST(CloudScorerInterfaces, MalformedCloudsAndMissingTransformsAreSkippedAndCounted)
{
  const ros::Time base = t0 + ros::Duration(10.0);
  auto good = toCloud(walkingScene(0), base, "lidar");
  auto truncated = boost::make_shared<sensor_msgs::PointCloud2>(*good);
  truncated->header.stamp = base + ros::Duration(0.1);
  truncated->data.resize(truncated->data.size() - 7);
  auto no_xyz = boost::make_shared<sensor_msgs::PointCloud2>(*good);
  no_xyz->header.stamp = base + ros::Duration(0.2);
  for (auto& f : no_xyz->fields)
    if (f.name == "z")
      f.name = "range";
  auto empty = boost::make_shared<sensor_msgs::PointCloud2>(*good);
  empty->header.stamp = base + ros::Duration(0.3);
  empty->width = 0;
  empty->data.clear();
  auto unknown_frame = boost::make_shared<sensor_msgs::PointCloud2>(*good);
  unknown_frame->header.stamp = base + ros::Duration(0.4);
  unknown_frame->header.frame_id = "nowhere";
  for (const auto& c : { truncated, no_xyz, empty, unknown_frame })
  {
    h->points.publish(c);
    ros::WallDuration(0.15).sleep();
  }
  good->header.stamp = base + ros::Duration(0.5);
  h->points.publish(good);
  ros::WallDuration(2.0).sleep();
  {
    std::lock_guard<std::mutex> l(h->mutex);
    for (int i = 0; i < 2; ++i)
    {
      for (int k = 1; k <= 4; ++k)
        EXPECT_EQ(h->scores[i].count((base + ros::Duration(0.1 * k)).toNSec()), 0u) << "bad cloud " << k << " scored";
      EXPECT_EQ(h->scores[i].count((base + ros::Duration(0.5)).toNSec()), 1u) << "the next good cloud is scored";
    }
  }
  EXPECT_EQ(h->diag("bad clouds"), "3");
  EXPECT_EQ(h->diag("transform failures"), "1");
  std::lock_guard<std::mutex> l(h->mutex);
  bool warned = false;
  for (const auto& m : h->logs)
    warned = warned || m.find("malformed cloud") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(CloudScorerInterfaces, BadParametersRefuseToLoad)
{
  const std::vector<std::pair<std::string, XmlRpc::XmlRpcValue>> cases{
    { "voxel_size", XmlRpc::XmlRpcValue(-1.0) },
    { "ground_method", XmlRpc::XmlRpcValue(std::string("magic")) },
    { "up_axis", XmlRpc::XmlRpcValue(std::string("x")) },
    { "lost_clouds", XmlRpc::XmlRpcValue(-2) },
    { "start_gate", XmlRpc::XmlRpcValue(-1.0) } };
  int k = 0;
  for (const auto& c : cases)
  {
    const std::string name = "/bad_cloud_" + std::to_string(k++);
    EXPECT_TRUE(reliability_fusion::rostest::refusesToLoad(h->nh, h->monitor, "/manager", "reliability_fusion/CloudScorerNodelet", name, c.first,
                                                           c.second, "~" + c.first));
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_cloud_scorer_interfaces");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Harness harness;
  h = &harness;
  const int r = RUN_ALL_TESTS();
  spinner.stop();
  return r;
}
