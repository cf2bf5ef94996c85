// SeededRandom (simulation/seeded_random.h): the engine's outputs as the standard fixes them, the
// Box-Muller pairs, and the moments of the normal draws.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reliability_fusion/simulation/seeded_random.h"

using namespace reliability_fusion;

TEST(SeededRandom, UniformIsTheTop53BitsOfMt19937_64)
{
  // The standard fixes the 10000th output of a default-seeded (5489) mt19937_64: 9981545732273789042.
  SeededRandom r(5489);
  for (int i = 0; i < 9999; ++i)
  {
    r.uniform();
  }
  EXPECT_EQ(r.uniform(), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

TEST(SeededRandom, NormalIsBasicBoxMullerWithTheSecondValueKept)
{
  SeededRandom r(42);
  std::mt19937_64 e(42);
  for (int pair = 0; pair < 3; ++pair)
  {
    const double u1 = 1.0 - static_cast<double>(e() >> 11) * 0x1.0p-53;
    const double u2 = static_cast<double>(e() >> 11) * 0x1.0p-53;
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * 3.14159265358979323846 * u2;
    EXPECT_DOUBLE_EQ(r.normal(), radius * std::cos(angle));
    EXPECT_DOUBLE_EQ(r.normal(), radius * std::sin(angle));
  }
}

TEST(SeededRandom, NormalHasUnitMomentsAndTheNormalShape)
{
  SeededRandom r(7);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  int within1 = 0;
  for (int i = 0; i < n; ++i)
  {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
    within1 += std::fabs(z) < 1.0;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0, 0.02);
  EXPECT_NEAR(static_cast<double>(within1) / n, 0.682689, 0.005);  // P(|Z| < 1)
}
