// Reliability markers: the colour map for a reliable, an uncertain and a stale case, DELETE when the
// person is gone, and the whole simulated pipeline (simulators, fusion, markers in one manager).
#include <gtest/gtest.h>

#include <mutex>

#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include "reliability_fusion/FusedScore.h"

using reliability_fusion::FusedScore;

namespace
{
struct Sink
{
  std::mutex mutex;
  visualization_msgs::MarkerArray::ConstPtr last;
  std::size_t count = 0;
  ros::Subscriber sub;
  void attach(ros::NodeHandle& nh, const std::string& topic)
  {
    sub = nh.subscribe<visualization_msgs::MarkerArray>(topic, 10,
                                                        [this](const visualization_msgs::MarkerArray::ConstPtr& m) {
                                                          std::lock_guard<std::mutex> l(mutex);
                                                          last = m;
                                                          ++count;
                                                        });
  }
  visualization_msgs::MarkerArray::ConstPtr waitNext(double seconds = 5.0)
  {
    std::size_t before;
    {
      std::lock_guard<std::mutex> l(mutex);
      before = count;
    }
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < until)
    {
      {
        std::lock_guard<std::mutex> l(mutex);
        if (count > before)
          return last;
      }
      ros::WallDuration(0.01).sleep();
    }
    return nullptr;
  }
};

const visualization_msgs::Marker* find(const visualization_msgs::MarkerArray& a, const std::string& ns, int id)
{
  for (const auto& m : a.markers)
    if (m.ns == ns && m.id == id)
      return &m;
  return nullptr;
}

FusedScore::Ptr fused(double score, double variance, unsigned present, bool position, double age)
{
  FusedScore::Ptr f(new FusedScore);
  f->header.stamp = ros::Time::now();
  f->header.frame_id = "base_link";
  f->score = score;
  f->variance = variance;
  f->threshold = 0.75;
  f->num_present = present;
  f->level = score >= 0.7 ? FusedScore::LEVEL_BRAKE : FusedScore::LEVEL_SLOW;
  f->has_position = position;
  f->position.x = 2.0;
  reliability_fusion::ModalityState s;
  s.modality = "camera";
  s.present = present > 0;
  s.age = age;
  s.variance = 1e-4;
  s.has_position = position;
  s.position.x = 2.0;
  f->modalities.push_back(s);
  return f;
}

/// The same in robot mode: the colour follows the posterior variance, not the predicted one.
FusedScore::Ptr robot(FusedScore::Ptr f, double posterior_variance)
{
  f->mode = "robot";
  f->posterior_variance = posterior_variance;
  return f;
}
}  // namespace

TEST(Markers, TheColourMapForReliableUncertainAndStale)
{
  ros::NodeHandle nh;
  Sink sink;
  sink.attach(nh, "/crafted/markers");
  ros::Publisher pub = nh.advertise<FusedScore>("/crafted/fused", 10);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(20.0);
  while ((pub.getNumSubscribers() == 0 || sink.sub.getNumPublishers() == 0) && ros::WallTime::now() < until)
    ros::WallDuration(0.05).sleep();
  ASSERT_GT(pub.getNumSubscribers(), 0u);

  struct Case
  {
    const char* name;
    FusedScore::Ptr msg;
    float r, g, b;
  };
  const Case cases[] = {
    { "reliable", fused(0.9, 0.0004, 1, true, 0.0), 0.1f, 0.8f, 0.2f },   // green
    { "uncertain", fused(0.9, 0.01, 1, true, 0.0), 1.0f, 0.65f, 0.0f },   // amber: std 0.1
    { "robot reliable", robot(fused(0.9, 0.2, 1, true, 0.0), 0.0049), 0.1f, 0.8f, 0.2f },   // posterior std 0.07
    { "robot uncertain", robot(fused(0.9, 0.2, 1, true, 0.0), 0.0121), 1.0f, 0.65f, 0.0f },  // std 0.11
    { "stale", fused(0.9, 0.0004, 0, true, 2.0), 0.9f, 0.1f, 0.1f },      // red: prior only
  };
  for (const auto& c : cases)
  {
    pub.publish(c.msg);
    const auto a = sink.waitNext();
    ASSERT_TRUE(a) << c.name;
    const auto* body = find(*a, "person", 0);
    ASSERT_TRUE(body) << c.name;
    EXPECT_EQ(body->action, visualization_msgs::Marker::ADD);
    EXPECT_EQ(body->type, visualization_msgs::Marker::CYLINDER);
    EXPECT_FLOAT_EQ(body->color.r, c.r) << c.name;
    EXPECT_FLOAT_EQ(body->color.g, c.g) << c.name;
    EXPECT_FLOAT_EQ(body->color.b, c.b) << c.name;
    EXPECT_DOUBLE_EQ(body->pose.position.x, 2.0);
    ASSERT_TRUE(find(*a, "person", 2));
    EXPECT_NE(find(*a, "person", 2)->text.find("I=0.90"), std::string::npos);
    EXPECT_GT(body->lifetime.toSec(), 0.0) << "markers vanish when the fusion stops";
  }
  // stale data fades
  const auto* faded = find(*sink.last, "person", 0);
  EXPECT_LT(faded->color.a, 0.5f);
  // no position for one step: the markers stay (they expire by their lifetime)
  auto brief = fused(0.2, 0.0004, 1, false, 0.0);
  pub.publish(brief);
  const auto kept = sink.waitNext();
  ASSERT_TRUE(kept);
  EXPECT_FALSE(find(*kept, "person", 0)) << "no DELETE for a single step without position";
  // no position for longer than the timeout: the person is gone, DELETE
  auto later = fused(0.2, 0.0004, 1, false, 0.0);
  later->header.stamp = brief->header.stamp + ros::Duration(1.0);
  pub.publish(later);
  const auto gone = sink.waitNext();
  ASSERT_TRUE(gone);
  ASSERT_TRUE(find(*gone, "person", 0));
  EXPECT_EQ(find(*gone, "person", 0)->action, visualization_msgs::Marker::DELETE);
  EXPECT_EQ(find(*gone, "modalities", 0)->action, visualization_msgs::Marker::DELETE);
}

TEST(Markers, TheSimulatedPipelinePublishesAGreenPerson)
{
  ros::NodeHandle nh;
  Sink sink;
  sink.attach(nh, "/markers");
  // The simulated camera (p = 1, means hhhh, stds llll) is steady and high, the simulated cloud
  // (p = 2, stds hhhh) noisy: once the windows have filled the fused person is reliable (green),
  // the camera green, and the cloud mostly amber (a window of 12 noisy scores can look steady).
  std::size_t judged = 0, person_green = 0, camera_green = 0, cloud_amber = 0;
  double x = 0.0;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(40.0);
  const ros::WallTime settle = ros::WallTime::now() + ros::WallDuration(3.0);
  while (ros::WallTime::now() < until && judged < 40)
  {
    const auto a = sink.waitNext(2.0);
    if (!a || ros::WallTime::now() < settle)
      continue;
    const auto* body = find(*a, "person", 0);
    const auto* cam = find(*a, "modalities", 0);
    const auto* cloud = find(*a, "modalities", 1);
    if (!body || body->action != visualization_msgs::Marker::ADD || !cam || !cloud)
      continue;  // a step between the sensors' frames leaves a modality out
    ++judged;
    person_green += body->color.g == 0.8f ? 1 : 0;
    camera_green += cam->color.g == 0.8f ? 1 : 0;
    cloud_amber += cloud->color.r == 1.0f ? 1 : 0;
    x = body->pose.position.x;
  }
  ASSERT_GE(judged, 20u) << "too few MarkerArrays with the person and both modalities";
  EXPECT_GE(person_green, judged * 9 / 10) << "the person should be green (reliable)";
  EXPECT_GE(camera_green, judged * 9 / 10) << "the steady simulated camera is green";
  EXPECT_GE(cloud_amber, judged / 2) << "the noisy simulated cloud (sigma h) is amber";
  EXPECT_NEAR(x, 2.0, 0.25) << "at the reliability-weighted position";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_markers");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
