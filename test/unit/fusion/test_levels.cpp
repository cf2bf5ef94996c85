#include <gtest/gtest.h>

#include "reliability_fusion/fusion/levels.h"

using namespace reliability_fusion;

TEST(Levels, ThesisLevelsAreThresholdsOfTheFusedScore)
{
  EXPECT_EQ(levelOf(0.29, 0.3, 0.7), Level::Clear);
  EXPECT_EQ(levelOf(0.3, 0.3, 0.7), Level::Slow);
  EXPECT_EQ(levelOf(0.69, 0.3, 0.7), Level::Slow);
  EXPECT_EQ(levelOf(0.7, 0.3, 0.7), Level::Brake);
  EXPECT_EQ(toString(Level::Brake), "brake");
}

TEST(Levels, RobotClearNeedsConfidence)
{
  // mean 0.1, std 0.1: 0.1 + 1.5 * 0.1 = 0.25 < 0.3 -> CLEAR; std 0.15: 0.325 -> SLOW
  EXPECT_EQ(robotLevelOf(0.1, 0.01, true, 0.3, 0.7, 1.5, Level::Slow), Level::Clear);
  EXPECT_EQ(robotLevelOf(0.1, 0.0225, true, 0.3, 0.7, 1.5, Level::Slow), Level::Slow);
  EXPECT_EQ(robotLevelOf(0.1, 0.0225, true, 0.3, 0.7, 0.0, Level::Slow), Level::Clear);
}

TEST(Levels, RobotBrakesAtTheThreshold)
{
  EXPECT_EQ(robotLevelOf(0.7, 0.2, true, 0.3, 0.7, 1.5, Level::Slow), Level::Brake);
  EXPECT_EQ(robotLevelOf(0.69, 0.0, true, 0.3, 0.7, 1.5, Level::Slow), Level::Slow);
}

TEST(Levels, BlindIsNeverClear)
{
  EXPECT_EQ(robotLevelOf(0.0, 0.0, false, 0.3, 0.7, 1.5, Level::Slow), Level::Slow);
  EXPECT_EQ(robotLevelOf(0.0, 0.0, false, 0.3, 0.7, 1.5, Level::Brake), Level::Brake);
  EXPECT_EQ(robotLevelOf(0.0, 0.0, false, 0.3, 0.7, 1.5, Level::Clear), Level::Slow);
  EXPECT_EQ(robotLevelOf(0.9, 0.0, false, 0.3, 0.7, 1.5, Level::Slow), Level::Brake);
}
