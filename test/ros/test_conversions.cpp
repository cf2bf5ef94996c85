// cloudToPoints on well-formed and hostile PointCloud2 layouts (offsets near 2^31 and 2^32, steps
// that do not fit, two x fields, float64), and the serialized-message checks that run before
// ros::serialization on bag messages (truncated, huge length prefixes, trailing bytes).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <sensor_msgs/LaserScan.h>

#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/ros/conversions.h"
#include "reliability_fusion/ros/serialized_checks.h"

using namespace reliability_fusion;

namespace
{
sensor_msgs::PointCloud2 twoPoints()
{
  std_msgs::Header h;
  return pointsToCloud(h, { Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(4, 5, 6) });
}

std::string refusal(const sensor_msgs::PointCloud2& c)
{
  try
  {
    cloudToPoints(c);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}

template <class M>
std::vector<std::uint8_t> serialized(const M& m)
{
  std::vector<std::uint8_t> b(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(b.data(), static_cast<std::uint32_t>(b.size()));
  ros::serialization::serialize(out, m);
  return b;
}

template <class F>
std::string layoutRefusal(F check, const std::vector<std::uint8_t>& b)
{
  try
  {
    check(b.data(), b.size());
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CloudToPoints, ReadsFloat32AndFloat64LayoutsWithPaddedRows)
{
  const auto p = cloudToPoints(twoPoints());
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1], Eigen::Vector3f(4, 5, 6));
  // float64 x, y, z at 8, 16, 24 in a 40-byte point; 2 x 1 organized, rows padded by 4 bytes
  sensor_msgs::PointCloud2 c;
  c.height = 2;
  c.width = 1;
  c.point_step = 40;
  c.row_step = 44;
  for (int k = 0; k < 3; ++k)
  {
    sensor_msgs::PointField f;
    f.name = std::string(1, static_cast<char>('x' + k));
    f.offset = 8 + 8 * k;
    f.datatype = sensor_msgs::PointField::FLOAT64;
    f.count = 1;
    c.fields.push_back(f);
  }
  c.data.assign(88, 0);
  for (int r = 0; r < 2; ++r)
    for (int k = 0; k < 3; ++k)
    {
      const double v = 10 * r + k + 0.5;
      std::memcpy(&c.data[44 * r + 8 + 8 * k], &v, 8);
    }
  const auto q = cloudToPoints(c);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0], Eigen::Vector3f(0.5f, 1.5f, 2.5f));
  EXPECT_EQ(q[1], Eigen::Vector3f(10.5f, 11.5f, 12.5f));
}

TEST(CloudToPoints, HostileLayoutsAreRefusedBeforeAnyRead)
{
  std::vector<std::pair<sensor_msgs::PointCloud2, std::string>> cases;
  auto with = [&](auto edit, const std::string& says) {
    sensor_msgs::PointCloud2 c = twoPoints();
    edit(c);
    cases.emplace_back(c, says);
  };
  // offsets near 2^31 (signed overflow in the old int arithmetic) and 2^32 (unsigned wrap)
  with([](auto& c) { c.fields[0].offset = 0x7ffffffeu; }, "cloud field 'x' at offset 2147483646 lies outside point_step 16");
  with([](auto& c) { c.fields[2].offset = 0xfffffffeu; }, "cloud field 'z' at offset 4294967294 lies outside");
  with([](auto& c) { c.point_step = 0xfffffff0u; c.row_step = 0xffffffe0u; }, "malformed cloud");
  with([](auto& c) { c.row_step = 8; }, "malformed cloud: 32 bytes of data for 2x1 points of 16 bytes, row_step 8");
  with([](auto& c) { c.data.pop_back(); }, "malformed cloud: 31 bytes of data");
  with([](auto& c) { c.width = 0xffffffffu; c.height = 0xffffffffu; }, "malformed cloud");
  with([](auto& c) { c.fields[1].name = "x"; }, "cloud with two 'x' fields");
  with([](auto& c) { c.fields.pop_back(); }, "cloud without a 'z' field");
  with([](auto& c) { c.fields[0].datatype = sensor_msgs::PointField::INT32; }, "cloud field 'x' is not FLOAT32 or FLOAT64");
  with([](auto& c) { c.is_bigendian = true; }, "big-endian clouds are not supported");
  with([](auto& c) { c.height = 0; }, "empty cloud (2x0)");
  for (const auto& c : cases)
    EXPECT_NE(refusal(c.first).find(c.second), std::string::npos) << "said: " << refusal(c.first) << ", expected " << c.second;
}

TEST(SerializedChecks, WellFormedMessagesPass)
{
  EXPECT_EQ(layoutRefusal(checkSerializedPointCloud2, serialized(twoPoints())), "");
  sensor_msgs::LaserScan s;
  s.ranges.assign(100, 1.0f);
  s.intensities.assign(100, 2.0f);
  EXPECT_EQ(layoutRefusal(checkSerializedLaserScan, serialized(s)), "");
  ModalityScore m;
  m.modality = "camera";
  EXPECT_EQ(layoutRefusal(checkSerializedModalityScore, serialized(m)), "");
}

TEST(SerializedChecks, TruncatedHugeOrOverlongMessagesAreRefused)
{
  auto cloud = serialized(twoPoints());
  auto cut = cloud;
  cut.resize(cut.size() - 10);
  EXPECT_NE(layoutRefusal(checkSerializedPointCloud2, cut).find("truncated or corrupt sensor_msgs/PointCloud2: data needs"),
            std::string::npos)
      << layoutRefusal(checkSerializedPointCloud2, cut);
  auto huge = cloud;
  const std::uint32_t n = 0xfffffff0u;
  std::memcpy(&huge[huge.size() - 1 - 32 - 4], &n, 4);  // the data's length prefix (2 points of 16 bytes): 4 GiB
  EXPECT_NE(layoutRefusal(checkSerializedPointCloud2, huge).find("data needs 4294967280 bytes, 33 left"), std::string::npos)
      << layoutRefusal(checkSerializedPointCloud2, huge);
  auto fields = cloud;
  std::memcpy(&fields[4 + 8 + 4 + 8], &n, 4);  // the field count (empty frame_id): 2^32 fields
  EXPECT_NE(layoutRefusal(checkSerializedPointCloud2, fields).find("fields needs"), std::string::npos);
  auto longer = cloud;
  longer.push_back(0);
  EXPECT_NE(layoutRefusal(checkSerializedPointCloud2, longer).find("1 bytes after its last field"), std::string::npos);
  sensor_msgs::LaserScan s;
  s.ranges.assign(10, 1.0f);
  auto scan = serialized(s);
  scan.resize(scan.size() - 8);
  EXPECT_NE(layoutRefusal(checkSerializedLaserScan, scan).find("sensor_msgs/LaserScan: ranges needs 40 bytes"),
            std::string::npos)
      << layoutRefusal(checkSerializedLaserScan, scan);
  ModalityScore m;
  auto score = serialized(m);
  score.resize(5);
  EXPECT_NE(layoutRefusal(checkSerializedModalityScore, score).find("reliability_fusion/ModalityScore: header"),
            std::string::npos);
}
