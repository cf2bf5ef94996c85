#include "reliability_fusion/laser/segment_features.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace reliability_fusion
{

namespace
{
constexpr float kMaxRadius = 2.0f;

// Algebraic (Kasa) circle fit on points relative to their centroid: returns the RMS distance
// of the points to the circle and its radius. A segment that a line fits as well (straight: the
// algebraic fit degenerates there) gets kMaxRadius and the line's residual.
void fitCircle(const std::vector<Eigen::Vector2f>& pts, const Eigen::Vector2f& c, float line_rms, float& rms,
               float& radius)
{
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& q : pts)
  {
    const Eigen::Vector2d d = (q - c).cast<double>();
    const Eigen::Vector3d row(d.x(), d.y(), 1.0);
    const double z = -(d.x() * d.x() + d.y() * d.y());
    A += row * row.transpose();
    b += row * z;
  }
  const Eigen::Vector3d s = A.ldlt().solve(b);
  const double cx = -s(0) / 2, cy = -s(1) / 2, r2 = cx * cx + cy * cy - s(2);
  if (!s.allFinite() || !(r2 > 0.0) || std::sqrt(r2) > kMaxRadius)
  {
    rms = line_rms;
    radius = kMaxRadius;
    return;
  }
  const double r = std::sqrt(r2);
  double sum = 0.0;
  for (const auto& q : pts)
  {
    const double e = std::hypot(q.x() - c.x() - cx, q.y() - c.y() - cy) - r;
    sum += e * e;
  }
  rms = static_cast<float>(std::sqrt(sum / static_cast<double>(pts.size())));
  radius = static_cast<float>(r);
  if (!(rms < line_rms))
  {
    rms = line_rms;
    radius = kMaxRadius;
  }
}
}  // namespace

SegmentFeatures computeFeatures(const Segment& s, float angle_increment)
{
  SegmentFeatures f;
  f.points = static_cast<int>(s.points.size());
  if (s.points.empty())
    return f;
  const Eigen::Vector2f c = s.centroid();
  f.range = c.norm();
  f.width = (s.points.back() - s.points.front()).norm();
  f.scaled_points = static_cast<float>(f.points) * f.range * angle_increment;
  Eigen::Matrix2f cov = Eigen::Matrix2f::Zero();
  for (const auto& q : s.points)
    cov += (q - c) * (q - c).transpose();
  cov /= static_cast<float>(f.points);
  f.spread = std::sqrt(std::max(0.0f, cov.trace()));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> es(cov);
  f.linearity = std::sqrt(std::max(0.0f, es.eigenvalues()(0)));
  if (f.points >= 3)
    fitCircle(s.points, c, f.linearity, f.circularity, f.radius);
  else
    f.radius = kMaxRadius;
  // bulge: the side of the chord towards the sensor (at the origin) is positive
  const Eigen::Vector2f a = s.points.front(), chord = s.points.back() - a;
  if (chord.norm() > 1e-6f)
  {
    Eigen::Vector2f n(-chord.y(), chord.x());
    n.normalize();
    if (n.dot(-a) < 0.0f)
      n = -n;
    float sum = 0.0f;
    for (const auto& q : s.points)
      sum += n.dot(q - a);
    f.bulge = sum / static_cast<float>(f.points);
  }
  auto behind = [](float neighbour, float own) {
    return std::isfinite(neighbour) ? std::clamp(neighbour - own, -1.0f, 1.0f) : 1.0f;
  };
  const float before = behind(s.range_before, s.ranges.front()), after = behind(s.range_after, s.ranges.back());
  f.occlusion_min = std::min(before, after);
  f.occlusion_max = std::max(before, after);
  return f;
}

std::array<float, kLegTerms> legFeatureVector(const SegmentFeatures& f)
{
  const float w = std::clamp(f.width, 0.01f, 3.0f);
  const float lw = std::log(w);
  const float ln = std::log(std::clamp(f.scaled_points, 0.005f, 3.0f));
  const float lr = std::log(std::clamp(f.radius, 0.01f, kMaxRadius));
  return { 1.0f,
           lw,
           lw * lw,
           ln,
           ln * ln,
           std::min(f.linearity / w, 1.0f),
           std::min(f.circularity / w, 1.0f),
           lr,
           lr * lr,
           std::clamp(f.bulge / w, -1.0f, 1.0f),
           f.occlusion_min,
           f.occlusion_max,
           std::min(f.spread / w, 2.0f),
           std::log(std::clamp(f.range, 0.1f, 30.0f)) };
}

float legLogit(const SegmentFeatures& f, const LegModel& model)
{
  const auto x = legFeatureVector(f);
  float z = 0.0f;
  for (std::size_t i = 0; i < kLegTerms; ++i)
    z += model.leg_weights[i] * x[i];
  return std::isfinite(z) ? std::clamp(z, -20.0f, 20.0f) : -20.0f;
}

}  // namespace reliability_fusion
