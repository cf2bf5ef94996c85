// Zero copy inside a nodelet manager: this test process runs nodelet::Loader — the class the
// `nodelet manager` executable is made of — loads the camera and cloud scorer plugins by name
// through pluginlib, publishes images and clouds as boost::shared_ptr from the same process, and
// checks that each scorer holds the very object it published (use_count > 1 while the scorer keeps
// it, back to 1 once it has moved on to the next one).
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <string>

#include <nodelet/loader.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include "reliability_fusion/ModalityScore.h"

namespace
{
sensor_msgs::ImagePtr image(const ros::Time& stamp)
{
  sensor_msgs::ImagePtr img(new sensor_msgs::Image);
  img->header.stamp = stamp;
  img->header.frame_id = "camera";
  img->encoding = "bgr8";
  img->width = 160;
  img->height = 120;
  img->step = 480;
  img->data.assign(480 * 120, 90);
  return img;
}

sensor_msgs::PointCloud2Ptr cloud(const ros::Time& stamp)
{
  sensor_msgs::PointCloud2Ptr c(new sensor_msgs::PointCloud2);
  c->header.stamp = stamp;
  c->header.frame_id = "lidar";
  sensor_msgs::PointCloud2Modifier m(*c);
  m.setPointCloud2FieldsByString(1, "xyz");
  m.resize(500);
  return c;
}

/// Publishes three messages made by `make` on `topic` of namespace `ns`, where the nodelet `type`
/// runs in `manager`; returns "zero copy" or what went wrong.
template <class Msg, class Make>
std::string probe(nodelet::Loader& manager, const std::string& ns, const std::string& type, const std::string& topic,
                  Make make)
{
  ros::NodeHandle nh(ns);
  if (!manager.load("/" + ns + "/scorer", type, nodelet::M_string(), nodelet::V_string()))
    return "the manager could not load " + type;
  std::mutex mutex;
  ros::Time last_score;
  ros::Subscriber sub = nh.subscribe<reliability_fusion::ModalityScore>(
      "score", 10, [&](const reliability_fusion::ModalityScore::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        last_score = m->header.stamp;
      });
  ros::Publisher pub = nh.advertise<Msg>(topic, 5);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(20.0);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < until)
    ros::WallDuration(0.05).sleep();
  boost::shared_ptr<const Msg> previous;
  for (int i = 1; i <= 3; ++i)
  {
    const ros::Time stamp(1000 + i, 0);
    boost::shared_ptr<const Msg> msg = make(stamp);
    pub.publish(msg);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    bool scored = false;
    while (!scored && ros::WallTime::now() < deadline)
    {
      ros::WallDuration(0.01).sleep();
      std::lock_guard<std::mutex> l(mutex);
      scored = last_score == stamp;
    }
    if (!scored)
      return "no score for message " + std::to_string(i);
    ros::WallDuration(0.05).sleep();
    if (msg.use_count() < 2)
      return "message " + std::to_string(i) + " was copied (use_count " + std::to_string(msg.use_count()) + ")";
    if (previous && previous.use_count() != 1)
      return "message " + std::to_string(i - 1) + " is still shared after the next one";
    previous = msg;
  }
  manager.unload("/" + ns + "/scorer");
  return "zero copy";
}
}  // namespace

TEST(ZeroCopyManager, TheCameraScorerNodeletReceivesThePublishedImage)
{
  nodelet::Loader manager(false);
  // every image scored at once (the asynchronous default has no verdict before its first scan)
  ros::param::set("/cam/scorer/full_scan_thread", false);
  EXPECT_EQ(probe<sensor_msgs::Image>(manager, "cam", "reliability_fusion/CameraScorerNodelet", "image", image),
            "zero copy");
}

TEST(ZeroCopyManager, TheCloudScorerNodeletReceivesThePublishedCloud)
{
  ros::param::set("/pc/scorer/base_frame", std::string(""));
  nodelet::Loader manager(false);
  EXPECT_EQ(probe<sensor_msgs::PointCloud2>(manager, "pc", "reliability_fusion/CloudScorerNodelet", "points", cloud),
            "zero copy");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_zero_copy_manager");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
