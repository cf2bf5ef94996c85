// Writes the seed corpora of the PCD, cloud, laser, leg model and bag harnesses into DIR/HARNESS/ (run once by
// hand; the files are committed in test/data/fuzz/): small valid inputs of every kind the readers
// take, and the attacks of issue 13 (a huge WIDTH, a negative COUNT, a compressed PCD claiming a
// huge size, header lines hidden after DATA, a corrupt message, a damaged bag index).
//   .ws/fuzz-build/make_seeds test/data/fuzz
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <ros/serialization.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <sys/stat.h>

#include "reliability_fusion/ModalityScore.h"

namespace
{
std::string root;

void write(const std::string& harness, const std::string& name, const std::string& bytes)
{
  ::mkdir((root + "/" + harness).c_str(), 0755);
  std::ofstream(root + "/" + harness + "/" + name, std::ios::binary) << bytes;
}

std::string floats(const std::vector<float>& v)
{
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * 4);
}

std::string pcdHeader(const std::string& fields, const std::string& size, const std::string& type,
                      const std::string& count, int width, int height, const std::string& data)
{
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " +
         type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(width * height) + "\nDATA " + data + "\n";
}

// LZF with literal runs only (valid for any LZF decoder)
std::string lzfLiterals(const std::string& in)
{
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 32)
  {
    const std::size_t n = std::min<std::size_t>(32, in.size() - i);
    out += static_cast<char>(n - 1);
    out += in.substr(i, n);
  }
  return out;
}

std::string u32(std::uint32_t v)
{
  return std::string(reinterpret_cast<const char*>(&v), 4);
}

void pcdSeeds()
{
  const std::string h = "fuzz_pcd_file";
  write(h, "ascii.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 3, 1, "ascii") + "1 2 3\n4 5 6\nnan 0 1e3\n");
  write(h, "binary_intensity.pcd", pcdHeader("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 2, 1, "binary") +
                                       floats({ 1, 2, 3, 9, 4, 5, 6, 9 }));
  write(h, "binary_padding.pcd", pcdHeader("x y z _", "4 4 4 1", "F F F U", "1 1 1 4", 2, 1, "binary") +
                                     floats({ 1, 2, 3, 0, 4, 5, 6, 0 }));
  double d[12] = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 };
  write(h, "organized_double.pcd", pcdHeader("x y z", "8 8 8", "F F F", "1 1 1", 2, 2, "binary") +
                                       std::string(reinterpret_cast<const char*>(d), sizeof(d)));
  // binary_compressed: the fields one after another (x x, y y, z z, i i)
  const std::string columns = floats({ 1, 4, 2, 5, 3, 6, 9, 9 });
  const std::string lzf = lzfLiterals(columns);
  write(h, "compressed.pcd", pcdHeader("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1", 2, 1, "binary_compressed") +
                                 u32(static_cast<std::uint32_t>(lzf.size())) + u32(32) + lzf);
  write(h, "rgb_count.pcd", pcdHeader("x y z rgb normal", "4 4 4 4 4", "F F F U F", "1 1 1 1 3", 1, 1, "ascii") +
                                "1 2 3 4278190080 0 0 1\n");
  // the attacks
  std::string huge = pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii");
  huge.replace(huge.find("WIDTH 1"), 7, "WIDTH 4294967297");
  write(h, "attack_huge_width.pcd", huge + "1 2 3\n");
  std::string negative = pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii");
  negative.replace(negative.find("COUNT 1 1 1"), 11, "COUNT 1 -1 1");
  write(h, "attack_negative_count.pcd", negative + "1 2 3\n");
  write(h, "attack_compressed_claims_huge.pcd",
        pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1000000, 1, "binary_compressed") + u32(1000) + u32(12000000) +
            std::string(1000, '\0'));
  write(h, "attack_header_after_data.pcd", pcdHeader("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "binary") +
                                               "#\nPOINTS 999999999999\n" + floats({ 1, 2, 3 }));
  write(h, "attack_not_pcd.pcd", "\x89PNG\r\n\x1a\n not a cloud\n");
}

template <class M>
std::string serialized(const M& m)
{
  std::vector<std::uint8_t> b(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(b.data(), static_cast<std::uint32_t>(b.size()));
  ros::serialization::serialize(out, m);
  return std::string(b.begin(), b.end());
}

sensor_msgs::PointCloud2 cloud(int n)
{
  sensor_msgs::PointCloud2 c;
  c.header.stamp = ros::Time(100, 5);
  c.header.frame_id = "lidar";
  c.height = 1;
  c.width = static_cast<std::uint32_t>(n);
  c.fields.resize(3);
  for (int k = 0; k < 3; ++k)
  {
    c.fields[k].name = std::string(1, static_cast<char>('x' + k));
    c.fields[k].offset = 4 * k;
    c.fields[k].datatype = sensor_msgs::PointField::FLOAT32;
    c.fields[k].count = 1;
  }
  c.point_step = 12;
  c.row_step = 12 * c.width;
  for (int i = 0; i < n; ++i)
  {
    const std::string p = floats({ 3.0f + 0.01f * i, 0.1f * (i % 5), 0.1f * i });
    c.data.insert(c.data.end(), p.begin(), p.end());
  }
  return c;
}

sensor_msgs::LaserScan scan(int n)
{
  sensor_msgs::LaserScan s;
  s.header.stamp = ros::Time(100, 5);
  s.header.frame_id = "laser";
  s.angle_increment = 0.01f;
  s.angle_min = -0.005f * (n - 1);
  s.angle_max = s.angle_min + 0.01f * (n - 1);
  s.range_min = 0.05f;
  s.range_max = 20.0f;
  for (int i = 0; i < n; ++i)
    s.ranges.push_back(i % 17 < 3 ? 1.5f : 6.0f);
  return s;
}

void messageSeeds()
{
  const std::string h = "fuzz_bag_messages";
  write(h, "cloud", std::string(1, '\0') + serialized(cloud(6)));
  write(h, "scan", std::string(1, '\1') + serialized(scan(120)));
  reliability_fusion::ModalityScore m;
  m.header.stamp = ros::Time(999, 0);
  m.modality = "camera";
  m.detected = true;
  m.score = 0.8f;
  m.has_position = true;
  m.position.x = 2.0;
  write(h, "score", std::string(1, '\2') + serialized(m));
  std::string bad = serialized(cloud(2));
  bad.replace(bad.size() - 1 - 24 - 4, 4, u32(0xfffffff0u));  // data length of 4 GiB
  write(h, "attack_cloud_huge_data_length", std::string(1, '\0') + bad);
  std::string fields = serialized(cloud(2));
  fields.replace(4 + 8 + 4 + 5 + 8, 4, u32(0x7fffffffu));  // 2^31 fields: score_clouds hung on it
  write(h, "attack_cloud_field_count", std::string(1, '\0') + fields);
  std::string truncated = serialized(scan(50));
  write(h, "attack_scan_truncated", std::string(1, '\1') + truncated.substr(0, truncated.size() / 2));
}

// A copy of a bag whose first index entry points far outside its chunk (rosbag reads there).
void damageIndex(const std::string& from, const std::string& to)
{
  std::ifstream in(from, std::ios::binary);
  std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t pos = 13; pos + 8 <= b.size();)
  {
    std::uint32_t header, data;
    std::memcpy(&header, &b[pos], 4);
    std::memcpy(&data, &b[pos + 4 + header], 4);
    if (b.substr(pos + 4, header).find(std::string("op=\x04", 4)) != std::string::npos)
    {
      const std::size_t entry = pos + 8 + header;
      b.replace(entry + 8, 4, u32(0x00ffffffu));
      break;
    }
    pos += 8 + header + data;
  }
  std::ofstream(to, std::ios::binary) << b;
}

void bagSeeds()
{
  const std::string h = "fuzz_bag_file";
  ::mkdir((root + "/" + h).c_str(), 0755);
  for (const auto& c : { std::make_pair("none", rosbag::compression::Uncompressed),
                         std::make_pair("bz2", rosbag::compression::BZ2), std::make_pair("lz4", rosbag::compression::LZ4) })
  {
    rosbag::Bag bag(root + "/" + h + "/" + c.first + ".bag", rosbag::bagmode::Write);
    bag.setCompression(c.second);
    bag.setChunkThreshold(600);
    for (int k = 0; k < 3; ++k)
    {
      sensor_msgs::PointCloud2 p = cloud(8);
      sensor_msgs::LaserScan s = scan(30);
      p.header.stamp = s.header.stamp = ros::Time(100 + k, 0);
      bag.write("/cloud", p.header.stamp, p);
      bag.write("/scan", s.header.stamp, s);
    }
  }
  damageIndex(root + "/" + h + "/none.bag", root + "/" + h + "/attack_index_offset.bag");
}

void legModelSeeds()
{
  const std::string h = "fuzz_leg_model";
  const std::string model =
      "# a leg model (score_scans --model)\n"
      "leg_weights: [-1, -3.5, -0.4, -2.6, -0.9, 10, 5.2, -0.5, -0.2, 4.5, -0.1, 1.6, -21, -0.7]\n"
      "pair_weights: [1.1, 1.6, -0.2, -2.7, -3]\n"
      "single_weights: [-0.6, 1]\n"
      "track_weights: [-3.9, 1.1, 2.8, 2.4]\n";
  write(h, "model.yaml", model);
  write(h, "attack_extreme_weights.yaml",
        "leg_weights: [1e4, -1e4, 1e4, -1e4, 1e4, -1e4, 1e4, -1e4, 1e4, -1e4, 1e4, -1e4, 1e4, -1e4]\n"
        "pair_weights: [1e4, 1e4, -1e4, -1e4, 1e4]\nsingle_weights: [-1e4, 1e4]\ntrack_weights: [1e4, -1e4, 1e4, -1e4]");
  write(h, "attack_wrong_lengths.yaml", "leg_weights: [nan, 1]\npair_weights: []\nsingle_weights: [1e39, 2]\n");
}

void conversionSeeds()
{
  // fuzz_cloud_conversion: shape, [width], fields (spec, [datatype], offset), point_step, row, data
  std::string c;
  c += '\x01';              // height 2, width from a byte
  c += '\x02';              // width 2
  c += '\x03';              // three fields
  for (int k = 0; k < 3; ++k)
  {
    c += static_cast<char>(k);          // x, y, z, FLOAT32
    c += static_cast<char>(2 * 4 * k);  // offset 4k (small form: the byte >> 1)
  }
  c += static_cast<char>(2 * 16);  // point_step 16
  c += '\x00';                     // row_step = width * point_step, the data as it is
  c += floats({ 1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 0, 10, 11, 12, 0 });
  write("fuzz_cloud_conversion", "organized", c);
  std::string near;  // offsets near 2^31 (the UBSan finding of issue 13)
  near += '\x00';
  near += '\x04';
  near += '\x03';
  for (int k = 0; k < 3; ++k)
  {
    near += static_cast<char>(k);
    near += '\x01';
    near += u32(0x7ffffffeu + static_cast<std::uint32_t>(k));
  }
  near += static_cast<char>(2 * 12);
  near += '\x00';
  write("fuzz_cloud_conversion", "attack_offsets_near_2_31", near + std::string(48, '\x40'));
  // fuzz_laser_scan: setup, then scans (mode, n, [floats], ranges)
  std::string l(1, '\x03');
  for (int k = 0; k < 3; ++k)
  {
    l += '\x00';
    l += static_cast<char>(150);  // 301 beams
    for (int i = 0; i < 301; ++i)
      l += static_cast<char>(i % 40 < 4 ? 20 + k : 120);
  }
  write("fuzz_laser_scan", "three_scans", l);
  std::string w(1, '\x00');
  w += '\x0f';  // raw increment, angle_min, angle_max, limits
  w += '\x10';
  w += floats({ 0.0f, 0.0f, 1.0f, 5.0f, 1.0f });  // increment 0, range_min > range_max
  w += std::string(33, '\xc8');                     // NaN ranges
  write("fuzz_laser_scan", "attack_zero_increment_nan", w);
}
}  // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::cerr << "usage: make_seeds DIR (test/data/fuzz)\n";
    return 2;
  }
  root = argv[1];
  ros::Time::init();
  pcdSeeds();
  messageSeeds();
  bagSeeds();
  conversionSeeds();
  legModelSeeds();
  return 0;
}
