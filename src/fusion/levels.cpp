#include "reliability_fusion/fusion/levels.h"

#include <algorithm>
#include <cmath>

namespace reliability_fusion
{

std::string toString(Level level)
{
  switch (level)
  {
    case Level::Clear:
      return "clear";
    case Level::Slow:
      return "slow";
    case Level::Brake:
      return "brake";
  }
  return "unknown";
}

Level levelOf(double fused, double slow_threshold, double brake_threshold)
{
  if (fused >= brake_threshold)
  {
    return Level::Brake;
  }
  if (fused >= slow_threshold)
  {
    return Level::Slow;
  }
  return Level::Clear;
}

Level robotLevelOf(double mean, double variance, bool any_fresh, double slow_threshold, double brake_threshold,
                   double confidence, Level blind_level)
{
  Level level = Level::Slow;
  if (mean >= brake_threshold)
  {
    level = Level::Brake;
  }
  else if (any_fresh && mean + confidence * std::sqrt(std::max(variance, 0.0)) < slow_threshold)
  {
    level = Level::Clear;
  }
  if (!any_fresh)
  {
    // Blind: never CLEAR, whatever the last estimate was.
    level = std::max(level, std::max(blind_level, Level::Slow));
  }
  return level;
}

}  // namespace reliability_fusion
