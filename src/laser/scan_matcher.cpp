#include "reliability_fusion/laser/scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "reliability_fusion/common/parameter_error.h"

namespace reliability_fusion
{

void ScanMatcherParameters::validate() const
{
  if (iterations < 1 || iterations > 100)
    throw std::invalid_argument(parameterError("icp_iterations", std::to_string(iterations), "an integer in [1, 100]"));
  if (!(max_distance > 0.0f && max_distance <= 5.0f))
    throw std::invalid_argument(parameterError("icp_max_distance", max_distance, "in (0, 5] m"));
  if (!(min_distance > 0.0f && min_distance <= max_distance))
    throw std::invalid_argument(parameterError("icp_min_distance", min_distance, "in (0, icp_max_distance] m"));
  if (max_points < 10 || max_points > 100000)
    throw std::invalid_argument(parameterError("icp_max_points", std::to_string(max_points), "an integer in [10, 100000]"));
  if (min_pairs < 3 || min_pairs > max_points)
    throw std::invalid_argument(parameterError("icp_min_pairs", std::to_string(min_pairs), "an integer in [3, icp_max_points]"));
  if (!(max_translation > 0.0f && max_translation <= 10.0f))
    throw std::invalid_argument(parameterError("icp_max_translation", max_translation, "in (0, 10] m"));
  if (!(max_rotation_deg > 0.0f && max_rotation_deg <= 180.0f))
    throw std::invalid_argument(parameterError("icp_max_rotation_deg", max_rotation_deg, "in (0, 180] degrees"));
}

ScanMatcher::ScanMatcher(const ScanMatcherParameters& parameters) : p_(parameters)
{
  p_.validate();
}

void ScanMatcher::buildGrid()
{
  Eigen::Vector2f lo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& q : previous_)
  {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  cell_ = std::min(p_.max_distance, 0.15f);  // the search reaches over ceil(gate / cell) cells
  origin_ = lo;
  nx_ = std::min(4000, static_cast<int>((hi.x() - lo.x()) / cell_) + 1);
  ny_ = std::min(4000, static_cast<int>((hi.y() - lo.y()) / cell_) + 1);
  head_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), -1);
  next_.assign(previous_.size(), -1);
  for (std::size_t i = 0; i < previous_.size(); ++i)
  {
    const int cx = std::clamp(static_cast<int>((previous_[i].x() - origin_.x()) / cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>((previous_[i].y() - origin_.y()) / cell_), 0, ny_ - 1);
    const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(cx);
    next_[i] = head_[c];
    head_[c] = static_cast<int>(i);
  }
}

int ScanMatcher::nearest(const Eigen::Vector2f& q, float max_distance) const
{
  const int cx = static_cast<int>(std::floor((q.x() - origin_.x()) / cell_));
  const int cy = static_cast<int>(std::floor((q.y() - origin_.y()) / cell_));
  const int reach = static_cast<int>(std::ceil(max_distance / cell_));
  int best = -1;
  float best_d2 = max_distance * max_distance;
  for (int y = std::max(0, cy - reach); y <= std::min(ny_ - 1, cy + reach); ++y)
    for (int x = std::max(0, cx - reach); x <= std::min(nx_ - 1, cx + reach); ++x)
      for (int i = head_[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x)];
           i >= 0; i = next_[static_cast<std::size_t>(i)])
      {
        const float d2 = (previous_[static_cast<std::size_t>(i)] - q).squaredNorm();
        if (d2 < best_d2)
        {
          best_d2 = d2;
          best = i;
        }
      }
  return best;
}

ScanMotion ScanMatcher::match(const std::vector<Eigen::Vector2f>& points, const Eigen::Isometry2f& guess)
{
  ScanMotion m;
  // the current scan, subsampled evenly
  std::vector<Eigen::Vector2f> current;
  const std::size_t step = std::max<std::size_t>(1, points.size() / static_cast<std::size_t>(p_.max_points));
  for (std::size_t i = 0; i < points.size(); i += step)
    current.push_back(points[i]);
  if (!previous_.empty() && static_cast<int>(current.size()) >= p_.min_pairs)
  {
    Eigen::Isometry2f t = guess;
    for (int it = 0; it < p_.iterations; ++it)
    {
      const float f = p_.iterations > 1 ? static_cast<float>(it) / static_cast<float>(p_.iterations - 1) : 1.0f;
      const float gate = p_.max_distance + f * (p_.min_distance - p_.max_distance);
      // pairs and the closed-form rigid motion (2-D Procrustes)
      Eigen::Vector2f ma = Eigen::Vector2f::Zero(), mb = Eigen::Vector2f::Zero();
      std::vector<std::pair<Eigen::Vector2f, Eigen::Vector2f>> pairs;
      pairs.reserve(current.size());
      float sum2 = 0.0f;
      for (const auto& q : current)
      {
        const Eigen::Vector2f a = t * q;
        const int j = nearest(a, gate);
        if (j < 0)
          continue;
        pairs.emplace_back(q, previous_[static_cast<std::size_t>(j)]);
        ma += q;
        mb += previous_[static_cast<std::size_t>(j)];
        sum2 += (previous_[static_cast<std::size_t>(j)] - a).squaredNorm();
      }
      m.pairs = static_cast<int>(pairs.size());
      if (m.pairs < p_.min_pairs)
        break;
      m.rms = std::sqrt(sum2 / static_cast<float>(m.pairs));
      ma /= static_cast<float>(m.pairs);
      mb /= static_cast<float>(m.pairs);
      float sxx = 0.0f, sxy = 0.0f;
      for (const auto& [a, b] : pairs)
      {
        const Eigen::Vector2f u = a - ma, v = b - mb;
        sxx += u.dot(v);
        sxy += u.x() * v.y() - u.y() * v.x();
      }
      const Eigen::Rotation2Df r(std::atan2(sxy, sxx));
      t = Eigen::Translation2f(mb - r * ma) * r;
      m.valid = it == p_.iterations - 1;
    }
    const float angle = std::fabs(Eigen::Rotation2Df(t.linear()).angle()) * 180.0f / static_cast<float>(M_PI);
    m.valid = m.valid && t.translation().norm() <= p_.max_translation && angle <= p_.max_rotation_deg;
    if (m.valid)
      m.current_to_previous = t;
  }
  // the next scan is matched against up to twice as many of these points
  previous_.clear();
  const std::size_t keep = std::max<std::size_t>(1, points.size() / (2 * static_cast<std::size_t>(p_.max_points)));
  for (std::size_t i = 0; i < points.size(); i += keep)
    previous_.push_back(points[i]);
  if (!previous_.empty())
    buildGrid();
  return m;
}

}  // namespace reliability_fusion
