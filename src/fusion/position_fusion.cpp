#include "reliability_fusion/fusion/position_fusion.h"

#include <cmath>

namespace reliability_fusion
{

std::optional<Eigen::Vector3d> fusePositions(const std::vector<WeightedPosition>& positions)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (const auto& p : positions)
  {
    if (p.weight > 0.0 && std::isfinite(p.weight) && p.position.allFinite())
    {
      sum += p.weight * p.position;
      total += p.weight;
    }
  }
  if (total <= 0.0)
  {
    return std::nullopt;
  }
  return Eigen::Vector3d(sum / total);
}

}  // namespace reliability_fusion
