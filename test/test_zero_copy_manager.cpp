// Reads the verdicts of the ZeroCopyProbe nodelets running in the manager with the scorers.
#include <gtest/gtest.h>

#include <ros/ros.h>

namespace
{
std::string verdict(const std::string& param)
{
  std::string result;
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::WallTime::now() < until && !ros::param::get(param, result))
    ros::WallDuration(0.1).sleep();
  return result.empty() ? "no verdict from the probe" : result;
}
}  // namespace

TEST(ZeroCopyManager, TheCameraScorerNodeletReceivesThePublishedImage)
{
  EXPECT_EQ(verdict("/cam/probe/result"), "zero copy");
}

TEST(ZeroCopyManager, TheCloudScorerNodeletReceivesThePublishedCloud)
{
  EXPECT_EQ(verdict("/pc/probe/result"), "zero copy");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_zero_copy_manager");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
