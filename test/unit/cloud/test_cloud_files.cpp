// The cloud file readers on files the test writes: PCD headers checked before PCL sees them (each
// malformed or hostile header refused with its reason), the points of ascii, binary,
// binary_compressed, float64 and organized PCDs, and the raw binary readers' limits.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "reliability_fusion/cloud/cloud_files.h"

using namespace reliability_fusion;

namespace
{
std::string header(const std::string& fields, const std::string& size, const std::string& type,
                   const std::string& count, const std::string& width, const std::string& height,
                   const std::string& points, const std::string& data)
{
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " +
         type + "\nCOUNT " + count + "\nWIDTH " + width + "\nHEIGHT " + height +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + points + "\nDATA " + data + "\n";
}

std::string xyz(const std::string& n, const std::string& data)
{
  return header("x y z", "4 4 4", "F F F", "1 1 1", n, "1", n, data);
}

std::string bytesOf(const std::vector<float>& v)
{
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

std::string u32(std::uint32_t v)
{
  return std::string(reinterpret_cast<const char*>(&v), 4);
}

std::string file(const std::string& name, const std::string& bytes)
{
  const std::string path = ::testing::TempDir() + "rf_cloud_files_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// checkPcdHeader's message on `bytes`, "" when it passes
std::string refusal(const std::string& bytes)
{
  std::istringstream in(bytes);
  try
  {
    checkPcdHeader(in, bytes.size());
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PcdHeader, AValidHeaderGivesItsLayout)
{
  const std::string bytes = header("x y z intensity normal", "4 4 4 2 4", "F F F U F", "1 1 1 1 3", "2", "3", "6",
                                   "binary") + std::string(6 * 26, '\0');
  std::istringstream in(bytes);
  const PcdHeader h = checkPcdHeader(in, bytes.size());
  EXPECT_EQ(h.width, 2u);
  EXPECT_EQ(h.height, 3u);
  EXPECT_EQ(h.points, 6u);
  EXPECT_EQ(h.point_step, 4u * 3 + 2 + 4 * 3);
  ASSERT_EQ(h.fields.size(), 5u);
  EXPECT_EQ(h.fields[3].offset, 12u);
  EXPECT_EQ(h.fields[4].offset, 14u);
  EXPECT_EQ(h.fields[4].count, 3u);
  EXPECT_EQ(h.data, PcdData::Binary);
  EXPECT_EQ(h.data_offset, bytes.size() - 6 * 26);
  EXPECT_EQ(h.xyz[0], 0);
  EXPECT_EQ(h.xyz[2], 2);
}

TEST(PcdHeader, MalformedAndHostileHeadersAreRefusedWithTheirReason)
{
  const std::string ok = xyz("1", "ascii") + "1 2 3\n";
  ASSERT_EQ(refusal(ok), "");
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string s = ok;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
    { "", "empty file" },
    { "hello world\n", "'hello' where VERSION was expected" },
    { std::string("\x89PNG\r\n\x1a\n", 8), "control or non-ASCII byte" },
    { edit("VERSION 0.7", "VERSION 2.0"), "VERSION '2.0'" },
    { edit("WIDTH 1", "WIDTH 4294967297"), "WIDTH '4294967297' is not an integer in [0, 10000000]" },
    { edit("WIDTH 1", "WIDTH -1"), "WIDTH '-1' is not an integer" },
    { edit("POINTS 1", "POINTS 2"), "WIDTH 1 x HEIGHT 1 is not POINTS 2" },
    { edit("COUNT 1 1 1", "COUNT 1 -1 1"), "field y: COUNT '-1' is not an integer in [1, 65536]" },
    { edit("COUNT 1 1 1", "COUNT 1 1"), "3 FIELDS but 3 SIZE, 3 TYPE and 2 COUNT values" },
    { edit("SIZE 4 4 4", "SIZE 4 4 3"), "field z: SIZE '3' is not 1, 2, 4 or 8" },
    { edit("TYPE F F F", "TYPE F F X"), "field z: TYPE 'X' is not I, U or F" },
    { edit("TYPE F F F", "TYPE F F U"), "field z is not one float" },
    { edit("SIZE 4 4 4", "SIZE 4 4 2"), "field z: TYPE F with SIZE 2" },
    { edit("FIELDS x y z", "FIELDS x y q"), "no 'z' field" },
    { edit("FIELDS x y z", "FIELDS x x z"), "two 'x' fields" },
    { edit("DATA ascii", "DATA binary_lzma"), "DATA 'binary_lzma' is not ascii, binary or binary_compressed" },
    { xyz("1", "ascii").substr(0, xyz("1", "ascii").size() - 1), "no DATA line" },
    { edit("\nWIDTH", "\r\nWIDTH"), "control or non-ASCII byte (13" },
    { edit("HEIGHT 1", " HEIGHT 1"), "starts with a blank" },
    { edit("VIEWPOINT 0 0 0 1 0 0 0", "VIEWPOINT 0 0 nan 1 0 0 0"), "VIEWPOINT is not 7 finite numbers" },
    { xyz("3", "ascii") + "1 2 3\n", "6 bytes of ascii data cannot hold 3 points of 3 values" },
    { xyz("2", "binary") + bytesOf({ 1, 2, 3 }), "12 bytes of binary data for 2 points of 12 bytes (truncated?)" },
    { xyz("1", "binary") + "#\nPOINTS 99999999999\n", "the data starts with what PCL's reader takes for a header line" },
    { xyz("1000000", "binary_compressed") + u32(1000) + u32(12000000) + std::string(1000, '\0'),
      "binary_compressed data claims 12000000 bytes from 1000 (LZF expands at most 90 times)" },
    { xyz("2", "binary_compressed") + u32(4000) + u32(24) + std::string(40, '\0'),
      "binary_compressed data of 4000 bytes in a file with 40 bytes left" },
    { xyz("2", "binary_compressed") + u32(10) + u32(25) + std::string(10, '\0'),
      "binary_compressed data of 25 bytes uncompressed for 2 points of 12 bytes" },
    { header("x y z f", "8 8 8 8", "F F F F", "1 1 1 12", "10000", "1000", "10000000", "binary"),
      "10000000 points of 120 bytes is more than 1073741824 bytes" },
    { header("x y z f", "4 4 4 8", "F F F F", "1 1 1 9000", "1", "1", "1", "binary"),
      "more than 65536 bytes per point" },
  };
  for (const auto& c : cases)
  {
    const std::string why = refusal(c.first);
    EXPECT_NE(why.find(c.second), std::string::npos) << "said: '" << why << "', expected: " << c.second;
  }
}

TEST(PcdFile, EveryDataFormatGivesThePoints)
{
  const std::vector<float> p = { 1, 2, 3, 4, 5, 6 };
  const std::vector<Eigen::Vector3f> expected = { { 1, 2, 3 }, { 4, 5, 6 } };
  const std::string columns = bytesOf({ 1, 4, 2, 5, 3, 6 });
  std::string lzf(1, static_cast<char>(columns.size() - 1));  // one literal run
  lzf += columns;
  double d[6] = { 1, 2, 3, 4, 5, 6 };
  const std::vector<std::pair<std::string, std::string>> files = {
    { "ascii.pcd", xyz("2", "ascii") + "1 2 3\n4 5 6\n" },
    { "binary.pcd", xyz("2", "binary") + bytesOf(p) },
    { "compressed.pcd", xyz("2", "binary_compressed") + u32(static_cast<std::uint32_t>(lzf.size())) + u32(24) + lzf },
    { "double.pcd", header("x y z", "8 8 8", "F F F", "1 1 1", "1", "2", "2", "binary") +
                        std::string(reinterpret_cast<const char*>(d), sizeof(d)) },
    { "padded.pcd", header("x _ y z", "4 1 4 4", "F U F F", "1 4 1 1", "2", "1", "2", "binary") +
                        bytesOf({ 1, 0, 2, 3, 4, 0, 5, 6 }) },
  };
  for (const auto& f : files)
  {
    const auto points = readPcdFile(file(f.first, f.second));
    ASSERT_EQ(points.size(), 2u) << f.first;
    for (std::size_t i = 0; i < 2; ++i)
      EXPECT_TRUE(points[i].isApprox(expected[i])) << f.first << " point " << i << ": " << points[i].transpose();
  }
  EXPECT_TRUE(readPcdFile(file("no_points.pcd", xyz("0", "binary"))).empty());
}

TEST(PcdFile, FilesThatAreNotRegularOrDamagedAreRefusedNamingThem)
{
  const std::string dir = ::testing::TempDir() + "rf_cloud_files_dir.pcd";
  ::mkdir(dir.c_str(), 0755);
  const std::string fifo = ::testing::TempDir() + "rf_cloud_files_fifo.pcd";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string empty = file("empty.pcd", "");
  const std::string lzf_bad = file("bad_lzf.pcd", xyz("2", "binary_compressed") + u32(2) + u32(24) + "\xff\xff");
  const std::vector<std::pair<std::string, std::string>> cases = {
    { dir, "'" + dir + "' is a directory, not a file" },
    { fifo, "'" + fifo + "' is not a regular file" },
    { empty, "'" + empty + "': empty file" },
    { ::testing::TempDir() + "rf_cloud_files_missing.pcd", "no such file" },
    { lzf_bad, "'" + lzf_bad + "': PCL's PCD reader refused its data" },
  };
  for (const auto& c : cases)
  {
    try
    {
      readPcdFile(c.first);
      ADD_FAILURE() << c.first << " was read";
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find(c.second), std::string::npos) << e.what();
    }
  }
  ::unlink(fifo.c_str());
}

TEST(PcdFile, AHugeCompressedClaimIsRefusedFast)
{
  const std::string path = file("claims_huge.pcd", xyz("10000000", "binary_compressed") + u32(40000) +
                                                       u32(120000000) + std::string(40000, '\0'));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(readPcdFile(path), std::runtime_error);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
}

TEST(BinaryCloud, EmptyOversizedAndRaggedFilesAreRefused)
{
  EXPECT_THROW(readBinaryCloud(file("empty.bin", ""), 4), std::runtime_error);
  EXPECT_THROW(readBinaryCloud(file("ragged.bin", std::string(17, '\0')), 4), std::runtime_error);
  EXPECT_EQ(readBinaryCloud(file("one.bin", bytesOf({ 1, 2, 3, 9 })), 4).size(), 1u);
  const std::string dir = ::testing::TempDir() + "rf_cloud_files_dir.bin";
  ::mkdir(dir.c_str(), 0755);
  EXPECT_THROW(readBinaryCloud(dir, 4), std::runtime_error);
}
