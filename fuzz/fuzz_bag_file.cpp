// Bag files: any bytes go through checkBagFile (the structural check score_clouds --bag and
// score_scans run before rosbag opens a bag), and a file that passes is read as the tools read it:
// rosbag opens it, checkBagTopic, then every message of the topic through readCheckedMessage and
// its conversion. rosbag's exceptions are the documented outcome; a crash (rosbag is Debian's
// build, not instrumented: a read out of bounds that crashes) or an abort is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include "fuzz_input.h"
#include "reliability_fusion/ros/bag_input.h"
#include "reliability_fusion/ros/conversions.h"
#include "reliability_fusion/ros/laser_scorer_ros.h"

namespace
{
const reliability_fusion_fuzz::ScratchFile scratch("bag", ".bag");
const std::string& path = scratch.path();

// One Bag for the whole run: its constructor loads rosbag's encryptor plugins (slow); the tools
// construct one per run too. Never destroyed: destroying it unloads the plugin library, and what
// rosbag 1.15.9 (Debian 11) leaves of the plugin's objects then shows as leaks of an unknown module.
rosbag::Bag& theBag()
{
  static rosbag::Bag* bag = new rosbag::Bag;
  return *bag;
}

void readTopic(const std::string& topic, bool clouds)
{
  rosbag::Bag& bag = theBag();
  bag.close();
  reliability_fusion::openBag(bag, path, topic);
  reliability_fusion::checkBagTopic(bag, path, topic,
                                    clouds ? "sensor_msgs/PointCloud2" : "sensor_msgs/LaserScan");
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topic)))
  {
    try
    {
      if (clouds)
        reliability_fusion::cloudToPoints(
            *reliability_fusion::readCheckedMessage<sensor_msgs::PointCloud2>(m, reliability_fusion::checkSerializedPointCloud2));
      else
        reliability_fusion::checkScan(reliability_fusion::planarScanFromMessage(
            *reliability_fusion::readCheckedMessage<sensor_msgs::LaserScan>(m, reliability_fusion::checkSerializedLaserScan)));
    }
    catch (const std::invalid_argument&)
    {
      // a corrupt message or a malformed cloud: the tools say so
    }
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  scratch.write(data, size);
  for (const bool clouds : { true, false })
  {
    try
    {
      readTopic(clouds ? "/cloud" : "/scan", clouds);
    }
    catch (const std::runtime_error&)
    {
      // refused by the check, or rosbag's own (BagException) or ros::serialization's exception
    }
  }
  return 0;
}
