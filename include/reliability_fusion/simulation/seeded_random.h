// Seeded random numbers that are identical on every standard library (the simulated modality, the
// scenario suite, the synthetic scenes). ROS-free: standard library only.
#pragma once

#include <cstdint>
#include <random>

namespace reliability_fusion
{

/// std::mt19937_64 (fully specified by the standard) with its own uniform and normal draws:
/// uniform() = (engine() >> 11) * 2^-53 in [0, 1); normal() is the basic Box-Muller transform,
/// z0 = sqrt(-2 ln(1 - u1)) cos(2 pi u2), z1 = ... sin(2 pi u2), z0 returned first and z1 kept
/// for the next call. (std::normal_distribution is implementation-defined and is not used.)
class SeededRandom
{
public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}
  double uniform();
  double normal();

private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace reliability_fusion
