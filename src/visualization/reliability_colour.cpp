#include "reliability_fusion/visualization/reliability_colour.h"

#include <algorithm>
#include <cmath>

namespace reliability_fusion
{

Reliability fusedReliability(double fused, double variance, double threshold, unsigned num_present, bool robot,
                             const ColourMap& map)
{
  if (num_present == 0 || !std::isfinite(fused))
    return Reliability::Unreliable;
  if (fused >= threshold && std::sqrt(std::max(0.0, variance)) <= (robot ? map.robot_reliable_std : map.reliable_std))
    return Reliability::Reliable;
  return Reliability::Uncertain;
}

Reliability modalityReliability(bool present, double variance, bool robot, const ColourMap& map)
{
  if (!present || !std::isfinite(variance))
    return Reliability::Unreliable;
  const double limit = robot ? map.robot_reliable_std : map.reliable_std;
  return std::sqrt(std::max(0.0, variance)) <= limit ? Reliability::Reliable : Reliability::Uncertain;
}

std::array<float, 4> colourOf(Reliability r, double age, double timeout, const ColourMap& map)
{
  const std::array<float, 3>& c = r == Reliability::Reliable ? map.green : r == Reliability::Uncertain ? map.amber : map.red;
  float alpha = 1.0f;
  if (age >= 0.0 && timeout > 0.0)
  {
    const double f = std::clamp(age / timeout, 0.0, 1.0);
    alpha = static_cast<float>(1.0 - f * (1.0 - map.min_alpha));
  }
  return { c[0], c[1], c[2], alpha };
}

}  // namespace reliability_fusion
