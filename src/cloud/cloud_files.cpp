#include "reliability_fusion/cloud/cloud_files.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace reliability_fusion
{

namespace
{
bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

std::string cloudFormatFromName(const std::string& path)
{
  if (endsWith(path, ".pcd.bin"))
    return "nuscenes";
  if (endsWith(path, ".bin"))
    return "kitti";
  if (endsWith(path, ".pcd"))
    return "pcd";
  return "";
}

int floatsPerPoint(const std::string& format)
{
  if (format == "kitti")
    return 4;
  if (format == "nuscenes")
    return 5;
  throw std::invalid_argument("unknown raw cloud format '" + format + "' (kitti or nuscenes)");
}

std::vector<Eigen::Vector3f> readBinaryCloud(const std::string& path, int floats_per_point)
{
  if (floats_per_point < 3)
    throw std::invalid_argument("readBinaryCloud: floats_per_point must be >= 3");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
    throw std::runtime_error("cannot read '" + path + "'");
  const std::streamoff bytes = in.tellg();
  const std::streamoff point_bytes = static_cast<std::streamoff>(floats_per_point) * 4;
  if (bytes < 0 || bytes % point_bytes != 0)
    throw std::runtime_error("'" + path + "': " + std::to_string(bytes) + " bytes is not a whole number of " +
                             std::to_string(point_bytes) + "-byte points");
  std::vector<char> data(static_cast<std::size_t>(bytes));
  in.seekg(0);
  if (bytes > 0 && !in.read(data.data(), bytes))
    throw std::runtime_error("cannot read '" + path + "'");
  const std::size_t n = static_cast<std::size_t>(bytes / point_bytes);
  std::vector<Eigen::Vector3f> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    float xyz[3];
    std::memcpy(xyz, data.data() + i * static_cast<std::size_t>(point_bytes), sizeof(xyz));  // little-endian hosts
    points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  return points;
}

}  // namespace reliability_fusion
