#include "reliability_fusion/laser/planar_scan.h"

#include <cmath>
#include <sstream>

namespace reliability_fusion
{

Eigen::Vector2f PlanarScan::point(std::size_t beam) const
{
  const float a = angle(beam);
  return Eigen::Vector2f(ranges[beam] * std::cos(a), ranges[beam] * std::sin(a));
}

std::string checkScan(const PlanarScan& s, std::size_t max_beams)
{
  std::ostringstream e;
  const std::size_t n = s.ranges.size();
  if (n == 0)
    return "no ranges";
  if (n > max_beams)
  {
    e << n << " ranges (at most " << max_beams << ")";
    return e.str();
  }
  if (!s.intensities.empty() && s.intensities.size() != n)
  {
    e << s.intensities.size() << " intensities for " << n << " ranges";
    return e.str();
  }
  if (!std::isfinite(s.angle_min) || !std::isfinite(s.angle_max) || !std::isfinite(s.angle_increment))
    return "non-finite angle_min, angle_max or angle_increment";
  if (!(s.angle_increment > 0.0f))
  {
    e << "angle_increment " << s.angle_increment << " <= 0";
    return e.str();
  }
  if (!std::isfinite(s.range_min) || !std::isfinite(s.range_max))
    return "non-finite range_min or range_max";
  if (s.range_min < 0.0f || s.range_min > s.range_max)
  {
    e << "range_min " << s.range_min << " and range_max " << s.range_max << " (need 0 <= range_min <= range_max)";
    return e.str();
  }
  const double span = static_cast<double>(s.angle_increment) * static_cast<double>(n - 1);
  if (span > 2.0 * M_PI + 2.0 * s.angle_increment)
  {
    e << n << " beams of " << s.angle_increment << " rad cover more than a turn";
    return e.str();
  }
  const double expected = (static_cast<double>(s.angle_max) - s.angle_min) / s.angle_increment + 1.0;
  if (std::fabs(expected - static_cast<double>(n)) > 1.5)
  {
    e << n << " ranges where angle_min, angle_max and angle_increment give " << std::lround(expected);
    return e.str();
  }
  return "";
}

}  // namespace reliability_fusion
