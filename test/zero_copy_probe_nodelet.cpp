// A test-only nodelet that shows zero copy inside a nodelet manager: it publishes an image (or a
// cloud) as a boost::shared_ptr, waits for the scorer's score for that stamp (the scorer, in the
// same manager, keeps the newest input it received), and checks that the scorer holds the very
// object it published (use_count > 1 while the scorer keeps it, back to 1 once the scorer has
// moved on to the next one). It reports the verdict on the parameter ~result ("zero copy" or what
// went wrong), for the rostest to read.
#include <atomic>
#include <mutex>
#include <thread>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include "reliability_fusion/ModalityScore.h"

namespace reliability_fusion
{

class ZeroCopyProbe : public nodelet::Nodelet
{
public:
  ~ZeroCopyProbe() override
  {
    if (worker_.joinable())
      worker_.join();
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    getPrivateNodeHandle().param("type", type_, std::string("image"));
    if (type_ == "image")
      pub_ = nh.advertise<sensor_msgs::Image>("image", 5);
    else
      pub_ = nh.advertise<sensor_msgs::PointCloud2>("points", 5);
    sub_ = nh.subscribe<ModalityScore>("score", 10, [this](const ModalityScore::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex_);
      last_score_stamp_ = m->header.stamp;
    });
    worker_ = std::thread([this] { run(); });
  }

  boost::shared_ptr<const void> make(const ros::Time& stamp)
  {
    if (type_ == "image")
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
    sensor_msgs::PointCloud2Ptr c(new sensor_msgs::PointCloud2);
    c->header.stamp = stamp;
    c->header.frame_id = "lidar";
    sensor_msgs::PointCloud2Modifier m(*c);
    m.setPointCloud2FieldsByString(1, "xyz");
    m.resize(500);
    return c;
  }

  bool waitForScore(const ros::Time& stamp)
  {
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(10.0);
    while (ros::ok() && ros::WallTime::now() < until)
    {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (last_score_stamp_ == stamp)
          return true;
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  void run()
  {
    ros::NodeHandle pnh = getPrivateNodeHandle();
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(20.0);
    while (ros::ok() && pub_.getNumSubscribers() == 0 && ros::WallTime::now() < until)
      ros::WallDuration(0.05).sleep();
    std::string result = "zero copy";
    boost::shared_ptr<const void> previous;
    for (int i = 1; i <= 3 && ros::ok(); ++i)
    {
      const ros::Time stamp(1000 + i, 0);
      boost::shared_ptr<const void> msg = make(stamp);
      if (type_ == "image")
        pub_.publish(boost::static_pointer_cast<const sensor_msgs::Image>(msg));
      else
        pub_.publish(boost::static_pointer_cast<const sensor_msgs::PointCloud2>(msg));
      if (!waitForScore(stamp))
      {
        result = "no score for message " + std::to_string(i);
        break;
      }
      ros::WallDuration(0.05).sleep();
      // the scorer holds the newest input: if it got this very object, the count is > 1
      if (msg.use_count() < 2)
      {
        result = "message " + std::to_string(i) + " was copied (use_count " + std::to_string(msg.use_count()) + ")";
        break;
      }
      if (previous && previous.use_count() != 1)
      {
        result = "message " + std::to_string(i - 1) + " is still shared after the next one";
        break;
      }
      previous = msg;
    }
    NODELET_INFO("zero-copy probe (%s): %s", type_.c_str(), result.c_str());
    pnh.setParam("result", result);
  }

  std::string type_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  std::mutex mutex_;
  ros::Time last_score_stamp_;
  std::thread worker_;
};

}  // namespace reliability_fusion

PLUGINLIB_EXPORT_CLASS(reliability_fusion::ZeroCopyProbe, nodelet::Nodelet)
