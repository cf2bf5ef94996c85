#include "reliability_fusion/laser/scan_segmentation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "reliability_fusion/common/parameter_error.h"

namespace reliability_fusion
{

void SegmentationParameters::validate() const
{
  if (!(min_range >= 0.0f && std::isfinite(min_range)))
    throw std::invalid_argument(parameterError("min_range", min_range, "finite and >= 0"));
  if (!(max_range > min_range && max_range <= 1000.0f))
    throw std::invalid_argument(parameterError("max_range", max_range, "in (min_range, 1000] m"));
  if (!(jump_distance > 0.0f && jump_distance <= 5.0f))
    throw std::invalid_argument(parameterError("jump_distance", jump_distance, "in (0, 5] m"));
  if (!(jump_beams >= 0.0f && jump_beams <= 100.0f))
    throw std::invalid_argument(parameterError("jump_beams", jump_beams, "in [0, 100] (0: jump_distance only)"));
  if (max_gap_beams < 0 || max_gap_beams > 20)
    throw std::invalid_argument(parameterError("max_gap_beams", std::to_string(max_gap_beams), "an integer in [0, 20]"));
  if (min_points < 1 || min_points > 1000)
    throw std::invalid_argument(parameterError("min_points", std::to_string(min_points), "an integer in [1, 1000]"));
}

Eigen::Vector2f Segment::centroid() const
{
  Eigen::Vector2f c = Eigen::Vector2f::Zero();
  for (const auto& q : points)
    c += q;
  return points.empty() ? c : Eigen::Vector2f(c / static_cast<float>(points.size()));
}

namespace
{
constexpr float kInf = std::numeric_limits<float>::infinity();

// The range of the first usable return within `reach` beams from `beam` in direction `step`.
float neighbourRange(const PlanarScan& s, const std::vector<char>& usable, int beam, int step, int reach)
{
  const int n = static_cast<int>(s.ranges.size());
  for (int k = 1; k <= reach; ++k)
  {
    const int b = beam + step * k;
    if (b < 0 || b >= n)
      break;
    if (usable[static_cast<std::size_t>(b)])
      return s.ranges[static_cast<std::size_t>(b)];
  }
  return kInf;
}
}  // namespace

std::vector<Segment> segmentScan(const PlanarScan& s, const SegmentationParameters& p)
{
  const int n = static_cast<int>(s.ranges.size());
  const float lo = std::max(p.min_range, s.range_min), hi = std::min(p.max_range, s.range_max);
  std::vector<char> usable(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i)
  {
    const float r = s.ranges[static_cast<std::size_t>(i)];
    usable[static_cast<std::size_t>(i)] = r >= lo && r < hi && s.valid(static_cast<std::size_t>(i));
  }
  std::vector<Segment> segments;
  Segment current;
  int last = -1;  // last beam of the current segment
  Eigen::Vector2f last_point = Eigen::Vector2f::Zero();
  const int reach = p.max_gap_beams + 1;
  auto close = [&]() {
    if (static_cast<int>(current.points.size()) >= p.min_points)
    {
      current.last_beam = last;
      current.range_before = neighbourRange(s, usable, current.first_beam, -1, reach);
      current.range_after = neighbourRange(s, usable, last, +1, reach);
      segments.push_back(std::move(current));
    }
    current = Segment();
  };
  for (int i = 0; i < n; ++i)
  {
    if (!usable[static_cast<std::size_t>(i)])
      continue;
    const float r = s.ranges[static_cast<std::size_t>(i)];
    const Eigen::Vector2f q = s.point(static_cast<std::size_t>(i));
    if (last >= 0)
    {
      const int gap = i - last;
      const float threshold = std::max(p.jump_distance, p.jump_beams * r * s.angle_increment * gap);
      if (gap > reach || (q - last_point).norm() > threshold)
        close();
    }
    if (current.points.empty())
      current.first_beam = i;
    current.points.push_back(q);
    current.ranges.push_back(r);
    last = i;
    last_point = q;
  }
  if (last >= 0)
    close();
  return segments;
}

}  // namespace reliability_fusion
