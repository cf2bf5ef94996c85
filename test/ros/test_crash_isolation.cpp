// Crash isolation of launch/pipeline.launch: SIGKILL the scorers' manager, then the fusion's; each
// comes back by itself (respawn), /fused keeps coming from the fusion while the scorers are down
// (blind: never CLEAR) and returns within seconds after the fusion itself died.
#include <gtest/gtest.h>

#include <csignal>
#include <mutex>
#include <random>
#include <thread>

#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include "reliability_fusion/FusedScore.h"
#include "reliability_fusion/cloud/synthetic_scene.h"
#include "reliability_fusion/ros/conversions.h"

using reliability_fusion::FusedScore;

namespace
{
/// Publishes a grey camera (nobody to see) at 15 Hz and a LiDAR with a person 3 m ahead at 10 Hz.
class Sensors
{
public:
  Sensors()
  {
    image_ = nh_.advertise<sensor_msgs::Image>("/camera/image_raw", 2);
    info_ = nh_.advertise<sensor_msgs::CameraInfo>("/camera/camera_info", 2);
    points_ = nh_.advertise<sensor_msgs::PointCloud2>("/lidar/points", 2);
    reliability_fusion::SyntheticScene scene;
    scene.addPerson(3.0f, 0.0f);
    reliability_fusion::LidarModel model;
    model.beams = 32;
    model.azimuth_steps = 600;
    std::mt19937 rng(3);
    points_data_ = reliability_fusion::scanScene(scene, model, Eigen::Vector3f(0, 0, 1.0f), rng);
    camera_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / 15.0), [this](const ros::WallTimerEvent&) { camera(); });
    lidar_timer_ = nh_.createWallTimer(ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) { lidar(); });
  }

private:
  void camera()
  {
    sensor_msgs::ImagePtr img(new sensor_msgs::Image);
    img->header.stamp = ros::Time::now();
    img->header.frame_id = "camera_optical";
    img->encoding = "mono8";
    img->width = 320;
    img->height = 240;
    img->step = 320;
    img->data.assign(320 * 240, 128);
    image_.publish(img);
    sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo);
    info->header = img->header;
    info->width = 320;
    info->height = 240;
    info->K = { 300, 0, 160, 0, 300, 120, 0, 0, 1 };
    info->P = { 300, 0, 160, 0, 0, 300, 120, 0, 0, 0, 1, 0 };
    info_.publish(info);
  }
  void lidar()
  {
    std_msgs::Header h;
    h.stamp = ros::Time::now();
    h.frame_id = "lidar";
    points_.publish(sensor_msgs::PointCloud2Ptr(
        new sensor_msgs::PointCloud2(reliability_fusion::pointsToCloud(h, points_data_))));
  }

  ros::NodeHandle nh_;
  ros::Publisher image_, info_, points_;
  std::vector<Eigen::Vector3f> points_data_;
  ros::WallTimer camera_timer_, lidar_timer_;
};

struct Watch
{
  std::mutex mutex;
  std::vector<std::pair<ros::WallTime, FusedScore::ConstPtr>> fused;
  ros::Subscriber sub;

  explicit Watch(ros::NodeHandle& nh)
  {
    sub = nh.subscribe<FusedScore>("/fused", 1000, [this](const FusedScore::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex);
      fused.emplace_back(ros::WallTime::now(), m);
    });
  }
  /// Waits until a FusedScore arrives in which the cloud is present (the scorers run).
  bool waitForCloud(double seconds)
  {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < until)
    {
      {
        std::lock_guard<std::mutex> l(mutex);
        if (!fused.empty() && fused.back().first > ros::WallTime::now() - ros::WallDuration(0.5))
          for (const auto& s : fused.back().second->modalities)
            if (s.modality == "cloud" && s.present)
              return true;
      }
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }
  /// The longest silence of /fused and whether any message said CLEAR, since `from`.
  void since(const ros::WallTime& from, double& longest_gap, bool& clear)
  {
    std::lock_guard<std::mutex> l(mutex);
    ros::WallTime last = from;
    longest_gap = 0.0;
    clear = false;
    for (const auto& f : fused)
    {
      if (f.first < from)
        continue;
      longest_gap = std::max(longest_gap, (f.first - last).toSec());
      last = f.first;
      clear = clear || f.second->level == FusedScore::LEVEL_CLEAR;
    }
    longest_gap = std::max(longest_gap, (ros::WallTime::now() - last).toSec());
  }
};

bool kill9(const std::string& manager)
{
  int pid = 0;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(20.0);
  while (!ros::param::get(manager + "/pid", pid) && ros::WallTime::now() < until)
    ros::WallDuration(0.1).sleep();
  if (pid <= 1)
    return false;
  ros::param::del(manager + "/pid");  // the respawned manager sets its own
  return ::kill(pid, SIGKILL) == 0;
}
}  // namespace

TEST(CrashIsolation, TheFusedOutputSurvivesACrashOfEitherManager)
{
  ros::NodeHandle nh;
  Sensors sensors;
  Watch watch(nh);
  ASSERT_TRUE(watch.waitForCloud(60.0)) << "the pipeline did not come up";

  // 1. the scorers' manager dies: the fusion goes on publishing, blind but never CLEAR, and the
  //    respawned scorers bring the cloud back
  const ros::WallTime t1 = ros::WallTime::now();
  ASSERT_TRUE(kill9("/reliability_manager"));
  ros::WallDuration(1.0).sleep();
  ASSERT_TRUE(watch.waitForCloud(30.0)) << "the scorers did not come back";
  double gap = 0.0;
  bool clear = true;
  watch.since(t1, gap, clear);
  const double scorers_back = (ros::WallTime::now() - t1).toSec();
  EXPECT_LT(gap, 0.5) << "/fused stopped while the scorers were down";
  EXPECT_FALSE(clear) << "CLEAR while the scorers were down";

  // 2. the fusion's manager dies: /fused stops and comes back within seconds, never CLEAR
  const ros::WallTime t2 = ros::WallTime::now();
  ASSERT_TRUE(kill9("/fusion_manager"));
  ros::WallDuration(1.0).sleep();
  ASSERT_TRUE(watch.waitForCloud(30.0)) << "the fusion did not come back";
  watch.since(t2, gap, clear);
  EXPECT_LT(gap, 8.0) << "/fused was silent for " << gap << " s";
  EXPECT_FALSE(clear) << "CLEAR right after the fusion restarted, with a person in view";
  std::printf("crash isolation: scorers back after %.1f s (fused never silent); fused silent %.1f s after the "
              "fusion was killed\n",
              scorers_back, gap);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_crash_isolation");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
