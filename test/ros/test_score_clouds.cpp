// score_clouds, the offline tool, on files and bags this test writes (rosbag C++ API, no master):
// good clouds are scored; every hostile or damaged input (issue 13's attacks) ends in exit status
// 2 with one line naming the file and what is wrong, fast and within 1 GB of address space; a bag
// with malformed clouds skips and counts them.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include <geometry_msgs/PoseArray.h>
#include <rosbag/bag.h>
#include <sensor_msgs/PointCloud2.h>
#include <sys/stat.h>
#include <topic_tools/shape_shifter.h>
#include <unistd.h>

#include "reliability_fusion/cloud/synthetic_scene.h"
#include "reliability_fusion/ros/conversions.h"

namespace
{
struct ToolRun
{
  int status;
  std::string out, err;
  double seconds;
};

std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<std::string> lines(const std::string& text)
{
  std::vector<std::string> v;
  std::stringstream s(text);
  for (std::string l; std::getline(s, l);)
    v.push_back(l);
  return v;
}

// The tool with at most 1 GB of address space (the attacks used to take gigabytes).
ToolRun run(const std::string& args)
{
  const std::string out = testing::TempDir() + "score_clouds.out", err = testing::TempDir() + "score_clouds.err";
  const auto t0 = std::chrono::steady_clock::now();
  const int raw = std::system(("(ulimit -v 1000000; exec " + std::string(SCORE_CLOUDS_EXECUTABLE) + " " + args +
                               ") > " + out + " 2> " + err).c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return { WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err), s };
}

std::string file(const std::string& name, const std::string& bytes)
{
  const std::string path = testing::TempDir() + "score_clouds_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string u32(std::uint32_t v)
{
  return std::string(reinterpret_cast<const char*>(&v), 4);
}

std::string pcd(const std::string& width, const std::string& count, const std::string& data)
{
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT " + count + "\nWIDTH " + width +
         "\nHEIGHT 1\nPOINTS " + width + "\nDATA " + data + "\n";
}

// A person 4 m ahead on a floor, seen by a 16-beam LiDAR 1.7 m up.
std::vector<Eigen::Vector3f> personScene(unsigned seed)
{
  reliability_fusion::SyntheticScene scene;
  scene.addPerson(4.0f, 0.0f);
  reliability_fusion::LidarModel lidar;
  lidar.beams = 16;
  lidar.azimuth_steps = 720;
  lidar.min_azimuth_deg = -60.0f;
  lidar.max_azimuth_deg = 60.0f;
  lidar.max_range = 20.0f;
  std::mt19937 rng(seed);
  return reliability_fusion::scanScene(scene, lidar, Eigen::Vector3f(0, 0, 1.7f), rng);
}

sensor_msgs::PointCloud2 sceneCloud(int k)
{
  const auto points = personScene(static_cast<unsigned>(k + 1));
  std_msgs::Header h;
  h.stamp = ros::Time(100.0 + 0.1 * k);
  h.frame_id = "lidar";
  return reliability_fusion::pointsToCloud(h, points);
}

template <class M>
std::string serialized(const M& m)
{
  std::vector<std::uint8_t> b(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(b.data(), static_cast<std::uint32_t>(b.size()));
  ros::serialization::serialize(out, m);
  return std::string(b.begin(), b.end());
}

// `bytes` written as a sensor_msgs/PointCloud2 message, whatever they hold.
void writeRaw(rosbag::Bag& bag, const std::string& topic, const ros::Time& t, std::string bytes)
{
  topic_tools::ShapeShifter s;
  s.morph(ros::message_traits::md5sum<sensor_msgs::PointCloud2>(), ros::message_traits::datatype<sensor_msgs::PointCloud2>(),
          ros::message_traits::definition<sensor_msgs::PointCloud2>(), "");
  ros::serialization::IStream in(reinterpret_cast<std::uint8_t*>(&bytes[0]), static_cast<std::uint32_t>(bytes.size()));
  s.read(in);
  bag.write(topic, t, s);
}

// 4 clouds on /cloud (the third replaced by `third` when given), a PoseArray on /legs.
std::string writeBag(const std::string& name, const std::string* third = nullptr, bool malformed_third = false)
{
  const std::string path = testing::TempDir() + name;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (int k = 0; k < 4; ++k)
  {
    sensor_msgs::PointCloud2 c = sceneCloud(k);
    if (k == 2 && third)
      writeRaw(bag, "/cloud", c.header.stamp, *third);
    else
    {
      if (k == 2 && malformed_third)
        c.row_step += 4;
      bag.write("/cloud", c.header.stamp, c);
    }
    bag.write("/legs", c.header.stamp, geometry_msgs::PoseArray());
  }
  bag.close();
  return path;
}

// A copy of `bag` whose first index entry points 16 MB past its chunk.
std::string damageIndex(const std::string& bag)
{
  std::string b = slurp(bag);
  for (std::size_t pos = 13; pos + 8 <= b.size();)
  {
    std::uint32_t header, data;
    std::memcpy(&header, &b[pos], 4);
    std::memcpy(&data, &b[pos + 4 + header], 4);
    if (b.substr(pos + 4, header).find(std::string("op=\x04", 4)) != std::string::npos)
    {
      b.replace(pos + 8 + header + 8, 4, u32(0x00ffffffu));
      break;
    }
    pos += 8 + header + data;
  }
  return file("damaged_index.bag", b);
}

void expectRefused(const std::string& args, const std::string& says)
{
  const ToolRun r = run(args);
  EXPECT_EQ(r.status, 2) << args << " said: " << r.err;
  EXPECT_NE(r.err.find(says), std::string::npos) << args << " said: " << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << args << " said: " << r.err;
  EXPECT_EQ(r.err.rfind("score_clouds: ", 0), 0u) << r.err;
  EXPECT_LT(r.seconds, 5.0) << args;
}
}  // namespace

TEST(ScoreClouds, PcdFilesAreScored)
{
  const auto points = personScene(3);
  std::string data;
  for (const auto& p : points)
    data += std::string(reinterpret_cast<const char*>(p.data()), 12);
  const std::string path = file("person.pcd", pcd(std::to_string(points.size()), "1 1 1", "binary") + data);
  const ToolRun r = run(path + " " + path);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "stamp,detected,score,x,y,z,points");
  EXPECT_NE(r.err.find("2 clouds"), std::string::npos) << r.err;
}

TEST(ScoreClouds, HostileFilesEndInExitTwoWithOneLineNamingThem)
{
  const std::string dir = testing::TempDir() + "score_clouds_dir.pcd";
  ::mkdir(dir.c_str(), 0755);
  const std::string fifo = testing::TempDir() + "score_clouds_fifo.pcd";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string empty = file("empty.pcd", "");
  const std::string text = file("text.pcd", "this is not a point cloud\n");
  const std::string wide = file("wide.pcd", pcd("4294967295", "1 1 1", "ascii") + "1 2 3\n");
  const std::string negative = file("negative.pcd", pcd("1", "1 -1 1", "ascii") + "1 2 3\n");
  // 40 KB of "compressed" data claiming 10^7 points (120 MB): refused before any allocation
  const std::string compressed = file("compressed.pcd", pcd("10000000", "1 1 1", "binary_compressed") + u32(40000) +
                                                            u32(120000000) + std::string(40000, '\0'));
  const std::string hidden = file("hidden.pcd", pcd("1", "1 1 1", "binary") + "#\nPOINTS 999999999999\n");
  const std::string ragged = file("ragged.bin", std::string(20, '\0'));
  expectRefused(empty, "'" + empty + "': empty file");
  expectRefused(text, "'" + text + "': not a PCD file this tool reads: line 1: 'this' where VERSION was expected");
  expectRefused(wide, "'" + wide + "': not a PCD file this tool reads: WIDTH '4294967295' is not an integer");
  expectRefused(negative, "'" + negative + "': not a PCD file this tool reads: field y: COUNT '-1'");
  expectRefused(compressed, "'" + compressed + "': not a PCD file this tool reads: binary_compressed data claims");
  expectRefused(hidden, "what PCL's reader takes for a header line");
  expectRefused(dir, "'" + dir + "' is a directory, not a file");
  expectRefused(fifo, "'" + fifo + "' is not a regular file");
  expectRefused(ragged, "'" + ragged + "': 20 bytes is not a whole number of 16-byte points");
  expectRefused(ragged + " --format ply", "unknown --format 'ply'");
  expectRefused(empty + " --max-range 1e300", "option --max-range: '1e300' is out of range");
  expectRefused(empty + " --lost-clouds 2.5", "option --lost-clouds: '2.5' is not an integer");
  expectRefused(empty + " --transform 1e300,0,0,0,0,0", "--transform wants x,y,z,yaw,pitch,roll");
  ::unlink(fifo.c_str());
}

TEST(ScoreClouds, BagCloudsAreScoredAndMalformedOnesCounted)
{
  const ToolRun r = run("--bag " + writeBag("clouds.bag") + " --topic /cloud");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out).size(), 5u);
  EXPECT_NE(r.out.find("\n100.000000000,"), std::string::npos) << r.out;
  const ToolRun m = run("--bag " + writeBag("malformed.bag", nullptr, true) + " --topic /cloud");
  EXPECT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(lines(m.out).size(), 4u) << "3 clouds and the header";
  EXPECT_NE(m.err.find("skipped cloud 2: malformed cloud"), std::string::npos) << m.err;
  EXPECT_NE(m.err.find("1 malformed skipped"), std::string::npos) << m.err;
}

TEST(ScoreClouds, DamagedBagsEndInExitTwoWithOneLineNamingThem)
{
  const std::string good = writeBag("good.bag");
  std::string cut = serialized(sceneCloud(0));
  cut.resize(cut.size() / 2);
  const std::string truncated = writeBag("truncated.bag", &cut);
  std::string fields = serialized(sceneCloud(0));
  const std::size_t count_at = 4 + 8 + 4 + 5 + 8;  // seq, stamp, "lidar", height and width
  fields.replace(count_at, 4, u32(0x7fffffffu));  // 2^31 fields: the hang of issue 13
  const std::string many_fields = writeBag("many_fields.bag", &fields);
  const std::string all_bad = testing::TempDir() + "all_malformed.bag";
  {
    rosbag::Bag bag(all_bad, rosbag::bagmode::Write);
    sensor_msgs::PointCloud2 c = sceneCloud(0);
    c.fields[0].offset = 0x7ffffffeu;  // the UBSan finding of issue 13
    bag.write("/cloud", c.header.stamp, c);
  }
  const std::string garbage = file("garbage.bag", "#ROSBAG V2.0\nnot really\n");
  const std::string half = file("half.bag", slurp(good).substr(0, slurp(good).size() / 2));
  const std::string damaged = damageIndex(good);
  expectRefused("--bag " + good + " --topic /nope", good + ": no topic /nope (topics: /cloud, /legs)");
  expectRefused("--bag " + good + " --topic /legs", good + ": topic /legs is geometry_msgs/PoseArray, not sensor_msgs/PointCloud2");
  expectRefused("--bag " + truncated + " --topic /cloud", truncated + ": message 2 on /cloud: truncated or corrupt sensor_msgs/PointCloud2");
  expectRefused("--bag " + many_fields + " --topic /cloud", many_fields + ": message 2 on /cloud: truncated or corrupt");
  expectRefused("--bag " + all_bad + " --topic /cloud", all_bad + ": no usable sensor_msgs/PointCloud2 on /cloud (1 malformed; the first: cloud field 'x' at offset 2147483646");
  expectRefused("--bag " + garbage + " --topic /cloud", "cannot read the bag '" + garbage + "'");
  expectRefused("--bag " + half + " --topic /cloud", "cannot read the bag '" + half + "'");
  expectRefused("--bag " + damaged + " --topic /cloud", "cannot read the bag '" + damaged + "': chunk 0: a message offset");
  expectRefused("--bag " + testing::TempDir() + " --topic /cloud", "a directory, not a file");
  expectRefused("--bag " + good, "give cloud files, or --bag FILE --topic TOPIC");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::Time::init();
  return RUN_ALL_TESTS();
}
