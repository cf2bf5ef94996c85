// score_scans, the offline tool, on bags this test writes (rosbag C++ API, no master): the CSV
// it prints, --help, and exit 2 with one line naming the file for every unusable input.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <cstring>
#include <limits>

#include <geometry_msgs/PoseArray.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <topic_tools/shape_shifter.h>

#include "reliability_fusion/laser/synthetic_scan.h"

namespace
{
struct ToolRun
{
  int status;
  std::string out, err;
};

std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ToolRun run(const std::string& args)
{
  const std::string out = testing::TempDir() + "score_scans.out", err = testing::TempDir() + "score_scans.err";
  const int raw = std::system((std::string(SCORE_SCANS_EXECUTABLE) + " " + args + " > " + out + " 2> " + err).c_str());
  return { WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err) };
}

std::vector<std::string> lines(const std::string& text)
{
  std::vector<std::string> v;
  std::stringstream s(text);
  for (std::string l; std::getline(s, l);)
    v.push_back(l);
  return v;
}

sensor_msgs::LaserScan scanOf(int k)
{
  reliability_fusion::PlanarScene s;
  s.addWall({ -1, 3 }, { 9, 3 });
  s.addChair(2.5f, -1.8f);
  s.addPerson(5.0f - 0.1f * k, 0.4f, static_cast<float>(M_PI), k % 4 < 2 ? 0.3f : -0.3f);
  std::mt19937 rng(static_cast<unsigned>(k + 1));
  const auto p = reliability_fusion::scanPlanarScene(s, reliability_fusion::LaserModel(), rng);
  sensor_msgs::LaserScan m;
  m.header.stamp = ros::Time(1000.0 + 0.1 * k);
  m.header.frame_id = "laser";
  m.angle_min = p.angle_min;
  m.angle_max = p.angle_max;
  m.angle_increment = p.angle_increment;
  m.range_min = p.range_min;
  m.range_max = p.range_max;
  m.ranges = p.ranges;
  return m;
}

// A bag with 25 scans on /scan (every fifth malformed when `spoil`) and a PoseArray topic.
std::string writeBag(const std::string& name, bool spoil = false, bool all_bad = false)
{
  const std::string path = testing::TempDir() + name;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (int k = 0; k < 25; ++k)
  {
    sensor_msgs::LaserScan m = scanOf(k);
    if ((spoil && k % 5 == 4) || all_bad)
      m.intensities.assign(3, 1.0f);
    bag.write("/scan", m.header.stamp, m);
    geometry_msgs::PoseArray poses;
    bag.write("/legs", m.header.stamp, poses);
  }
  bag.close();
  return path;
}
}  // namespace

TEST(ScoreScans, OneRowPerScanInTheScansFrame)
{
  const std::string bag = writeBag("walk.bag");
  const ToolRun r = run("--bag " + bag + " --topic /scan");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 26u);
  EXPECT_EQ(rows[0], "stamp,detected,score,x,y,z");
  EXPECT_EQ(rows[1], "1000.000000000,0,,,,") << "nobody confirmed yet: empty cells";
  int detected = 0;
  for (std::size_t i = 1; i < rows.size(); ++i)
  {
    double stamp, score, x, y, z;
    int d;
    if (std::sscanf(rows[i].c_str(), "%lf,%d,%lf,%lf,%lf,%lf", &stamp, &d, &score, &x, &y, &z) == 6)
    {
      ++detected;
      EXPECT_EQ(d, 1);
      EXPECT_GT(score, 0.0);
      EXPECT_LT(score, 1.0);
      EXPECT_DOUBLE_EQ(z, 0.0);
      if (i > 15)
      {
        EXPECT_NEAR(x, 5.0 - 0.1 * static_cast<double>(i - 1), 0.12) << rows[i];
        EXPECT_NEAR(y, 0.4, 0.12);
      }
    }
    EXPECT_NEAR(stamp, 1000.0 + 0.1 * static_cast<double>(i - 1), 1e-6);
  }
  EXPECT_GE(detected, 20);
  EXPECT_NE(r.err.find("25 scans"), std::string::npos) << r.err;
}

TEST(ScoreScans, MalformedScansAreSkippedAndSaid)
{
  const ToolRun r = run("--bag " + writeBag("spoilt.bag", true) + " --topic /scan");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(lines(r.out).size(), 21u) << "20 good scans and the header";
  EXPECT_NE(r.err.find("skipped scan 4: 3 intensities for"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("5 malformed skipped"), std::string::npos);
  const std::string all_bad = writeBag("all_bad.bag", false, true);
  const ToolRun none = run("--bag " + all_bad + " --topic /scan");
  EXPECT_EQ(none.status, 2) << "never exit 0 having scored nothing";
  EXPECT_NE(none.err.find(all_bad + ": no usable scan on /scan (25 malformed; the first: 3 intensities for"),
            std::string::npos)
      << none.err;
  EXPECT_EQ(lines(none.err).size(), 1u) << none.err;
}

TEST(ScoreScans, HelpExitsZero)
{
  const ToolRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("usage: score_scans [options] --bag FILE --topic TOPIC", 0), 0u);
}

TEST(ScoreScans, UnusableInputsExitTwoWithOneLineNamingTheFile)
{
  const std::string bag = writeBag("ok.bag");
  // a truncated copy
  const std::string broken = testing::TempDir() + "broken.bag";
  {
    const std::string data = slurp(bag);
    std::ofstream(broken, std::ios::binary) << data.substr(0, data.size() / 3);
  }
  const std::string garbage = testing::TempDir() + "garbage.bag";
  std::ofstream(garbage) << "this is not a bag\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
    { "--bag " + bag + " --topic /nope", bag + ": no topic /nope (topics: /legs, /scan)" },
    { "--bag " + bag + " --topic /legs", bag + ": topic /legs is geometry_msgs/PoseArray, not sensor_msgs/LaserScan" },
    { "--bag /nonexistent.bag --topic /scan", "cannot read the bag '/nonexistent.bag'" },
    { "--bag " + garbage + " --topic /scan", "cannot read the bag '" + garbage + "'" },
    { "--bag " + broken + " --topic /scan", broken },
    { "--bag " + bag, "give --bag FILE and --topic TOPIC" },
    { "--bag " + bag + " --topic /scan --gate x", "option --gate: 'x' is not a number" },
    { "--bag " + bag + " --topic /scan --gate -1", "gate = -1 is out of range" },
    { "--bag " + bag + " --topic /scan --confirm-scans 2.5", "option --confirm-scans: '2.5' is not an integer" },
    { "--bag " + bag + " --topic /scan --frobnicate 1", "unknown option --frobnicate" },
    { "--bag " + bag + " --topic /scan --model /nonexistent.yaml", "cannot read the leg model '/nonexistent.yaml'" },
    { "--bag " + bag + " --topic /scan --model " + testing::TempDir(), "cannot read the leg model '" + testing::TempDir() + "' is a directory" },
    { "--bag " + bag + " --topic", "option --topic needs a value" },
    { "stray --bag " + bag, "unexpected argument 'stray'" },
  };
  for (const auto& c : cases)
  {
    const ToolRun r = run(c.first);
    EXPECT_EQ(r.status, 2) << c.first;
    EXPECT_NE(r.err.find(c.second), std::string::npos) << c.first << " said: " << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << c.first << " said: " << r.err;
    EXPECT_EQ(r.err.rfind("score_scans: ", 0), 0u);
  }
}

// A bag of 25 good scans with the malformed scans `bad` in between, on /scan.
std::string writeBagWith(const std::string& name, const std::vector<sensor_msgs::LaserScan>& bad)
{
  const std::string path = testing::TempDir() + name;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (int k = 0; k < 25; ++k)
  {
    sensor_msgs::LaserScan m = scanOf(k);
    bag.write("/scan", m.header.stamp, m);
    if (static_cast<std::size_t>(k) < bad.size())
      bag.write("/scan", m.header.stamp, bad[static_cast<std::size_t>(k)]);
  }
  bag.close();
  return path;
}

TEST(ScoreScans, MalformedScansOfEveryKindAreSkippedAndCounted)
{
  std::vector<sensor_msgs::LaserScan> bad(7, scanOf(0));
  bad[0].ranges.resize(bad[0].ranges.size() / 2);  // fewer ranges than the angles say
  bad[1].ranges.resize(bad[1].ranges.size() * 2);  // more
  bad[2].angle_increment = 0.0f;
  bad[3].angle_increment = -bad[3].angle_increment;
  std::swap(bad[4].range_min, bad[4].range_max);  // range_min > range_max
  bad[5].angle_max = std::numeric_limits<float>::quiet_NaN();
  bad[6].ranges.clear();
  sensor_msgs::LaserScan blind = scanOf(0);  // every return NaN: well formed, nobody seen
  blind.ranges.assign(blind.ranges.size(), std::numeric_limits<float>::quiet_NaN());
  bad.push_back(blind);
  const std::string bag = writeBagWith("kinds.bag", bad);
  const ToolRun r = run("--bag " + bag + " --topic /scan");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out).size(), 1u + 25u + 1u) << "the header, 25 good scans and the all-NaN one";
  EXPECT_NE(r.err.find("7 malformed skipped"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("skipped scan 1: "), std::string::npos) << r.err;  // the first bad one follows scan 0
  EXPECT_NE(r.err.find("angle_increment 0 <= 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("angle_increment -"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(need 0 <= range_min <= range_max)"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << "no NaN in the CSV";
}

// `bytes` written as a sensor_msgs/LaserScan message, whatever they hold.
std::string writeRawScanBag(const std::string& name, std::string bytes)
{
  const std::string path = testing::TempDir() + name;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  sensor_msgs::LaserScan good = scanOf(0);
  bag.write("/scan", good.header.stamp, good);
  topic_tools::ShapeShifter s;
  s.morph(ros::message_traits::md5sum<sensor_msgs::LaserScan>(), ros::message_traits::datatype<sensor_msgs::LaserScan>(),
          ros::message_traits::definition<sensor_msgs::LaserScan>(), "");
  ros::serialization::IStream in(reinterpret_cast<std::uint8_t*>(&bytes[0]), static_cast<std::uint32_t>(bytes.size()));
  s.read(in);
  bag.write("/scan", good.header.stamp, s);
  bag.close();
  return path;
}

TEST(ScoreScans, CorruptMessagesAndDamagedBagsEndInExitTwo)
{
  sensor_msgs::LaserScan m = scanOf(1);
  std::vector<std::uint8_t> b(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(b.data(), static_cast<std::uint32_t>(b.size()));
  ros::serialization::serialize(out, m);
  std::string bytes(b.begin(), b.end());
  const std::string truncated = writeRawScanBag("truncated_scan.bag", bytes.substr(0, bytes.size() / 2));
  const std::uint32_t huge = 0x40000000u;  // 2^30 ranges claimed
  std::string claims = bytes;
  claims.replace(4 + 8 + 4 + 5 + 28, 4, std::string(reinterpret_cast<const char*>(&huge), 4));
  const std::string claiming = writeRawScanBag("claiming_scan.bag", claims);
  const std::string good = writeBag("good_for_damage.bag");
  std::string data = slurp(good);
  for (std::size_t pos = 13; pos + 8 <= data.size();)  // the first index entry: 16 MB past its chunk
  {
    std::uint32_t header, length;
    std::memcpy(&header, &data[pos], 4);
    std::memcpy(&length, &data[pos + 4 + header], 4);
    if (data.substr(pos + 4, header).find(std::string("op=\x04", 4)) != std::string::npos)
    {
      const std::uint32_t far = 0x00ffffffu;
      data.replace(pos + 8 + header + 8, 4, std::string(reinterpret_cast<const char*>(&far), 4));
      break;
    }
    pos += 8 + header + length;
  }
  const std::string damaged = testing::TempDir() + "damaged_index.bag";
  std::ofstream(damaged, std::ios::binary) << data;
  const std::vector<std::pair<std::string, std::string>> cases = {
    { truncated, truncated + ": message 1 on /scan: truncated or corrupt sensor_msgs/LaserScan" },
    { claiming, claiming + ": message 1 on /scan: truncated or corrupt sensor_msgs/LaserScan: ranges needs 4294967296" },
    { damaged, "cannot read the bag '" + damaged + "': chunk 0: a message offset 16777215 outside its chunk" },
  };
  for (const auto& c : cases)
  {
    const ToolRun r = run("--bag " + c.first + " --topic /scan");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(c.second), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::Time::init();
  return RUN_ALL_TESTS();
}
