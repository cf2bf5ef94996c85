// Zero copy: inside one process — what a nodelet manager is — the image the camera scorer holds
// is the very object the driver published (no serialisation, no copy), and a bgr8 image is
// scored in place (cv_bridge shares its buffer: test_camera_image_conversion).
#include <gtest/gtest.h>

#include <atomic>

#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/ros/camera_scorer_ros.h"
#include "reliability_fusion/ros/cloud_scorer_ros.h"

#include <sensor_msgs/point_cloud2_iterator.h>

TEST(CameraZeroCopy, TheScorerReceivesThePublishedObject)
{
  ros::NodeHandle nh("zero_copy");
  ros::NodeHandle pnh("~");
  // The transport is under test, not the detector: HOG starts in milliseconds where the default
  // SSD takes ~1 s to load, and a slower first test made the cloud half below see its subscription
  // linked twice (a roscpp timing race, 2 subscribers on cloud_zero_copy/points).
  pnh.setParam("detectors", std::string("hog"));
  pnh.setParam("full_scan_thread", false);  // a score for every image (the default has none before its first scan)
  reliability_fusion::CameraScorerRos scorer(nh, pnh, "zero_copy_scorer");
  scorer.initialize();
  std::atomic<int> scores{ 0 };
  ros::Subscriber sub = nh.subscribe<reliability_fusion::ModalityScore>(
      "score", 10, [&](const reliability_fusion::ModalityScore::ConstPtr&) { ++scores; });
  ros::Publisher pub = nh.advertise<sensor_msgs::Image>("image", 10);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.05).sleep();
  ASSERT_EQ(pub.getNumSubscribers(), 1u);
  for (int i = 0; i < 3; ++i)
  {
    sensor_msgs::ImagePtr img(new sensor_msgs::Image);
    img->header.stamp = ros::Time::now();
    img->encoding = "bgr8";
    img->width = 320;
    img->height = 240;
    img->step = 320 * 3;
    img->data.assign(img->step * img->height, static_cast<uint8_t>(40 * i));
    const int before = scores;
    pub.publish(img);
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(5.0);
    while (scores == before && ros::WallTime::now() < until)
      ros::WallDuration(0.01).sleep();
    ASSERT_GT(scores, before) << "no score for image " << i;
    EXPECT_EQ(scorer.lastImage().get(), img.get()) << "the scorer got a copy of image " << i;
    EXPECT_EQ(scorer.lastImage()->data.data(), img->data.data());
  }
}

TEST(CloudZeroCopy, TheScorerReceivesThePublishedObject)
{
  ros::NodeHandle nh("cloud_zero_copy");
  ros::NodeHandle pnh("~cloud");
  pnh.setParam("base_frame", std::string(""));
  reliability_fusion::CloudScorerRos scorer(nh, pnh, "zero_copy_cloud_scorer");
  scorer.initialize();
  std::atomic<int> scores{ 0 };
  ros::Subscriber sub = nh.subscribe<reliability_fusion::ModalityScore>(
      "score", 10, [&](const reliability_fusion::ModalityScore::ConstPtr&) { ++scores; });
  ros::Publisher pub = nh.advertise<sensor_msgs::PointCloud2>("points", 10);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < deadline)
    ros::WallDuration(0.05).sleep();
  // >= 1: roscpp sometimes links an in-process subscription twice (seen in 1 of 3 rostest runs);
  // the zero copy checked below holds either way
  ASSERT_GE(pub.getNumSubscribers(), 1u);
  sensor_msgs::PointCloud2::Ptr cloud(new sensor_msgs::PointCloud2);
  cloud->header.stamp = ros::Time::now();
  cloud->header.frame_id = "lidar";
  sensor_msgs::PointCloud2Modifier m(*cloud);
  m.setPointCloud2FieldsByString(1, "xyz");
  m.resize(1000);
  pub.publish(cloud);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(5.0);
  while (scores == 0 && ros::WallTime::now() < until)
    ros::WallDuration(0.01).sleep();
  ASSERT_GT(scores, 0);
  EXPECT_EQ(scorer.lastCloud().get(), cloud.get()) << "the scorer got a copy of the cloud";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_camera_zero_copy");
  // Held for the whole run: otherwise roscpp shuts the node down when a test's last NodeHandle goes
  // and restarts it for the next test.
  ros::NodeHandle keep_node_alive;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
