#include "reliability_fusion/simulation/seeded_random.h"

#include <cmath>

namespace reliability_fusion
{

double SeededRandom::uniform()
{
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double SeededRandom::normal()
{
  if (has_spare_)
  {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - uniform();  // (0, 1]: the logarithm is finite
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double angle = 6.283185307179586476925286766559 * u2;
  spare_ = r * std::sin(angle);
  has_spare_ = true;
  return r * std::cos(angle);
}

}  // namespace reliability_fusion
