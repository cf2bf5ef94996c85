#include "reliability_fusion/cloud/person_features.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace reliability_fusion
{

// 1 inside [lo, hi], falling linearly to 0 over `soft` outside.
float band(float v, float lo, float hi, float soft)
{
  if (v < lo)
    return std::max(0.0f, 1.0f - (lo - v) / soft);
  if (v > hi)
    return std::max(0.0f, 1.0f - (v - hi) / soft);
  return 1.0f;
}

// Largest extent of 2-D points along their principal axes.
float principalExtent(const std::vector<Eigen::Vector2f>& uv)
{
  if (uv.size() < 2)
    return 0.0f;
  Eigen::Vector2f mean = Eigen::Vector2f::Zero();
  for (const auto& p : uv)
    mean += p;
  mean /= static_cast<float>(uv.size());
  Eigen::Matrix2f cov = Eigen::Matrix2f::Zero();
  for (const auto& p : uv)
    cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> es(cov);
  float extent = 0.0f;
  for (int k = 0; k < 2; ++k)
  {
    const Eigen::Vector2f axis = es.eigenvectors().col(k);
    float lo = 1e9f, hi = -1e9f;
    for (const auto& p : uv)
    {
      const float s = axis.dot(p - mean);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    extent = std::max(extent, hi - lo);
  }
  return extent;
}

float personLikeness(const ClusterScore& c, const CloudScorerParameters& p)
{
  // a top cut by the sensor's highest beam may be a person's; a bottom hidden by something nearer
  // (or below the lowest beam) counts from where the view ends
  // (sparse scan lines: the real top and bottom may lie up to a line gap beyond the measured ones)
  const float top_low = c.top_cut ? std::max(c.top, p.top_min) : c.top + c.line_gap;
  const float s_top = c.top > p.top_max ? band(c.top, p.top_min, p.top_max, p.soft)
                                        : band(std::min(top_low, p.top_min), p.top_min, p.top_max, p.soft);
  const float s_bottom =
      band(c.bottom - std::max(0.0f, c.hidden_below) - c.line_gap, -1e3f, p.bottom_max, p.soft);
  // a person is at least width_min across even from the side: thinner (a pole) falls off fast
  const float s_width = c.width < p.width_min ? std::max(0.0f, 1.0f - (p.width_min - c.width) / 0.08f)
                                              : band(c.width, p.width_min, p.width_max, p.soft);
  const float s_extent = band(c.extent, 0.0f, p.extent_max, p.soft);
  const float ratio = c.expected_points > 0.0f ? c.points / c.expected_points : 1.0f;
  const float s_density = std::clamp(ratio / 0.5f, 0.0f, 1.0f);  // half the expected count scores 1
  const float s_coverage = std::clamp((c.coverage - 0.3f) / 0.5f, 0.0f, 1.0f);
  // too few points to see the head: neither for nor against
  const float s_head = c.head_ratio < 0.0f ? 0.7f : band(c.head_ratio, 0.0f, p.head_ratio_max, 0.1f);
  const float s_support = std::min(1.0f, static_cast<float>(c.points) / p.support_points);
  // a body, not a post: the torso (45-75% of the top height) is at least torso_min across; unseen
  // torso (hidden, or between sparse scan lines): neither for nor against
  const float s_torso = c.torso < 0.0f ? 0.7f : std::clamp(1.0f - (p.torso_min - c.torso) / 0.1f, 0.0f, 1.0f);
  // seen over enough height to be more than a sliver (the rest hidden or between scan lines)
  const float s_visible = std::clamp((c.top - c.bottom + c.line_gap) / p.visible_min, 0.0f, 1.0f);
  const float f[] = { s_top, s_bottom, s_width, s_extent, s_density, s_coverage, s_head, s_support, s_visible, s_torso };
  const float w[] = { p.weight_top,      p.weight_bottom, p.weight_width,   p.weight_extent,  p.weight_density,
                      p.weight_coverage, p.weight_head,   p.weight_support, p.weight_visible, p.weight_torso };
  // product of feature^(weight / 2): a feature far from a person's pulls the score down hard
  float log_sum = 0.0f;
  for (int i = 0; i < 10; ++i)
    log_sum += 0.5f * w[i] * std::log(std::max(f[i], 1e-3f));
  return std::clamp(std::exp(log_sum), 0.0f, 1.0f);
}

namespace
{
// The cluster's points on the ground plane, whole and in the bands the width and head tests use.
struct Bands
{
  std::vector<Eigen::Vector2f> all, top, head, shoulders;  ///< top: the top 0.5 m; head: 0.2 m
  std::vector<Eigen::Vector2f> torso;                      ///< 45-75% of the top height
  float head_lo = 1e9f, head_hi = -1e9f, shoulders_lo = 1e9f, shoulders_hi = -1e9f;
  float coverage = 0;
};

Bands collectBands(const ClusterIndices& idx, const OffGroundPoints& objects, const GroundFrame& ground, float top,
                   float bottom, float coverage_bin)
{
  Bands b;
  std::vector<bool> bins(static_cast<std::size_t>(std::ceil((top - bottom) / coverage_bin)) + 1, false);
  for (int i : idx)
  {
    const Eigen::Vector3f& q = objects.points[static_cast<std::size_t>(i)];
    const Eigen::Vector2f a(ground.forward.dot(q), ground.left.dot(q));
    b.all.push_back(a);
    const float h = objects.heights[static_cast<std::size_t>(i)];
    if (h > top - 0.5f)
      b.top.push_back(a);
    if (h > top - 0.2f)
    {
      b.head.push_back(a);
      b.head_lo = std::min(b.head_lo, h);
      b.head_hi = std::max(b.head_hi, h);
    }
    else if (h > top - 0.5f && h < top - 0.3f)
    {
      b.shoulders.push_back(a);
      b.shoulders_lo = std::min(b.shoulders_lo, h);
      b.shoulders_hi = std::max(b.shoulders_hi, h);
    }
    if (h >= 0.45f * top && h <= 0.75f * top)
      b.torso.push_back(a);
    bins[static_cast<std::size_t>((h - bottom) / coverage_bin)] = true;
  }
  b.coverage = static_cast<float>(std::count(bins.begin(), bins.end(), true)) / static_cast<float>(bins.size());
  return b;
}

// Median gap between the distinct heights (more than 3 cm apart) of the cluster's points: the
// vertical spacing of the scan lines at its range (0 for fewer than two lines), at most 0.5 m.
float lineGap(const ClusterIndices& idx, const OffGroundPoints& objects)
{
  std::vector<float> h;
  h.reserve(idx.size());
  for (int i : idx)
    h.push_back(objects.heights[static_cast<std::size_t>(i)]);
  std::sort(h.begin(), h.end());
  std::vector<float> gaps;
  float line = h.empty() ? 0.0f : h[0];
  for (float v : h)
    if (v - line > 0.03f)
    {
      gaps.push_back(v - line);
      line = v;
    }
  if (gaps.empty())
    return 0.0f;
  std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2), gaps.end());
  return std::min(0.5f, gaps[gaps.size() / 2]);
}

// Head / shoulder extent; -1 unless there are enough points, over more than one scan line in
// each band, to see a head narrowing.
float headRatio(const Bands& b)
{
  if (b.head.size() < 5 || b.shoulders.size() < 5 || b.head_hi - b.head_lo < 0.05f ||
      b.shoulders_hi - b.shoulders_lo < 0.05f)
    return -1.0f;
  const float shoulders = principalExtent(b.shoulders);
  return shoulders > 1e-3f ? principalExtent(b.head) / shoulders : 1.0f;
}
}  // namespace

ClusterScore clusterFeatures(const ClusterIndices& idx, const OffGroundPoints& objects, const GroundFrame& ground,
                             const Eigen::Vector3f& origin, const Eigen::Isometry3f& to_input,
                             const CloudScorerParameters& p)
{
  ClusterScore c;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  float top = -1e9f, bottom = 1e9f;
  for (int i : idx)
  {
    centroid += objects.points[static_cast<std::size_t>(i)];
    top = std::max(top, objects.heights[static_cast<std::size_t>(i)]);
    bottom = std::min(bottom, objects.heights[static_cast<std::size_t>(i)]);
  }
  centroid /= static_cast<float>(idx.size());
  const Bands b = collectBands(idx, objects, ground, top, bottom, p.coverage_bin);
  c.cloud.reserve(idx.size());
  for (int i : idx)
    c.cloud.push_back(to_input * objects.points[static_cast<std::size_t>(i)]);
  c.top = top;
  c.bottom = bottom;
  c.extent = principalExtent(b.all);
  c.width = principalExtent(b.top);
  c.head_ratio = headRatio(b);
  c.torso = b.torso.size() >= 3 ? principalExtent(b.torso) : -1.0f;
  c.line_gap = lineGap(idx, objects);
  c.points = static_cast<int>(idx.size());
  c.coverage = b.coverage;
  const Eigen::Vector3f rel = centroid - origin;
  c.range = std::hypot(ground.forward.dot(rel), ground.left.dot(rel));
  c.azimuth_deg = std::atan2(ground.left.dot(rel), ground.forward.dot(rel)) * 180.0f / static_cast<float>(M_PI);
  c.in_fov = c.azimuth_deg >= p.fov_min_deg && c.azimuth_deg <= p.fov_max_deg;
  // points the sensor should see at that range, capped by what the voxel grid can keep of a person
  const float saturation = p.voxel_size > 0.0f ? (1.8f / p.voxel_size) * (0.5f / p.voxel_size) : 1e9f;
  c.expected_points = std::min(saturation, p.density_reference / std::max(c.range * c.range, 0.25f));
  c.centroid = to_input * centroid;
  return c;
}

float calibratedScore(float likeness, const CloudScorerParameters& p)
{
  const float logit = p.calibration_offset + p.calibration_slope * likeness;
  return 1.0f / (1.0f + std::exp(-std::clamp(logit, -9.0f, 9.0f)));
}

}  // namespace reliability_fusion
