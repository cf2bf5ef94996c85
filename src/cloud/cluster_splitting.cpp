#include "reliability_fusion/cloud/cluster_splitting.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace reliability_fusion
{

namespace
{
constexpr float kProfileBin = 0.1f;  // m along the principal axis
constexpr float kHeadReach = 0.2f;   // m: a head is the highest point within this on either side
constexpr int kMaxSplitDepth = 3;    // parts still wider than split_extent are split again, this deep
constexpr float kMaxGroup = 2.2f;    // m: wider is not a group of people (a hedge, a wall): not split

// The cluster's points on the ground plane, their principal axis and their span along it.
struct AxisProjection
{
  std::vector<Eigen::Vector2f> uv;
  Eigen::Vector2f mean = Eigen::Vector2f::Zero();
  Eigen::Vector2f axis = Eigen::Vector2f::UnitX();
  float lo = 1e9f, hi = -1e9f;

  float along(std::size_t k) const { return axis.dot(uv[k] - mean); }
};

AxisProjection projectOnPrincipalAxis(const ClusterIndices& idx, const OffGroundPoints& objects,
                                      const GroundFrame& ground)
{
  AxisProjection a;
  a.uv.reserve(idx.size());
  for (int i : idx)
  {
    const Eigen::Vector3f& q = objects.points[static_cast<std::size_t>(i)];
    a.uv.emplace_back(ground.forward.dot(q), ground.left.dot(q));
    a.mean += a.uv.back();
  }
  a.mean /= static_cast<float>(a.uv.size());
  Eigen::Matrix2f cov = Eigen::Matrix2f::Zero();
  for (const auto& u : a.uv)
    cov += (u - a.mean) * (u - a.mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> es(cov);
  a.axis = es.eigenvectors().col(1);  // largest eigenvalue
  for (std::size_t k = 0; k < a.uv.size(); ++k)
  {
    a.lo = std::min(a.lo, a.along(k));
    a.hi = std::max(a.hi, a.along(k));
  }
  return a;
}

// The highest point per bin along the axis.
std::vector<float> heightProfile(const AxisProjection& a, const ClusterIndices& idx, const OffGroundPoints& objects)
{
  const int bins = static_cast<int>(std::ceil((a.hi - a.lo) / kProfileBin)) + 1;
  std::vector<float> top(static_cast<std::size_t>(bins), -1e9f);
  for (std::size_t k = 0; k < a.uv.size(); ++k)
  {
    const int b = static_cast<int>((a.along(k) - a.lo) / kProfileBin);
    top[static_cast<std::size_t>(b)] =
        std::max(top[static_cast<std::size_t>(b)], objects.heights[static_cast<std::size_t>(idx[k])]);
  }
  return top;
}

// Each point goes to the nearest peak along the axis.
std::vector<ClusterIndices> assignToPeaks(const AxisProjection& a, const ClusterIndices& idx,
                                          const std::vector<int>& peaks)
{
  std::vector<ClusterIndices> parts(peaks.size());
  for (std::size_t k = 0; k < a.uv.size(); ++k)
  {
    const float s_axis = a.along(k) - a.lo;
    std::size_t best = 0;
    float best_d = 1e9f;
    for (std::size_t j = 0; j < peaks.size(); ++j)
    {
      const float d = std::fabs(s_axis - (peaks[j] + 0.5f) * kProfileBin);
      if (d < best_d)
      {
        best_d = d;
        best = j;
      }
    }
    parts[best].push_back(idx[k]);
  }
  return parts;
}
}  // namespace

std::vector<int> headPeaks(const std::vector<float>& top, float bin, const CloudScorerParameters& p, float head_reach)
{
  const int bins = static_cast<int>(top.size());
  // a head is the highest point within `within` on either side (split_peak_distance; in the parts
  // of a group, a head's width); the next head must be split_peak_distance away with a dip between
  const float within = head_reach > 0.0f ? std::min(head_reach, p.split_peak_distance) : p.split_peak_distance;
  const int reach = std::max(1, static_cast<int>(std::round(within / bin)));
  std::vector<int> peaks;
  for (int b = 0; b < bins; ++b)
  {
    const float t = top[static_cast<std::size_t>(b)];
    if (t < p.top_min)
      continue;
    bool is_max = true;
    for (int d = -reach; d <= reach && is_max; ++d)
    {
      const int c = b + d;
      if (d != 0 && c >= 0 && c < bins && top[static_cast<std::size_t>(c)] > t)
        is_max = false;
    }
    if (!is_max)
      continue;
    if (!peaks.empty())
    {
      const int prev = peaks.back();
      if ((b - prev) * bin < p.split_peak_distance)
        continue;
      float dip = 1e9f;
      for (int c = prev; c <= b; ++c)
        dip = std::min(dip, top[static_cast<std::size_t>(c)]);
      const float lower_peak = std::min(t, top[static_cast<std::size_t>(prev)]);
      if (lower_peak - dip < p.split_dip)
        continue;
    }
    peaks.push_back(b);
  }
  return peaks;
}

namespace
{
void splitCluster(ClusterIndices idx, const OffGroundPoints& objects, const GroundFrame& ground,
                  const CloudScorerParameters& p, int depth, std::vector<ClusterIndices>& out)
{
  const AxisProjection a = projectOnPrincipalAxis(idx, objects, ground);
  std::vector<int> peaks;
  if (depth < kMaxSplitDepth && a.hi - a.lo > p.split_extent && a.hi - a.lo <= kMaxGroup)
    peaks = headPeaks(heightProfile(a, idx, objects), kProfileBin, p, depth > 0 ? kHeadReach : 0.0f);
  if (peaks.size() < 2)
  {
    out.push_back(std::move(idx));
    return;
  }
  // each part has its own principal axis: a pair left in one part is split along its own line
  for (auto& part : assignToPeaks(a, idx, peaks))
    if (static_cast<int>(part.size()) >= p.min_cluster_points)
      splitCluster(std::move(part), objects, ground, p, depth + 1, out);
}
}  // namespace

std::vector<ClusterIndices> splitAtHeadPeaks(std::vector<ClusterIndices> clusters, const OffGroundPoints& objects,
                                             const GroundFrame& ground, const CloudScorerParameters& p)
{
  if (!(p.split_extent > 0.0f))
    return clusters;
  std::vector<ClusterIndices> split;
  for (auto& idx : clusters)
    splitCluster(std::move(idx), objects, ground, p, 0, split);
  return split;
}

}  // namespace reliability_fusion
