// score_scans, the offline tool, on bags this test writes (rosbag C++ API, no master): the CSV
// it prints, --help, and exit 2 with one line naming the file for every unusable input.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <geometry_msgs/PoseArray.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>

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
  std::ifstream in(path);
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
  EXPECT_NE(none.err.find(all_bad + ": no usable scan on /scan (25 malformed)"), std::string::npos) << none.err;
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

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::Time::init();
  return RUN_ALL_TESTS();
}
