#include <gtest/gtest.h>

#include <cmath>

#include "reliability_fusion/visualization/reliability_colour.h"

using namespace reliability_fusion;

TEST(ReliabilityColour, TheFusedPersonsThreeCases)
{
  const ColourMap map;  // reliable_std 0.05
  EXPECT_EQ(fusedReliability(0.9, 0.0004, 0.75, 2, false, map), Reliability::Reliable);     // std 0.02
  EXPECT_EQ(fusedReliability(0.9, 0.01, 0.75, 2, false, map), Reliability::Uncertain);      // std 0.1
  EXPECT_EQ(fusedReliability(0.5, 0.0004, 0.75, 2, false, map), Reliability::Uncertain);    // below theta
  EXPECT_EQ(fusedReliability(0.9, 0.0004, 0.75, 0, false, map), Reliability::Unreliable);   // prior only
  EXPECT_EQ(fusedReliability(std::nan(""), 0.0004, 0.75, 1, false, map), Reliability::Unreliable);
  EXPECT_EQ(fusedReliability(0.75, 0.0025, 0.75, 1, false, map), Reliability::Reliable);    // both bounds inclusive
}

TEST(ReliabilityColour, Modalities)
{
  const ColourMap map;
  EXPECT_EQ(modalityReliability(true, 1e-4, false, map), Reliability::Reliable);
  EXPECT_EQ(modalityReliability(true, 0.04, false, map), Reliability::Uncertain);
  EXPECT_EQ(modalityReliability(false, 1e-4, false, map), Reliability::Unreliable);
  EXPECT_EQ(modalityReliability(true, std::nan(""), false, map), Reliability::Unreliable);
}

TEST(ReliabilityColour, ColoursAndFading)
{
  const ColourMap map;
  auto g = colourOf(Reliability::Reliable, -1.0, 0.5, map);
  EXPECT_FLOAT_EQ(g[0], map.green[0]);
  EXPECT_FLOAT_EQ(g[1], map.green[1]);
  EXPECT_FLOAT_EQ(g[3], 1.0f);
  EXPECT_FLOAT_EQ(colourOf(Reliability::Uncertain, 0.0, 0.5, map)[0], map.amber[0]);
  EXPECT_FLOAT_EQ(colourOf(Reliability::Unreliable, 0.0, 0.5, map)[0], map.red[0]);
  EXPECT_FLOAT_EQ(colourOf(Reliability::Reliable, 0.25, 0.5, map)[3], 1.0f - 0.5f * (1.0f - map.min_alpha));
  EXPECT_FLOAT_EQ(colourOf(Reliability::Reliable, 5.0, 0.5, map)[3], map.min_alpha);
}

TEST(ReliabilityColour, RobotModeUsesItsOwnStdLimit)
{
  const ColourMap map;
  // robot-mode variances never go below the floor (std 0.07): its limit is 0.1
  EXPECT_EQ(fusedReliability(0.9, 0.0049, 0.75, 2, true, map), Reliability::Reliable);    // std 0.07
  EXPECT_EQ(fusedReliability(0.9, 0.0049, 0.75, 2, false, map), Reliability::Uncertain);  // thesis: > 0.05
  EXPECT_EQ(fusedReliability(0.9, 0.0121, 0.75, 2, true, map), Reliability::Uncertain);   // std 0.11
  EXPECT_EQ(modalityReliability(true, 0.005, true, map), Reliability::Reliable);
  EXPECT_EQ(modalityReliability(true, 0.0225, true, map), Reliability::Uncertain);        // std 0.15
}
