// Interface tests of the camera scorer nodelet (in a real manager) and node: real vtest.avi frames
// at the frame rate, lazy subscription, target association, bad images, bad parameters, parity
// (whole-frame pass in the callback), and the default nodelet with the pass on its own thread.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <mutex>

#include <cv_bridge/cv_bridge.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PointStamped.h>
#include <nodelet/NodeletLoad.h>
#include <opencv2/videoio.hpp>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>

#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/camera/camera_scorer.h"

using reliability_fusion::ModalityScore;

namespace
{
struct Harness
{
  ros::NodeHandle nh;
  ros::Publisher image_pub = nh.advertise<sensor_msgs::Image>("/camera/image", 10);
  ros::Publisher info_pub = nh.advertise<sensor_msgs::CameraInfo>("/camera/camera_info", 10, true);
  ros::Publisher target_pub = nh.advertise<geometry_msgs::PointStamped>("/camera/target", 10);
  ros::Subscriber score_sub[3], diag_sub, log_sub;
  std::mutex mutex;
  std::map<int64_t, ModalityScore::ConstPtr> scores[3];  // by stamp: nodelet, node, asynchronous nodelet
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> diagnostics;
  std::vector<std::string> logs;
  std::vector<cv::Mat> frames;

  void subscribeScores()
  {
    const char* topics[] = { "/camera/score", "/camera_node/score", "/camera_async/score" };
    for (int i = 0; i < 3; ++i)
      score_sub[i] = nh.subscribe<ModalityScore>(topics[i], 100, [this, i](const ModalityScore::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        scores[i][m->header.stamp.toNSec()] = m;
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

  sensor_msgs::ImagePtr image(int index, const ros::Time& stamp)
  {
    cv_bridge::CvImage c;
    c.header.stamp = stamp;
    c.header.frame_id = "camera_optical";
    c.encoding = "bgr8";
    c.image = frames.at(static_cast<std::size_t>(index));
    return c.toImageMsg();
  }

  std::size_t count(int i)
  {
    std::lock_guard<std::mutex> l(mutex);
    return scores[i].size();
  }
};
Harness* h = nullptr;
ros::Time t0;
}  // namespace

TEST(CameraScorerInterfaces, SubscribesTheImageOnlyWhileSomeoneListens)
{
  ros::WallDuration(1.0).sleep();
  EXPECT_EQ(h->image_pub.getNumSubscribers(), 0u) << "the scorer should not subscribe without listeners";
  h->subscribeScores();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (h->image_pub.getNumSubscribers() < 3 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.05).sleep();
  EXPECT_EQ(h->image_pub.getNumSubscribers(), 3u) << "nodelet, node and the asynchronous nodelet's manager";
}

TEST(CameraScorerInterfaces, ScoresRealFramesAtTheFrameRate)
{
  sensor_msgs::CameraInfo info;
  info.header.frame_id = "camera_optical";
  info.width = 768;
  info.height = 576;
  info.K = { 500, 0, 384, 0, 500, 288, 0, 0, 1 };
  info.P = { 500, 0, 384, 0, 0, 500, 288, 0, 0, 0, 1, 0 };
  info.R = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  info.distortion_model = "plumb_bob";
  info.D = { 0, 0, 0, 0, 0 };
  h->info_pub.publish(info);
  t0 = ros::Time::now();
  ros::Rate rate(15.0);
  const int n = 60;
  for (int i = 0; i < n; ++i)
  {
    h->image_pub.publish(h->image(i, t0 + ros::Duration(i / 15.0)));
    rate.sleep();
  }
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while ((h->count(0) < static_cast<std::size_t>(n) || h->count(1) < static_cast<std::size_t>(n)) &&
         ros::WallTime::now() < deadline)
    ros::WallDuration(0.05).sleep();
  for (int k = 0; k < 2; ++k)
  {
    SCOPED_TRACE(k == 0 ? "nodelet" : "node");
    std::lock_guard<std::mutex> l(h->mutex);
    ASSERT_EQ(h->scores[k].size(), static_cast<std::size_t>(n)) << "a score per frame";
    // one score per frame, stamped like the frame: at the frame rate
    const double span = (ros::Time().fromNSec(h->scores[k].rbegin()->first) -
                         ros::Time().fromNSec(h->scores[k].begin()->first)).toSec();
    EXPECT_NEAR(span / (n - 1), 1.0 / 15.0, 1e-6);
    int detected = 0;
    double mean_score = 0.0;
    std::map<uint32_t, int> ids;
    for (const auto& kv : h->scores[k])
    {
      const auto& s = *kv.second;
      EXPECT_EQ(s.modality, "camera");
      EXPECT_GE(s.score, 0.0f);
      EXPECT_LE(s.score, 1.0f);
      if (s.detected)
      {
        ++detected;
        ++ids[s.track_id];
        mean_score += s.score;
      }
      else
      {
        EXPECT_EQ(s.score, 0.0f);
      }
    }
    EXPECT_GE(detected, 30);
    EXPECT_GT(mean_score / std::max(1, detected), 0.5) << "a walking person should score well on average";
    int longest = 0;
    for (const auto& kv : ids)
      longest = std::max(longest, kv.second);
    EXPECT_GE(longest, 30);
  }
}

TEST(CameraScorerInterfaces, TheDefaultScoresEveryFrameWithTheWholeFramePassOnItsOwnThread)
{
  // Every frame after the first whole-frame scan is scored (those before it have no verdict and
  // are not published), the person is found, and the diagnostics say where the pass ran. (How soon
  // the scans come depends on the machine's load: the worker runs at a lower priority.)
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
  while (ros::WallTime::now() < deadline)
    ros::WallDuration(0.1).sleep();  // the diagnostics are published every 0.5 s
  std::lock_guard<std::mutex> l(h->mutex);
  const auto& scores = h->scores[2];
  ASSERT_FALSE(scores.empty());
  const int first = static_cast<int>(std::lround((ros::Time().fromNSec(scores.begin()->first) - t0).toSec() * 15.0));
  EXPECT_GE(first, 1) << "frame 0 has no verdict: the first scan started on it";
  EXPECT_LE(first, 45) << "the first whole-frame scan took over 3 s";
  EXPECT_EQ(scores.size(), static_cast<std::size_t>(60 - first)) << "every frame after the first scan is scored";
  int detected = 0;
  for (const auto& kv : scores)
    detected += kv.second->detected ? 1 : 0;
  EXPECT_GE(detected, 15) << "of " << scores.size();
  std::map<std::string, std::string> values;
  for (const auto& kv : h->diagnostics)
    if (kv.first.find("camera_async/camera_scorer: camera scorer") != std::string::npos)
      for (const auto& v : kv.second.values)
        values[v.key] = v.value;
  EXPECT_EQ(values["full scan thread"], "True");
  EXPECT_GE(std::stoi(values.count("full scans") ? values["full scans"] : "0"), 2);
  EXPECT_EQ(values["frames before the first scan"], std::to_string(first));
  EXPECT_EQ(values["full scan errors"], "0");
}

TEST(CameraScorerInterfaces, NodeAndNodeletGiveTheSameScores)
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
    EXPECT_EQ(kv.second->track_id, it->second->track_id);
  }
  EXPECT_GE(compared, 60u);
}

TEST(CameraScorerInterfaces, AssociatesWithAProjectedTarget)
{
  // The scorer is deterministic: a CameraScorer in this process fed the same frames knows where the
  // nodelet's tracked box is. Put the target at that box's centre, 4 m in front of the camera.
  reliability_fusion::CameraScorer local{ reliability_fusion::CameraScorerParameters() };
  for (int i = 0; i < 60; ++i)
    local.process(h->frames[static_cast<std::size_t>(i)]);
  int expected = 0, associated = 0;
  const ros::Time base = t0 + ros::Duration(10.0);
  for (int j = 60; j < 70; ++j)
  {
    const auto r = local.process(h->frames[static_cast<std::size_t>(j)]);
    const double u = r.box.x + r.box.width / 2, v = r.box.y + r.box.height / 2;
    geometry_msgs::PointStamped target;
    target.header.frame_id = "camera_optical";
    target.header.stamp = base + ros::Duration((j - 60) / 15.0);
    target.point.z = 4.0;
    target.point.x = (u - 384) / 500.0 * 4.0;
    target.point.y = (v - 288) / 500.0 * 4.0;
    h->target_pub.publish(target);
    ros::WallDuration(0.05).sleep();
    h->image_pub.publish(h->image(j, target.header.stamp));
    expected += r.detected ? 1 : 0;
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(5.0);
    while (ros::WallTime::now() < until)
    {
      {
        std::lock_guard<std::mutex> l(h->mutex);
        if (h->scores[0].count(target.header.stamp.toNSec()) && h->scores[1].count(target.header.stamp.toNSec()))
          break;
      }
      ros::WallDuration(0.02).sleep();
    }
    std::lock_guard<std::mutex> l(h->mutex);
    const auto it = h->scores[0].find(target.header.stamp.toNSec());
    ASSERT_NE(it, h->scores[0].end());
    EXPECT_EQ(it->second->detected, r.detected) << "frame " << j;
    if (it->second->has_position)
    {
      ++associated;
      EXPECT_EQ(it->second->header.frame_id, "camera_optical");
      EXPECT_NEAR(it->second->position.x, target.point.x, 1e-9);
      EXPECT_NEAR(it->second->position.z, 4.0, 1e-9);
    }
    else
    {
      EXPECT_FALSE(r.detected) << "detected at frame " << j << " with the target inside, but not associated";
    }
  }
  EXPECT_GE(expected, 3);
  EXPECT_EQ(associated, expected);
}

TEST(CameraScorerInterfaces, BadImagesAreSkippedAndCounted)
{
  const ros::Time base = t0 + ros::Duration(30.0);
  sensor_msgs::ImagePtr bad(new sensor_msgs::Image(*h->image(0, base)));
  bad->encoding = "yuv444x";  // no such encoding
  h->image_pub.publish(bad);
  sensor_msgs::ImagePtr empty(new sensor_msgs::Image);
  empty->header.stamp = base + ros::Duration(0.1);
  empty->encoding = "bgr8";
  h->image_pub.publish(empty);
  sensor_msgs::ImagePtr truncated(new sensor_msgs::Image(*h->image(1, base + ros::Duration(0.2))));
  truncated->data.resize(truncated->data.size() / 2);
  h->image_pub.publish(truncated);
  ros::WallDuration(0.2).sleep();
  h->image_pub.publish(h->image(2, base + ros::Duration(0.3)));
  ros::WallDuration(2.5).sleep();
  std::lock_guard<std::mutex> l(h->mutex);
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_EQ(h->scores[k].count((base).toNSec()), 0u) << "a bad image must not be scored";
    EXPECT_EQ(h->scores[k].count((base + ros::Duration(0.3)).toNSec()), 1u) << "the next good image is scored";
  }
  bool found = false;
  for (const auto& kv : h->diagnostics)
  {
    if (kv.first.find("camera_scorer: camera scorer") == std::string::npos)
      continue;
    for (const auto& v : kv.second.values)
      if (v.key == "bad images" && v.value == "3")
        found = true;
  }
  EXPECT_TRUE(found) << "diagnostics should count 3 bad images";
  bool warned = false;
  for (const auto& m : h->logs)
    warned = warned || m.find("unsupported encoding 'yuv444x'") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(CameraScorerInterfaces, BadParametersRefuseToLoad)
{
  ros::ServiceClient load = h->nh.serviceClient<nodelet::NodeletLoad>("/manager/load_nodelet");
  ASSERT_TRUE(load.waitForExistence(ros::Duration(10.0)));
  const std::vector<std::pair<std::string, std::string>> cases{
    { "detectors", "hog,sift" }, { "full_scan_every", "0" }, { "max_width", "10" }, { "dnn_model", "/nonexistent.onnx" },
    { "ssd_model", "/nonexistent/frozen_inference_graph.pb" }, { "full_scan_nice", "20" }, { "opencv_threads", "-1" } };
  int k = 0;
  for (const auto& c : cases)
  {
    const std::string name = "/bad_camera_" + std::to_string(k++);
    const bool integer = c.first == "full_scan_every" || c.first == "max_width" || c.first == "full_scan_nice" ||
                         c.first == "opencv_threads";
    h->nh.setParam(name + "/" + c.first,
                   integer ? XmlRpc::XmlRpcValue(std::stoi(c.second)) : XmlRpc::XmlRpcValue(c.second));
    if (c.first == "dnn_model")
      h->nh.setParam(name + "/detectors", std::string("dnn"));
    nodelet::NodeletLoad srv;
    srv.request.name = name;
    srv.request.type = "reliability_fusion/CameraScorerNodelet";
    const bool called = load.call(srv);
    EXPECT_FALSE(called && srv.response.success) << c.first;
    ros::WallDuration(0.5).sleep();
    std::lock_guard<std::mutex> l(h->mutex);
    bool named = false;
    for (const auto& m : h->logs)
      named = named || (m.find(name + ": refusing to start") != std::string::npos &&
                        m.find(c.first == "dnn_model" ? "dnn_model" : "~" + c.first) != std::string::npos);
    EXPECT_TRUE(named) << c.first;
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_camera_scorer_interfaces");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  Harness harness;
  cv::VideoCapture video("/usr/share/doc/opencv-doc/examples/data/vtest.avi");
  cv::Mat f;
  while (harness.frames.size() < 70 && video.read(f))
    harness.frames.push_back(f.clone());
  if (harness.frames.size() < 70)
  {
    std::fprintf(stderr, "vtest.avi missing: scripts/install-deps installs opencv-doc\n");
    return 1;
  }
  h = &harness;
  const int r = RUN_ALL_TESTS();
  spinner.stop();
  return r;
}
