// PointCloud2 -> points (cloudToPoints, the cloud nodelet's and score_clouds' path) on a message
// built from the fuzz bytes: any fields, offsets (near 2^32 too), datatypes, steps and data. The
// points or a std::invalid_argument; never a crash, an out-of-bounds read or undefined behaviour.
// A cloud that converts has width * height points, and pointsToCloud -> cloudToPoints is exact.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "fuzz_input.h"
#include "reliability_fusion/ros/conversions.h"

namespace
{
using reliability_fusion_fuzz::take;

// Half the time a small value, else any 32 bits (offsets and steps near 2^31 and 2^32).
std::uint32_t anyStep(const uint8_t*& data, std::size_t& size)
{
  const uint8_t kind = take<uint8_t>(data, size);
  if (kind & 1)
    return take<std::uint32_t>(data, size);
  return kind >> 1;
}

bool sameBits(const Eigen::Vector3f& a, const Eigen::Vector3f& b)
{
  return std::memcmp(a.data(), b.data(), sizeof(float) * 3) == 0;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  sensor_msgs::PointCloud2 c;
  const uint8_t shape = take<uint8_t>(data, size);
  c.height = (shape & 0x80) ? take<std::uint32_t>(data, size) : 1 + (shape & 3);
  c.width = (shape & 0x40) ? take<std::uint32_t>(data, size) : take<uint8_t>(data, size);
  c.is_bigendian = (shape & 0x3c) == 0x3c;
  const uint8_t fields = take<uint8_t>(data, size) % 6;
  static const char* names[] = { "x", "y", "z", "intensity", "", "X" };
  for (uint8_t i = 0; i < fields; ++i)
  {
    sensor_msgs::PointField f;
    const uint8_t spec = take<uint8_t>(data, size);
    f.name = names[spec % 6];
    f.datatype = (spec & 0x80) ? take<uint8_t>(data, size) : ((spec & 0x40) ? 8 : 7);
    f.offset = anyStep(data, size);
    f.count = 1;
    c.fields.push_back(f);
  }
  c.point_step = anyStep(data, size);
  const uint8_t row = take<uint8_t>(data, size);
  // row_step: usually consistent, sometimes anything
  c.row_step = (row & 1) ? anyStep(data, size) : c.width * c.point_step + (row >> 1) % 4;
  c.data.assign(data, data + size);
  if (row & 2)  // often the size the header asks for (when small), padded with the input's bytes
  {
    const std::uint64_t want = static_cast<std::uint64_t>(c.row_step) * c.height;
    if (want <= 1u << 16)
      c.data.resize(static_cast<std::size_t>(want), 0x3f);
  }
  try
  {
    const std::vector<Eigen::Vector3f> points = reliability_fusion::cloudToPoints(c);
    if (points.size() != static_cast<std::uint64_t>(c.width) * c.height)
      std::abort();
    const auto back = reliability_fusion::cloudToPoints(reliability_fusion::pointsToCloud(c.header, points));
    if (back.size() != points.size())
      std::abort();
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!sameBits(back[i], points[i]))
        std::abort();
  }
  catch (const std::invalid_argument&)
  {
  }
  return 0;
}
