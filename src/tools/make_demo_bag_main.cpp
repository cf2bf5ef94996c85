// make_demo_bag: builds the demo bag on the user's machine (nothing large is committed). The scene
// follows a person who comes and goes:
//   first quarter   nobody in view: the camera sees the empty scene (the per-pixel median of Debian's
//                   vtest.avi, i.e. its real background without the walkers), the LiDAR an empty hallway
//   middle half     people in view: real vtest.avi frames; a generated 32-beam LiDAR scan of a person
//                   walking towards the robot from 10 m to 2 m, clean, then sparse and noisy (a
//                   low-reflectivity coat: 70% dropout, 5 cm range noise), then clean again
//   last quarter    nobody again (the background; the empty hallway)
//   /tf_static      base_link -> lidar (1.0 m up), base_link -> camera_optical (1.2 m up)
//                   (and base_link -> laser, 0.3 m up, with --laser-rate)
// With --laser-rate, also a 2-D laser at knee height (/scan, 720 beams over 270 degrees) of the
// same hallway: the walker's legs (swinging with each step) while the person is in view.
// Deterministic for a seed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <cv_bridge/cv_bridge.h>
#include <geometry_msgs/TransformStamped.h>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include "reliability_fusion/cloud/synthetic_scene.h"
#include "reliability_fusion/common/parameter_error.h"
#include "reliability_fusion/io/command_line.h"
#include "reliability_fusion/laser/synthetic_scan.h"
#include "reliability_fusion/ros/conversions.h"

using namespace reliability_fusion;

namespace
{
const char* kUsage =
    "usage: make_demo_bag OUT.bag [options]\n"
    "Writes the demo bag: nobody (first quarter), people (middle half), nobody (last quarter); the\n"
    "camera from Debian's vtest.avi (its median background while nobody is in view), a generated\n"
    "32-beam LiDAR of a hallway, /tf_static.\n"
    "  --seconds S        length, in (0, 3600] (default 16)\n"
    "  --camera-rate HZ   camera frames per second, in (0, 60] (default 15)\n"
    "  --lidar-rate HZ    LiDAR scans per second, in (0, 60] (default 10)\n"
    "  --rate HZ          both rates at once\n"
    "  --laser-rate HZ    also a 2-D laser (/scan) at this rate, in (0, 60] (default 0: none)\n"
    "  --seed N           seed of the LiDAR noise (default 1)\n"
    "  --video FILE       the video (default /usr/share/doc/opencv-doc/examples/data/vtest.avi)\n"
    "  --no-tf            leave /tf_static out (a bag as recorded on a robot without tf)\n"
    "exit status: 0 ok, 2 bad option or unreadable video (a one-line message)\n";

struct Options
{
  std::string out, video = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";
  double seconds = 16.0, camera_rate = 15.0, lidar_rate = 10.0, laser_rate = 0.0;
  unsigned seed = 1;
  bool tf = true;
};

Options parse(const std::vector<std::string>& args, bool& help)
{
  const CommandLine cl(args,
                       { "--seconds", "--camera-rate", "--lidar-rate", "--laser-rate", "--rate", "--seed", "--video" },
                       { "--no-tf" });
  help = cl.help();
  Options o;
  o.seconds = cl.number("--seconds", o.seconds);
  o.camera_rate = o.lidar_rate = cl.number("--rate", 0.0);
  if (!cl.value("--rate"))
  {
    o.camera_rate = 15.0;
    o.lidar_rate = 10.0;
  }
  o.camera_rate = cl.number("--camera-rate", o.camera_rate);
  o.lidar_rate = cl.number("--lidar-rate", o.lidar_rate);
  o.laser_rate = cl.number("--laser-rate", 0.0);
  o.seed = static_cast<unsigned>(std::min<std::size_t>(cl.count("--seed", 1), 0xffffffffu));
  if (const auto v = cl.value("--video"))
    o.video = *v;
  o.tf = !cl.flag("--no-tf");
  if (help)
    return o;
  if (cl.positionals().size() != 1)
    throw std::invalid_argument("give exactly one output bag (see --help)");
  o.out = cl.positionals()[0];
  if (!(o.seconds > 0.0 && o.seconds <= 3600.0))
    throw std::invalid_argument(parameterError("--seconds", o.seconds, "in (0, 3600]"));
  for (double r : { o.camera_rate, o.lidar_rate })
    if (!(r > 0.0 && r <= 60.0))
      throw std::invalid_argument(parameterError("--camera-rate/--lidar-rate", r, "in (0, 60] Hz"));
  if (cl.value("--laser-rate") && !(o.laser_rate > 0.0 && o.laser_rate <= 60.0))
    throw std::invalid_argument(parameterError("--laser-rate", o.laser_rate, "in (0, 60] Hz"));
  return o;
}

tf2_msgs::TFMessage staticTransforms(const ros::Time& t0, bool laser)
{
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
  if (laser)
  {
    geometry_msgs::TransformStamped l = lidar;
    l.child_frame_id = "laser";
    l.transform.translation.z = 0.3;
    tf.transforms.push_back(l);
  }
  return tf;
}

/// The scene without its walkers: the per-pixel median of frames spread over the whole video.
cv::Mat medianBackground(cv::VideoCapture& cap)
{
  const int total = std::max(1, static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT)));
  std::vector<cv::Mat> samples;
  for (int k = 0; k < 31; ++k)
  {
    cap.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(k) * total / 31);
    cv::Mat f;
    if (cap.read(f) && !f.empty())
      samples.push_back(f.clone());
  }
  cap.set(cv::CAP_PROP_POS_FRAMES, 0);
  if (samples.empty())
    throw std::runtime_error("the video has no frame");
  cv::Mat out = samples[0].clone();
  std::vector<uint8_t> v(samples.size());
  for (int i = 0; i < out.rows; ++i)
    for (int j = 0; j < out.cols * out.channels(); ++j)
    {
      for (std::size_t s = 0; s < samples.size(); ++s)
        v[s] = samples[s].ptr<uint8_t>(i)[j];
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      out.ptr<uint8_t>(i)[j] = v[v.size() / 2];
    }
  return out;
}

void writeImage(rosbag::Bag& bag, const cv::Mat& frame, const ros::Time& t)
{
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
}

/// The LiDAR scan at `phase` in [0, 1) of the whole bag.
sensor_msgs::PointCloud2 lidarScan(double phase, const ros::Time& t, std::mt19937& rng)
{
  LidarModel model;
  model.beams = 32;
  model.min_elevation_deg = -25.0f;
  model.max_elevation_deg = 10.0f;
  model.azimuth_steps = 450;
  model.min_azimuth_deg = -90.0f;
  model.max_azimuth_deg = 90.0f;
  SyntheticScene scene;
  scene.wall_y = 2.5f;
  scene.addPole(6.0f, -1.8f);
  if (phase >= 0.25 && phase < 0.75)
  {
    const double progress = (phase - 0.25) / 0.5;  // the person walks from 10 m to 2 m
    scene.addPerson(static_cast<float>(10.0 - 8.0 * progress), 0.3f);
    const bool degraded = progress >= 1.0 / 3.0 && progress < 2.0 / 3.0;
    model.dropout = degraded ? 0.7f : 0.0f;
    model.range_noise = degraded ? 0.05f : 0.01f;
  }
  const auto pts = scanScene(scene, model, Eigen::Vector3f(0, 0, 1.0f), rng);
  std_msgs::Header header;
  header.stamp = t;
  header.frame_id = "lidar";
  return pointsToCloud(header, pts);
}

/// The 2-D laser scan at `phase` in [0, 1) of the whole bag, `t` seconds into it: the hallway's
/// walls and pole at knee height; the walker (as in lidarScan) with legs swinging 0.3 m a step.
sensor_msgs::LaserScan laserScan(double phase, double t, const ros::Time& stamp, std::mt19937& rng)
{
  PlanarScene scene;
  scene.addWall({ -1.0f, 2.5f }, { 30.0f, 2.5f });
  scene.addWall({ -1.0f, -2.5f }, { 30.0f, -2.5f });
  scene.circles.push_back({ Eigen::Vector2f(6.0f, -1.8f), 0.05f });  // the pole
  if (phase >= 0.25 && phase < 0.75)
  {
    const double progress = (phase - 0.25) / 0.5;
    const float stride = static_cast<float>(0.3 * std::sin(2.0 * M_PI * 0.9 * t));  // ~0.9 steps a second per leg
    scene.addPerson(static_cast<float>(10.0 - 8.0 * progress), 0.3f, static_cast<float>(M_PI), stride);
  }
  LaserModel model;  // 720 beams over 270 degrees, 20 m
  const PlanarScan s = scanPlanarScene(scene, model, rng, stamp.toSec());
  sensor_msgs::LaserScan msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = "laser";
  msg.angle_min = s.angle_min;
  msg.angle_max = s.angle_max;
  msg.angle_increment = s.angle_increment;
  msg.range_min = s.range_min;
  msg.range_max = s.range_max;
  msg.ranges = s.ranges;
  msg.intensities = s.intensities;
  return msg;
}

int run(const Options& o)
{
  requireRegularFile(o.video);
  cv::VideoCapture cap(o.video);
  if (!cap.isOpened())
    throw std::runtime_error("cannot read the video '" + o.video + "' (scripts/install-deps installs opencv-doc)");
  const cv::Mat background = medianBackground(cap);
  ros::Time::init();
  rosbag::Bag bag(o.out, rosbag::bagmode::Write);
  const ros::Time t0(1700000000, 0);
  if (o.tf)
    bag.write("/tf_static", t0, staticTransforms(t0, o.laser_rate > 0.0));
  std::mt19937 rng(o.seed), laser_rng(o.seed + 1);
  const int images = static_cast<int>(std::round(o.seconds * o.camera_rate));
  const int scans = static_cast<int>(std::round(o.seconds * o.lidar_rate));
  const int laser_scans = o.laser_rate > 0.0 ? static_cast<int>(std::round(o.seconds * o.laser_rate)) : 0;
  int k = 0, j = 0, m = 0;
  while (k < images || j < scans || m < laser_scans)
  {
    const double ti = k < images ? k / o.camera_rate : 1e300, tl = j < scans ? j / o.lidar_rate : 1e300;
    const double ts = m < laser_scans ? m / o.laser_rate : 1e300;
    if (ti <= tl && ti <= ts)
    {
      const double phase = ti / o.seconds;
      cv::Mat frame;
      if (phase >= 0.25 && phase < 0.75 && !cap.read(frame))
      {
        cap.set(cv::CAP_PROP_POS_FRAMES, 0);
        cap.read(frame);
      }
      writeImage(bag, frame.empty() ? background : frame, t0 + ros::Duration(ti));
      ++k;
    }
    else if (tl <= ts)
    {
      bag.write("/lidar/points", t0 + ros::Duration(tl), lidarScan(tl / o.seconds, t0 + ros::Duration(tl), rng));
      ++j;
    }
    else
    {
      bag.write("/scan", t0 + ros::Duration(ts), laserScan(ts / o.seconds, ts, t0 + ros::Duration(ts), laser_rng));
      ++m;
    }
  }
  bag.close();
  std::printf("make_demo_bag: wrote %s: %.1f s, %d images at %.1f Hz, %d scans at %.1f Hz, %d laser scans, seed %u "
              "(nobody, people from %.1f s to %.1f s, nobody)\n",
              o.out.c_str(), o.seconds, images, o.camera_rate, scans, o.lidar_rate, laser_scans, o.seed,
              0.25 * o.seconds, 0.75 * o.seconds);
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  return guardedMain("make_demo_bag", std::cerr, [&]() {
    bool help = false;
    const Options o = parse(args, help);
    if (help)
    {
      std::cout << kUsage;
      return 0;
    }
    return run(o);
  });
}
