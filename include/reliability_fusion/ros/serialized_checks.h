// Checks of ROS 1 serialized messages before ros::serialization reads them (header-only, no ROS
// headers). ros::serialization resizes a vector or a string to the length a message claims before
// it looks whether the bytes are there: a corrupt or truncated message in a bag can make it
// allocate and zero gigabytes before it throws. These walkers check every length prefix of the
// package's input messages against the bytes that are there, and that nothing is left over.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace reliability_fusion
{

/// A cursor over serialized bytes: every read checked against the bytes left; std::invalid_argument
/// "truncated or corrupt TYPE: ..." otherwise.
class SerializedLayout
{
public:
  SerializedLayout(const std::uint8_t* data, std::size_t size, const char* type) : p_(data), left_(size), type_(type) {}

  void skip(std::uint64_t n, const char* what)
  {
    if (n > left_)
      fail(std::string(what) + " needs " + std::to_string(n) + " bytes, " + std::to_string(left_) + " left");
    p_ += n;
    left_ -= static_cast<std::size_t>(n);
  }
  std::uint32_t u32(const char* what)
  {
    std::uint32_t v = 0;
    if (left_ >= 4)
      std::memcpy(&v, p_, 4);  // little-endian, as ROS 1 serializes
    skip(4, what);
    return v;
  }
  /// A uint32 count and that many elements of `element_bytes` each; returns the count.
  std::uint32_t array(std::uint64_t element_bytes, const char* what)
  {
    const std::uint32_t n = u32(what);
    skip(n * element_bytes, what);
    return n;
  }
  void string(const char* what) { array(1, what); }
  /// std_msgs/Header: seq, stamp, frame_id.
  void header()
  {
    skip(12, "header");
    string("header.frame_id");
  }
  /// Nothing may be left over: a message of another definition.
  void end() const
  {
    if (left_ != 0)
      fail(std::to_string(left_) + " bytes after its last field");
  }
  std::size_t left() const { return left_; }

private:
  [[noreturn]] void fail(const std::string& what) const
  {
    throw std::invalid_argument(std::string("truncated or corrupt ") + type_ + ": " + what);
  }

  const std::uint8_t* p_;
  std::size_t left_;
  const char* type_;
};

/// sensor_msgs/PointCloud2 (header, height, width, fields, is_bigendian, point_step, row_step, data, is_dense).
inline void checkSerializedPointCloud2(const std::uint8_t* data, std::size_t size)
{
  SerializedLayout s(data, size, "sensor_msgs/PointCloud2");
  s.header();
  s.skip(8, "height and width");
  const std::uint32_t fields = s.u32("fields");
  if (static_cast<std::uint64_t>(fields) * 13 > s.left())
    s.skip(static_cast<std::uint64_t>(fields) * 13, "fields");  // 13 bytes at least each: fails
  for (std::uint32_t i = 0; i < fields; ++i)
  {
    s.string("field name");
    s.skip(9, "field offset, datatype and count");
  }
  s.skip(9, "is_bigendian, point_step and row_step");
  s.string("data");
  s.skip(1, "is_dense");
  s.end();
}

/// sensor_msgs/LaserScan (header, 7 float32 angles/times/limits, ranges, intensities).
inline void checkSerializedLaserScan(const std::uint8_t* data, std::size_t size)
{
  SerializedLayout s(data, size, "sensor_msgs/LaserScan");
  s.header();
  s.skip(28, "angles, times and range limits");
  s.array(4, "ranges");
  s.array(4, "intensities");
  s.end();
}

/// reliability_fusion/ModalityScore (header, modality, detected, score, has_position, position, track_id).
inline void checkSerializedModalityScore(const std::uint8_t* data, std::size_t size)
{
  SerializedLayout s(data, size, "reliability_fusion/ModalityScore");
  s.header();
  s.string("modality");
  s.skip(1 + 4 + 1 + 24 + 4, "detected, score, has_position, position and track_id");
  s.end();
}

}  // namespace reliability_fusion
