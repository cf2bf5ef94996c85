// make_demo_bag: builds the demo bag on the user's machine (nothing large is committed).
//   /camera/image_raw, /camera/camera_info  real frames of Debian's vtest.avi (people walking)
//   /lidar/points                           a generated 32-beam scan of a hallway with a person
//                                           walking towards the robot from 10 m to 2 m; the cloud is
//                                           clean, then sparse and noisy (a low-reflectivity coat:
//                                           70% dropout, 5 cm range noise), then clean again
//   /tf_static                              base_link -> lidar (1.0 m up), base_link -> camera_optical
// Deterministic for a seed. Usage: make_demo_bag OUT.bag [--seconds S (12)] [--rate HZ (10)] [--seed N (1)]
//                                  [--video vtest.avi]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/TransformStamped.h>
#include <opencv2/videoio.hpp>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include "reliability_fusion/cloud/synthetic_scene.h"
#include "reliability_fusion/ros/conversions.h"

using namespace reliability_fusion;

int main(int argc, char** argv)
{
  std::string out, video = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";
  double seconds = 12.0, rate = 10.0;
  unsigned seed = 1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
    {
      std::cout << "usage: make_demo_bag OUT.bag [--seconds S (12)] [--rate HZ (10)] [--seed N (1)] [--video FILE]\n";
      return 0;
    }
    if (a.rfind("--", 0) == 0 && i + 1 < argc)
    {
      const std::string v = argv[++i];
      if (a == "--seconds") seconds = std::atof(v.c_str());
      else if (a == "--rate") rate = std::atof(v.c_str());
      else if (a == "--seed") seed = static_cast<unsigned>(std::atoi(v.c_str()));
      else if (a == "--video") video = v;
      else
      {
        std::cerr << "make_demo_bag: unknown option " << a << "\n";
        return 2;
      }
      continue;
    }
    out = a;
  }
  if (out.empty() || !(seconds > 0.0) || !(rate > 0.0 && rate <= 30.0))
  {
    std::cerr << "make_demo_bag: usage: make_demo_bag OUT.bag [--seconds S] [--rate HZ (0, 30]] [--seed N]\n";
    return 2;
  }
  cv::VideoCapture cap(video);
  if (!cap.isOpened())
  {
    std::cerr << "make_demo_bag: cannot read " << video << " (scripts/install-deps installs opencv-doc)\n";
    return 2;
  }
  ros::Time::init();
  rosbag::Bag bag(out, rosbag::bagmode::Write);
  const ros::Time t0(1700000000, 0);

  // static transforms
  tf2_msgs::TFMessage tf;
  geometry_msgs::TransformStamped lidar;
  lidar.header.stamp = t0;
  lidar.header.frame_id = "base_link";
  lidar.child_frame_id = "lidar";
  lidar.transform.translation.z = 1.0;
  lidar.transform.rotation.w = 1.0;
  tf.transforms.push_back(lidar);
  geometry_msgs::TransformStamped cam;
  cam.header.stamp = t0;
  cam.header.frame_id = "base_link";
  cam.child_frame_id = "camera_optical";
  cam.transform.translation.z = 1.2;
  // optical frame: z forward (= base x), x right (= -base y), y down (= -base z)
  cam.transform.rotation.x = -0.5;
  cam.transform.rotation.y = 0.5;
  cam.transform.rotation.z = -0.5;
  cam.transform.rotation.w = 0.5;
  tf.transforms.push_back(cam);
  bag.write("/tf_static", t0, tf);

  std::mt19937 rng(seed);
  const int frames = static_cast<int>(std::round(seconds * rate));
  LidarModel l;
  l.beams = 32;
  l.min_elevation_deg = -25.0f;
  l.max_elevation_deg = 10.0f;
  l.azimuth_steps = 450;
  l.min_azimuth_deg = -90.0f;
  l.max_azimuth_deg = 90.0f;
  for (int k = 0; k < frames; ++k)
  {
    const ros::Time t = t0 + ros::Duration(k / rate);
    cv::Mat frame;
    if (!cap.read(frame))
    {
      cap.set(cv::CAP_PROP_POS_FRAMES, 0);
      cap.read(frame);
    }
    cv_bridge::CvImage img(std_msgs::Header(), "bgr8", frame);
    img.header.stamp = t;
    img.header.frame_id = "camera_optical";
    bag.write("/camera/image_raw", t, img.toImageMsg());
    sensor_msgs::CameraInfo info;
    info.header = img.header;
    info.width = static_cast<uint32_t>(frame.cols);
    info.height = static_cast<uint32_t>(frame.rows);
    const double f = 500.0, cx = frame.cols / 2.0, cy = frame.rows / 2.0;
    info.K = { f, 0, cx, 0, f, cy, 0, 0, 1 };
    info.P = { f, 0, cx, 0, 0, f, cy, 0, 0, 0, 1, 0 };
    info.R = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    info.D = { 0, 0, 0, 0, 0 };
    info.distortion_model = "plumb_bob";
    bag.write("/camera/camera_info", t, info);

    // the cloud: the person walks from 10 m to 2 m; the middle third is sparse and noisy
    const double progress = static_cast<double>(k) / std::max(1, frames - 1);
    SyntheticScene scene;
    scene.wall_y = 2.5f;
    scene.addPerson(static_cast<float>(10.0 - 8.0 * progress), 0.3f);
    scene.addPole(6.0f, -1.8f);
    LidarModel model = l;
    const bool degraded = progress >= 1.0 / 3.0 && progress < 2.0 / 3.0;
    model.dropout = degraded ? 0.7f : 0.0f;
    model.range_noise = degraded ? 0.05f : 0.01f;
    const auto pts = scanScene(scene, model, Eigen::Vector3f(0, 0, 1.0f), rng);
    std_msgs::Header header;
    header.stamp = t;
    header.frame_id = "lidar";
    const sensor_msgs::PointCloud2 cloud = pointsToCloud(header, pts);
    bag.write("/lidar/points", t, cloud);
  }
  bag.close();
  std::printf("make_demo_bag: wrote %s: %d frames at %.1f Hz (%.1f s), seed %u\n", out.c_str(), frames, rate, seconds,
              seed);
  return 0;
}
