#include "reliability_fusion/cloud/visibility.h"

#include <algorithm>
#include <cmath>

namespace reliability_fusion
{

namespace
{
constexpr float kPi = static_cast<float>(M_PI);

float wrapDeg(float a)
{
  while (a > 180.0f)
    a -= 360.0f;
  while (a < -180.0f)
    a += 360.0f;
  return a;
}

// Horizontal range and azimuth (degrees) of a point seen from the sensor.
Eigen::Vector2f polar(const GroundFrame& g, const Eigen::Vector3f& q)
{
  const Eigen::Vector3f rel = q - g.origin;
  const float f = g.forward.dot(rel), l = g.left.dot(rel);
  return Eigen::Vector2f(std::hypot(f, l), std::atan2(l, f) * 180.0f / kPi);
}
}  // namespace

ViewLimits viewLimits(const std::vector<Eigen::Vector3f>& cloud, const GroundFrame& ground)
{
  ViewLimits v;
  v.sensor_height = ground.height(ground.origin);
  std::vector<float> all, up;  // elevations of all points, of the points standing up (> 0.3 m)
  std::vector<int> bin;          // the azimuth sector (10 degrees) of each of `up`
  std::vector<char> seen(36, 0), high(36, 0);
  const std::size_t step = std::max<std::size_t>(1, cloud.size() / 20000);
  for (std::size_t i = 0; i < cloud.size(); i += step)
  {
    const Eigen::Vector2f ra = polar(ground, cloud[i]);
    if (ra.x() <= 0.5f)
      continue;
    const float h = ground.height(cloud[i]);
    all.push_back(std::atan2(h - v.sensor_height, ra.x()));
    const int sector = std::clamp(static_cast<int>((ra.y() + 180.0f) / 10.0f), 0, 35);
    seen[static_cast<std::size_t>(sector)] = 1;
    if (h > 0.3f)
    {
      up.push_back(all.back());
      bin.push_back(sector);
    }
  }
  if (all.size() < 100)
    return v;
  const std::size_t lo = all.size() / 500;  // 0.2%
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(lo), all.end());
  v.min_elevation = all[lo];
  if (up.size() < 100)
    return v;
  std::vector<float> sorted = up;
  const std::size_t hi = up.size() - 1 - up.size() / 500;  // 99.8%
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(hi), sorted.end());
  v.max_elevation = sorted[hi];
  // the highest beam is the view's edge only if it hits something in most directions in view
  for (std::size_t k = 0; k < up.size(); ++k)
    if (up[k] >= v.max_elevation - 0.01f)
      high[static_cast<std::size_t>(bin[k])] = 1;
  v.top_edge = 2 * std::count(high.begin(), high.end(), 1) >= std::count(seen.begin(), seen.end(), 1);
  return v;
}

std::vector<Eigen::Vector2f> polarCoordinates(const OffGroundPoints& objects, const GroundFrame& ground)
{
  std::vector<Eigen::Vector2f> out;
  out.reserve(objects.points.size());
  for (const auto& q : objects.points)
    out.push_back(polar(ground, q));
  return out;
}

float hiddenBelow(const ClusterIndices& idx, const OffGroundPoints& objects,
                  const std::vector<Eigen::Vector2f>& polar, const ViewLimits& view)
{
  if (idx.empty())
    return 0.0f;
  // the cluster's azimuth span (relative to its first point, so that +-180 does not matter) and range
  const float reference = polar[static_cast<std::size_t>(idx[0])].y();
  float az_lo = 1e9f, az_hi = -1e9f, range = 1e9f;
  for (int i : idx)
  {
    const Eigen::Vector2f& ra = polar[static_cast<std::size_t>(i)];
    const float a = wrapDeg(ra.y() - reference);
    az_lo = std::min(az_lo, a);
    az_hi = std::max(az_hi, a);
    range = std::min(range, ra.x());
  }
  float hidden = rayHeight(view, view.min_elevation, range);
  for (std::size_t k = 0; k < polar.size(); ++k)
  {
    const Eigen::Vector2f& ra = polar[k];
    if (!(ra.x() < range - 0.3f) || ra.x() < 0.3f)
      continue;
    const float a = wrapDeg(ra.y() - reference);
    if (a < az_lo - 0.5f || a > az_hi + 0.5f)
      continue;
    // the ray over this point continues to the cluster's range
    const float elevation = std::atan2(objects.heights[k] - view.sensor_height, ra.x());
    hidden = std::max(hidden, rayHeight(view, elevation, range));
  }
  return std::max(0.0f, hidden);
}

bool topCut(float top, float range, const ViewLimits& view)
{
  return view.top_edge && top >= rayHeight(view, view.max_elevation, range) - 0.15f;
}

}  // namespace reliability_fusion
