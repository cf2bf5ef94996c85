#include "reliability_fusion/cloud/ground.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reliability_fusion/cloud/pcl_backend.h"

namespace reliability_fusion
{

namespace
{
constexpr float kGapSlope = 0.1f;  // how far the unseen ground may drift per metre (a 10% grade)

// The axis assumed roughly up before a plane is found (REP 103: optical frames have y down).
Eigen::Vector3f assumedUp(bool has_transform, const CloudScorerParameters& p)
{
  if (has_transform || p.up_axis == "z")
    return Eigen::Vector3f::UnitZ();
  return -Eigen::Vector3f::UnitY();
}

// Normalises a fitted plane to point up from the ground to the sensor; false when implausible as
// a ground: the sensor not 0.05-5 m above it, or more than 5% of the sample below it (by more than
// 3 ground_tolerance + 5% of the distance from the sensor: a street is not a plane).
bool plausibleGround(const PlaneFit& fit, const std::vector<Eigen::Vector3f>& sample, const Eigen::Vector3f& origin,
                     const CloudScorerParameters& p, Eigen::Vector3f& n, float& d)
{
  n = fit.normal;
  d = fit.d;
  const float norm = n.norm();
  if (!(norm > 1e-6f))
    return false;
  n /= norm;
  d /= norm;
  float sensor_height = n.dot(origin) + d;
  if (sensor_height < 0.0f)
  {
    n = -n;
    d = -d;
    sensor_height = -sensor_height;
  }
  std::size_t below = 0;
  for (const auto& q : sample)
    below += n.dot(q) + d < -3.0f * p.ground_tolerance - 0.05f * (q - origin).norm() ? 1 : 0;
  return sensor_height >= 0.05f && sensor_height <= 5.0f && below <= sample.size() / 20;
}

// No plane found (the floor is a sliver of the view: a person right in front of the camera):
// the lowest points along the assumed up axis are the floor, if the sensor then sits at a
// plausible height above it.
bool fallbackGround(const std::vector<Eigen::Vector3f>& cloud, const Eigen::Vector3f& origin,
                    const CloudScorerParameters& p, GroundFrame& ground)
{
  const Eigen::Vector3f axis = assumedUp(false, p);
  std::vector<float> h;
  h.reserve(cloud.size());
  for (const auto& q : cloud)
    h.push_back(axis.dot(q));
  if (h.size() < 100)
    return false;
  const std::size_t k = static_cast<std::size_t>(p.ground_fallback_percentile / 100.0f * h.size());
  std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(k), h.end());
  const float floor_level = h[k];
  const float sensor_height = axis.dot(origin) - floor_level;
  if (sensor_height < 0.3f || sensor_height > 3.0f)
    return false;
  ground.up = axis;
  ground.offset = -floor_level;
  ground.found = true;
  ground.fallback = true;
  return true;
}

// Plane coordinates: forward (projected on the ground: the base frame's x with a transform, the
// robot's forward; else the sensor's forward axis), left.
void setPlaneAxes(bool has_transform, const CloudScorerParameters& p, GroundFrame& ground)
{
  Eigen::Vector3f forward_axis = Eigen::Vector3f::UnitX();
  if (!has_transform && p.up_axis == "-y")
    forward_axis = Eigen::Vector3f::UnitZ();  // an optical frame looks along z
  const Eigen::Vector3f& up = ground.up;
  Eigen::Vector3f forward = (forward_axis - up * up.dot(forward_axis)).normalized();
  if (!forward.allFinite())
    forward = up.unitOrthogonal();
  ground.forward = forward;
  ground.left = up.cross(forward);
}
}  // namespace

bool ransacGround(const std::vector<Eigen::Vector3f>& sample, const Eigen::Vector3f& origin,
                  const Eigen::Vector3f& axis, const CloudScorerParameters& p, GroundFrame& ground)
{
  // The best plane near the axis may be a table or a bench: drop its points and try again, up to
  // three planes; the ground is a plausible plane with (almost) nothing below it.
  std::vector<Eigen::Vector3f> remaining = sample;
  const float max_tilt = p.ground_max_tilt_deg * static_cast<float>(M_PI) / 180.0f;
  for (int attempt = 0; attempt < 3 && remaining.size() >= 30; ++attempt)
  {
    const PlaneFit fit = fitPlaneNearAxis(remaining, axis, max_tilt, p.ground_tolerance, 1000);
    if (!fit.found || fit.inliers.size() < std::max<std::size_t>(20, sample.size() / 200))
      return false;
    Eigen::Vector3f n;
    float d = 0.0f;
    if (plausibleGround(fit, sample, origin, p, n, d))
    {
      ground.up = n;
      ground.offset = d;
      ground.found = true;
      return true;
    }
    // drop this plane's points and look for another
    std::vector<char> drop(remaining.size(), 0);
    for (int i : fit.inliers)
      drop[static_cast<std::size_t>(i)] = 1;
    std::vector<Eigen::Vector3f> next;
    for (std::size_t i = 0; i < remaining.size(); ++i)
      if (!drop[i])
        next.push_back(remaining[i]);
    remaining = std::move(next);
  }
  return false;
}

GroundFrame findGround(const std::vector<Eigen::Vector3f>& cloud, const Eigen::Vector3f& origin, bool has_transform,
                       const CloudScorerParameters& p)
{
  GroundFrame ground;
  ground.offset = -p.ground_z;
  if (has_transform && p.ground_method == "height_band")
  {
    ground.found = true;
  }
  else
  {
    std::vector<Eigen::Vector3f> sample;
    const std::size_t step = std::max<std::size_t>(1, cloud.size() / static_cast<std::size_t>(p.ground_sample));
    for (std::size_t i = 0; i < cloud.size(); i += step)
      sample.push_back(cloud[i]);
    ransacGround(sample, origin, assumedUp(has_transform, p), p, ground);
  }
  if (!ground.found && !has_transform && p.ground_fallback_percentile > 0.0f)
    fallbackGround(cloud, origin, p, ground);
  if (!ground.found)
    return ground;
  setPlaneAxes(has_transform, p, ground);
  ground.origin = origin;
  // a fitted plane is refined by the local ground; a given height band or the fallback floor is not
  if (p.ground_cell > 0.0f && !ground.fallback && !(has_transform && p.ground_method == "height_band"))
    estimateLocalGround(cloud, p.ground_cell, p.max_range, p.ground_max_step, ground);
  return ground;
}

void estimateLocalGround(const std::vector<Eigen::Vector3f>& cloud, float cell, float max_range, float max_step,
                         GroundFrame& ground)
{
  ground.cell = cell;
  ground.half = static_cast<int>(std::ceil(max_range / cell)) + 1;
  ground.local.clear();
  const int half = ground.half, side = 2 * half + 1;
  const float none = std::numeric_limits<float>::infinity();
  std::vector<float> lowest(static_cast<std::size_t>(side) * side, none);
  for (const auto& q : cloud)
  {
    float& l = lowest[static_cast<std::size_t>(ground.cellIndex(q))];
    l = std::min(l, ground.planeHeight(q));
  }
  // per cell: the ground and the metres since it was last seen (a gap lets it drift kGapSlope per metre)
  std::vector<float> local(lowest.size(), 0.0f), stale(lowest.size(), 0.0f);
  auto settle = [&](std::size_t c, float predicted, float predicted_stale) {
    const bool seen = std::fabs(lowest[c] - predicted) <= max_step + kGapSlope * predicted_stale;
    local[c] = seen ? lowest[c] : predicted;
    stale[c] = seen ? 0.0f : predicted_stale + cell;
  };
  settle(static_cast<std::size_t>(half * side + half), 0.0f, 0.0f);
  for (int ring = 1; ring <= half; ++ring)
    for (int y = half - ring; y <= half + ring; ++y)
      for (int x = half - ring; x <= half + ring; x += (y == half - ring || y == half + ring) ? 1 : 2 * ring)
      {
        std::size_t from = 0;  // the neighbour one ring nearer with the lowest ground
        float predicted = none;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int nx = x + dx, ny = y + dy;
            const std::size_t n = static_cast<std::size_t>(ny * side + nx);
            if (std::max(std::abs(nx - half), std::abs(ny - half)) == ring - 1 && local[n] < predicted)
            {
              predicted = local[n];
              from = n;
            }
          }
        settle(static_cast<std::size_t>(y * side + x), predicted, stale[from]);
      }
  ground.local = std::move(local);
}

Eigen::Vector4f groundInInputFrame(const GroundFrame& ground, const Eigen::Isometry3f& to_work)
{
  // height = up.(T q) + offset = (R^T up).q + up.t + offset
  const Eigen::Vector3f n_in = to_work.linear().transpose() * ground.up;
  const float d_in = ground.up.dot(to_work.translation()) + ground.offset;
  return Eigen::Vector4f(n_in.x(), n_in.y(), n_in.z(), d_in);
}

std::string inferUpAxis(const std::string& frame_id, const std::vector<Eigen::Vector3f>& points)
{
  if (frame_id.find("optical") != std::string::npos)
  {
    return "-y";
  }
  std::size_t finite = 0, ahead = 0;
  for (const auto& p : points)
  {
    if (p.allFinite())
    {
      ++finite;
      ahead += p.z() > 0.05f ? 1 : 0;
    }
  }
  return finite >= 100 && ahead >= 0.98 * static_cast<double>(finite) ? "-y" : "z";
}

}  // namespace reliability_fusion
