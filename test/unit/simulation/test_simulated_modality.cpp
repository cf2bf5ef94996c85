// The simulated modality and the synthetic modality 1 (simulation/simulated_modality.h; docs/method.md
// section 7, thesis Table 1 and Fig. 3): phase levels, clamping, the phase of a frame, malformed
// conditions, the distribution of the draws, the synthetic trace's shape and the seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "reliability_fusion/simulation/simulated_modality.h"

using namespace reliability_fusion;

TEST(SimulatedModality, SeedsOfTheTwoStreams)
{
  EXPECT_EQ(simulatedSeed(3), 3u);
  EXPECT_EQ(modality1Seed(0), 0x9E3779B97F4A7C15ULL);
  EXPECT_EQ(modality1Seed(1), 0x9E3779B97F4A7C14ULL);
  EXPECT_EQ(standardNormals(5, 10), standardNormals(5, 10));
  EXPECT_NE(standardNormals(5, 10), standardNormals(6, 10));
  SeededRandom r(5);
  EXPECT_DOUBLE_EQ(standardNormals(5, 1)[0], r.normal());
}

TEST(SimulatedModality, PatternLevelsOfTable1)
{
  const PatternLevels p1 = patternLevels(1);
  EXPECT_DOUBLE_EQ(p1.mean_m, 0.75);
  EXPECT_DOUBLE_EQ(p1.std_h, 0.13);
  const PatternLevels p2 = patternLevels(2);
  EXPECT_DOUBLE_EQ(p2.mean_l, 0.25);
  EXPECT_DOUBLE_EQ(p2.std_m, 0.05);
  EXPECT_THROW(patternLevels(0), std::invalid_argument);
  EXPECT_EQ((Condition{ 2, "llhh", "hhll" }).label(), "p2 llhh/hhll");
  EXPECT_DOUBLE_EQ(phaseMean(Condition{ 2, "lmhh", "hmll" }, 1), 0.50);
  EXPECT_DOUBLE_EQ(phaseStd(Condition{ 2, "lmhh", "hmll" }, 0), 0.15);
}

TEST(SimulatedModality, PhaseLevelsAndClamping)
{
  const Condition c{ 1, "lmhh", "lmhh" };
  std::vector<double> z(560, 0.0);
  std::vector<double> s = simulateModality(c, z);
  EXPECT_DOUBLE_EQ(s[0], 0.15);
  EXPECT_DOUBLE_EQ(s[139], 0.15);
  EXPECT_DOUBLE_EQ(s[140], 0.75);
  EXPECT_DOUBLE_EQ(s[280], 0.90);
  EXPECT_DOUBLE_EQ(s[559], 0.90);

  z.assign(560, 1.0);  // mu + sigma
  s = simulateModality(Condition{ 2, "lmhh", "lmhh" }, z);
  EXPECT_DOUBLE_EQ(s[0], 0.25 + 0.03);
  EXPECT_DOUBLE_EQ(s[140], 0.50 + 0.05);
  EXPECT_DOUBLE_EQ(s[300], 0.80 + 0.15);

  z.assign(560, 100.0);
  for (double v : simulateModality(c, z))
  {
    EXPECT_EQ(v, 1.0);
  }
  z.assign(560, -100.0);
  for (double v : simulateModality(c, z))
  {
    EXPECT_EQ(v, 0.0);
  }
}

TEST(SimulatedModality, PhaseOfFrame)
{
  EXPECT_EQ(phaseOf(0), 0u);
  EXPECT_EQ(phaseOf(139), 0u);
  EXPECT_EQ(phaseOf(140), 1u);
  EXPECT_EQ(phaseOf(420), 3u);
  EXPECT_EQ(phaseOf(559), 3u);
  EXPECT_EQ(phaseOf(10000), 3u);
}

TEST(SimulatedModality, RejectsMalformedConditions)
{
  EXPECT_THROW(validateCondition(Condition{ 3, "llhh", "hhll" }), std::invalid_argument);
  EXPECT_THROW(validateCondition(Condition{ 1, "llh", "hhll" }), std::invalid_argument);
  EXPECT_THROW(validateCondition(Condition{ 1, "llhh", "hhlx" }), std::invalid_argument);
  EXPECT_THROW(simulateModality(Condition{ 1, "llhh", "hhlx" }, { 0.0 }), std::invalid_argument);
  EXPECT_NO_THROW(validateCondition(Condition{ 2, "llhh", "hhll" }));
}

TEST(SimulatedModality, DrawsFollowThePhaseDistribution)
{
  // Phase 2 of p = 2, mu m, sigma h: N(0.50, 0.15), rarely clamped (3.3 sigma).
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed)
  {
    const std::vector<double> s = simulateModality(Condition{ 2, "lmll", "lhll" }, standardNormals(seed));
    for (std::size_t t = 140; t < 280; ++t)
    {
      sum += s[t];
      sum2 += s[t] * s[t];
      ++n;
    }
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.50, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.15, 0.01);
}

TEST(SyntheticModality1, ShapeOfTheThesisTrace)
{
  const SyntheticModality1 shape;
  std::size_t unstable = 0, detected = 0;
  double stable_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
  {
    const Modality1Trace m = syntheticModality1(shape, seed);
    ASSERT_EQ(m.scores.size(), 560u);
    EXPECT_EQ(m.stable_from, 300u);
    EXPECT_EQ(m.source, "synthetic");
    for (std::size_t t = 0; t < 150; ++t)
    {
      EXPECT_TRUE(std::isnan(m.scores[t]));
    }
    for (std::size_t t = 150; t < 300; ++t)
    {
      ++unstable;
      if (!std::isnan(m.scores[t]))
      {
        ++detected;
        EXPECT_GE(m.scores[t], 0.3);
        EXPECT_LT(m.scores[t], 0.9);
      }
    }
    for (std::size_t t = 300; t < 560; ++t)
    {
      ASSERT_FALSE(std::isnan(m.scores[t]));
      EXPECT_GE(m.scores[t], 0.0);
      EXPECT_LE(m.scores[t], 1.0);
      stable_sum += m.scores[t];
    }
  }
  EXPECT_NEAR(static_cast<double>(detected) / unstable, 0.9, 0.02);
  EXPECT_NEAR(stable_sum / (20 * 260), 0.9, 0.005);
  EXPECT_EQ(syntheticModality1(shape, 4).scores[200], syntheticModality1(shape, 4).scores[200]);
}

TEST(SyntheticModality1, FirstDrawsByHandAndBadShape)
{
  SyntheticModality1 shape;
  shape.undetected_until = 0;
  shape.stable_from = 1;
  const Modality1Trace m = syntheticModality1(shape, 9, 3);
  SeededRandom r(modality1Seed(9));
  const double detect = r.uniform(), u = r.uniform();
  if (detect < 0.9)
  {
    EXPECT_DOUBLE_EQ(m.scores[0], 0.3 + 0.6 * u);
  }
  else
  {
    EXPECT_TRUE(std::isnan(m.scores[0]));
  }
  EXPECT_DOUBLE_EQ(m.scores[1], std::min(1.0, std::max(0.0, 0.9 + 0.02 * r.normal())));
  EXPECT_EQ(SyntheticModality1().describe(),
            "frames 0-149 not detected; frames 150-299 unstable: detected with probability 0.9, score ~ U(0.3, 0.9); "
            "frames 300-559 stable and high: score ~ N(0.9, 0.02) clamped to [0, 1]");
  shape.undetected_until = 5;
  EXPECT_THROW(syntheticModality1(shape, 1), std::invalid_argument);
}
