// A 2-D laser scan (a legacy AMR's safety laser: SICK, Hokuyo) as the ROS-free laser modality
// sees it: the fields of sensor_msgs/LaserScan that matter, and the checks that make a scan
// usable. Beam i looks along angle_min + i * angle_increment (x forward, y left, REP 103).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace reliability_fusion
{

struct PlanarScan
{
  double stamp = 0.0;  ///< seconds
  float angle_min = 0.0f, angle_max = 0.0f, angle_increment = 0.0f;  ///< radians
  float range_min = 0.0f, range_max = 0.0f;                          ///< metres
  std::vector<float> ranges;       ///< NaN, +-inf, out of [range_min, range_max): no usable return (REP 117)
  std::vector<float> intensities;  ///< empty, or one per range

  /// A usable return: finite and in [range_min, range_max).
  bool valid(std::size_t beam) const
  {
    const float r = ranges[beam];
    return r >= range_min && r < range_max;  // false for NaN and infinities too
  }
  float angle(std::size_t beam) const { return angle_min + static_cast<float>(beam) * angle_increment; }
  Eigen::Vector2f point(std::size_t beam) const;
};

/// Beams of the largest scan accepted by default (a 0.1-degree 360-degree laser has 3600).
constexpr std::size_t kMaxScanBeams = 100000;

/// "" when the scan is well formed; else one line naming what is wrong: no beams or more than
/// max_beams, intensities of another length than ranges, non-finite angles or limits, an
/// angle_increment <= 0, range_min < 0 or > range_max, more than a turn, or a number of ranges
/// that does not match (angle_max - angle_min) / angle_increment + 1 (one beam of slack).
/// Single NaN or infinite ranges are not an error: REP 117 uses them for "no return".
std::string checkScan(const PlanarScan& scan, std::size_t max_beams = kMaxScanBeams);

}  // namespace reliability_fusion
