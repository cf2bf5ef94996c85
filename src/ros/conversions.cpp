#include "reliability_fusion/ros/conversions.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include <sensor_msgs/point_cloud2_iterator.h>

#include "reliability_fusion/cloud/cloud_files.h"

namespace reliability_fusion
{

namespace
{
// The byte offset and datatype of the x, y and z fields, every one inside point_step (unsigned
// 64-bit arithmetic: offsets near 2^32 cannot wrap).
void xyzFields(const sensor_msgs::PointCloud2& c, std::uint64_t offset[3], std::uint8_t type[3])
{
  const char* names[3] = { "x", "y", "z" };
  bool found[3] = { false, false, false };
  for (const auto& f : c.fields)
    for (int k = 0; k < 3; ++k)
      if (f.name == names[k])
      {
        if (found[k])
          throw std::invalid_argument(std::string("cloud with two '") + names[k] + "' fields");
        found[k] = true;
        offset[k] = f.offset;
        type[k] = f.datatype;
      }
  for (int k = 0; k < 3; ++k)
  {
    if (!found[k])
      throw std::invalid_argument(std::string("cloud without a '") + names[k] + "' field");
    if (type[k] != sensor_msgs::PointField::FLOAT32 && type[k] != sensor_msgs::PointField::FLOAT64)
      throw std::invalid_argument(std::string("cloud field '") + names[k] + "' is not FLOAT32 or FLOAT64");
    const std::uint64_t size = type[k] == sensor_msgs::PointField::FLOAT32 ? 4 : 8;
    if (offset[k] + size > c.point_step)
      throw std::invalid_argument(std::string("cloud field '") + names[k] + "' at offset " + std::to_string(offset[k]) +
                                  " lies outside point_step " + std::to_string(c.point_step));
  }
}
}  // namespace

std::vector<Eigen::Vector3f> cloudToPoints(const sensor_msgs::PointCloud2& c)
{
  if (c.width == 0 || c.height == 0)
    throw std::invalid_argument("empty cloud (" + std::to_string(c.width) + "x" + std::to_string(c.height) + ")");
  if (c.is_bigendian)
    throw std::invalid_argument("big-endian clouds are not supported");
  std::uint64_t offset[3] = { 0, 0, 0 };
  std::uint8_t type[3] = { 0, 0, 0 };
  xyzFields(c, offset, type);
  // every point inside its row, every row inside the data (before any read)
  const std::uint64_t points = static_cast<std::uint64_t>(c.width) * c.height;
  const std::uint64_t row = static_cast<std::uint64_t>(c.width) * c.point_step;
  if (c.row_step < row || static_cast<std::uint64_t>(c.row_step) * c.height != c.data.size())
    throw std::invalid_argument("malformed cloud: " + std::to_string(c.data.size()) + " bytes of data for " +
                                std::to_string(c.width) + "x" + std::to_string(c.height) + " points of " +
                                std::to_string(c.point_step) + " bytes, row_step " + std::to_string(c.row_step));
  if (points > kMaxCloudPoints)
    throw std::invalid_argument("cloud of " + std::to_string(points) + " points (at most " +
                                std::to_string(kMaxCloudPoints) + ")");
  std::vector<Eigen::Vector3f> out;
  out.reserve(static_cast<std::size_t>(points));
  for (std::uint32_t r = 0; r < c.height; ++r)
  {
    const std::uint8_t* base = c.data.data() + static_cast<std::size_t>(r) * c.row_step;
    for (std::uint32_t i = 0; i < c.width; ++i)
    {
      const std::uint8_t* p = base + static_cast<std::size_t>(i) * c.point_step;
      Eigen::Vector3f v;
      for (int k = 0; k < 3; ++k)
      {
        if (type[k] == sensor_msgs::PointField::FLOAT32)
        {
          float f;
          std::memcpy(&f, p + offset[k], 4);
          v[k] = f;
        }
        else
        {
          double d;
          std::memcpy(&d, p + offset[k], 8);
          v[k] = static_cast<float>(d);
        }
      }
      out.push_back(v);
    }
  }
  return out;
}

sensor_msgs::PointCloud2 pointsToCloud(const std_msgs::Header& header, const std::vector<Eigen::Vector3f>& points,
                                       const std::vector<float>* intensity)
{
  sensor_msgs::PointCloud2 c;
  c.header = header;
  sensor_msgs::PointCloud2Modifier m(c);
  if (intensity)
    m.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z",
                           1, sensor_msgs::PointField::FLOAT32, "intensity", 1, sensor_msgs::PointField::FLOAT32);
  else
    m.setPointCloud2FieldsByString(1, "xyz");
  m.resize(points.size());
  if (points.empty())
    return c;
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  for (std::size_t i = 0; i < points.size(); ++i, ++x, ++y, ++z)
  {
    *x = points[i].x();
    *y = points[i].y();
    *z = points[i].z();
  }
  if (intensity)
  {
    sensor_msgs::PointCloud2Iterator<float> s(c, "intensity");
    for (std::size_t i = 0; i < points.size(); ++i, ++s)
      *s = i < intensity->size() ? (*intensity)[i] : 0.0f;
  }
  return c;
}

}  // namespace reliability_fusion
