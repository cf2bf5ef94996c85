#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "reliability_fusion/fusion/windowed_statistics.h"

using reliability_fusion::WindowedStatistics;

namespace
{
// Direct two-pass recomputation, independent of the class.
void direct(const std::vector<double>& x, double& mean, double& var_unbiased)
{
  double s = 0.0;
  for (double v : x)
    s += v;
  mean = s / static_cast<double>(x.size());
  double m2 = 0.0;
  for (double v : x)
    m2 += (v - mean) * (v - mean);
  var_unbiased = m2 / static_cast<double>(x.size() - 1);
}
}  // namespace

TEST(WindowedStatistics, FewerThanTwoSamplesIsNotReady)
{
  WindowedStatistics w(5, 1e-6);
  EXPECT_FALSE(w.ready());
  EXPECT_EQ(w.fill(), 0u);
  w.add(0.4);
  EXPECT_FALSE(w.ready());
  EXPECT_EQ(w.fill(), 1u);
  EXPECT_DOUBLE_EQ(w.latest(), 0.4);
  w.add(0.6);
  EXPECT_TRUE(w.ready());
}

TEST(WindowedStatistics, MeanAndUnbiasedVarianceByHand)
{
  WindowedStatistics w(5, 1e-6);
  w.add(0.2);
  w.add(0.4);
  w.add(0.9);
  // mean = 1.5 / 3 = 0.5; squared deviations 0.09 + 0.01 + 0.16 = 0.26; / (n - 1) = 0.13
  EXPECT_NEAR(w.mean(), 0.5, 1e-15);
  EXPECT_NEAR(w.variance(), 0.13 + 1e-6, 1e-15);
}

TEST(WindowedStatistics, OldestSampleLeavesAFullWindow)
{
  WindowedStatistics w(3, 1e-6);
  for (double v : { 1.0, 0.0, 0.0, 0.3, 0.6 })
    w.add(v);
  // window = {0.0, 0.3, 0.6}: mean 0.3, deviations 0.09 + 0 + 0.09 = 0.18, / 2 = 0.09
  EXPECT_EQ(w.fill(), 3u);
  EXPECT_NEAR(w.mean(), 0.3, 1e-15);
  EXPECT_NEAR(w.variance(), 0.09 + 1e-6, 1e-15);
  EXPECT_DOUBLE_EQ(w.latest(), 0.6);
  const std::vector<double> expected{ 0.0, 0.3, 0.6 };
  EXPECT_EQ(w.samples(), expected);
}

TEST(WindowedStatistics, ConstantWindowHasVarianceEpsilon)
{
  WindowedStatistics w(4, 1e-6);
  for (int i = 0; i < 10; ++i)
    w.add(0.7);
  EXPECT_DOUBLE_EQ(w.mean(), 0.7);
  EXPECT_DOUBLE_EQ(w.variance(), 1e-6);
  // after non-constant samples have left again, the variance returns to epsilon
  w.add(0.1);
  for (int i = 0; i < 4; ++i)
    w.add(0.25);
  EXPECT_NEAR(w.variance(), 1e-6, 1e-16);
}

TEST(WindowedStatistics, ClearForgetsEverything)
{
  WindowedStatistics w(3, 1e-3);
  w.add(0.1);
  w.add(0.9);
  w.clear();
  EXPECT_EQ(w.fill(), 0u);
  EXPECT_FALSE(w.ready());
  EXPECT_DOUBLE_EQ(w.variance(), 1e-3);
  w.add(0.5);
  w.add(0.5);
  EXPECT_DOUBLE_EQ(w.mean(), 0.5);
}

TEST(WindowedStatistics, ResizeKeepsTheNewestSamples)
{
  WindowedStatistics w(5, 1e-6);
  for (double v : { 0.1, 0.2, 0.3, 0.4, 0.5 })
    w.add(v);
  w.resize(2);
  EXPECT_EQ(w.window(), 2u);
  EXPECT_EQ(w.samples(), (std::vector<double>{ 0.4, 0.5 }));
  EXPECT_NEAR(w.mean(), 0.45, 1e-15);
  w.resize(4);
  w.add(0.6);
  EXPECT_EQ(w.samples(), (std::vector<double>{ 0.4, 0.5, 0.6 }));
  EXPECT_THROW(w.resize(1), std::invalid_argument);
}

TEST(WindowedStatistics, BadConstructionNamesTheParameter)
{
  try
  {
    WindowedStatistics w(1, 1e-6);
    FAIL() << "window 1 accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("window"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[2, 1000000]"), std::string::npos);
  }
  EXPECT_THROW(WindowedStatistics(5, 0.0), std::invalid_argument);
  EXPECT_THROW(WindowedStatistics(5, -1.0), std::invalid_argument);
  EXPECT_THROW(WindowedStatistics(5, std::nan("")), std::invalid_argument);
}

TEST(WindowedStatistics, NoDriftOverTenMillionSamples)
{
  for (std::size_t window : { std::size_t(5), std::size_t(100), std::size_t(10000) })
  {
    WindowedStatistics w(window, 1e-6);
    std::mt19937_64 rng(42 + window);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> ring(window);
    double worst_mean = 0.0;
    double worst_var = 0.0;
    const std::size_t n = 10000000;
    for (std::size_t i = 0; i < n; ++i)
    {
      // Mostly values near 0.9 with rare outliers, the hard case for running sums.
      const double x = (i % 97 == 0) ? u(rng) : 0.9 + 1e-3 * u(rng);
      w.add(x);
      ring[i % window] = x;
      if (i >= window && (i % 999983 == 0 || i == n - 1))
      {
        double mean = 0.0, var = 0.0;
        direct(ring, mean, var);
        worst_mean = std::max(worst_mean, std::fabs(w.mean() - mean));
        worst_var = std::max(worst_var, std::fabs(w.variance() - 1e-6 - var));
      }
    }
    EXPECT_LT(worst_mean, 1e-9) << "window " << window;
    EXPECT_LT(worst_var, 1e-9) << "window " << window;
  }
}

TEST(WindowedStatistics, IncrementalUpdateAloneIsAccurateBetweenResums)
{
  // With re-summing switched off (interval larger than the run), the sliding Welford update
  // must still agree with a direct recomputation.
  const std::size_t window = 50;
  WindowedStatistics w(window, 1e-6, 100000000);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> ring(window);
  for (std::size_t i = 0; i < 1000000; ++i)
  {
    const double x = u(rng);
    w.add(x);
    ring[i % window] = x;
  }
  double mean = 0.0, var = 0.0;
  direct(ring, mean, var);
  EXPECT_NEAR(w.mean(), mean, 1e-9);
  EXPECT_NEAR(w.variance() - 1e-6, var, 1e-9);
}
