#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "reliability_fusion/fusion/fusion_parameters.h"

using namespace reliability_fusion;

namespace
{
// Expects validate() to throw and its message to name the parameter and the allowed range.
void expectError(const std::function<void(FusionParameters&)>& change, const std::string& name,
                 const std::string& range)
{
  FusionParameters p;
  change(p);
  try
  {
    p.validate();
    ADD_FAILURE() << name << ": bad value accepted";
  }
  catch (const std::invalid_argument& e)
  {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(name + " = ", 0), 0u) << what;
    EXPECT_NE(what.find(range), std::string::npos) << what;
  }
}
}  // namespace

TEST(FusionParameters, DefaultsAreTheThesisDefaults)
{
  FusionParameters p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.window, 5u);
  EXPECT_DOUBLE_EQ(p.prior_mean, 0.5);
  EXPECT_DOUBLE_EQ(p.prior_std, 0.05);
  EXPECT_DOUBLE_EQ(p.epsilon, 1e-6);
  EXPECT_DOUBLE_EQ(p.process_noise, 0.0);
  EXPECT_DOUBLE_EQ(p.threshold, 0.75);
  EXPECT_DOUBLE_EQ(p.slow_threshold, 0.3);
  EXPECT_DOUBLE_EQ(p.brake_threshold, 0.7);
  EXPECT_EQ(p.mode, FusionMode::Thesis);
  EXPECT_FALSE(p.notDetectedIsZero()) << "the thesis treats not detected as missing";
  EXPECT_DOUBLE_EQ(FusionParameters::thesisDefaults().window, 5u);
}

TEST(FusionParameters, RobotDefaultsAreTheRecommendedOnes)
{
  const FusionParameters p = FusionParameters::robotDefaults();
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.mode, FusionMode::Robot);
  EXPECT_EQ(p.window, 12u);
  EXPECT_DOUBLE_EQ(p.prior_mean, 0.5);
  EXPECT_DOUBLE_EQ(p.prior_std, 0.5);
  EXPECT_DOUBLE_EQ(p.process_noise_rate, 0.5);
  EXPECT_DOUBLE_EQ(p.jump_gate, 2.5);
  EXPECT_DOUBLE_EQ(p.variance_floor, 0.005);
  EXPECT_DOUBLE_EQ(p.clear_confidence, 2.0);
  EXPECT_DOUBLE_EQ(p.timeout, 0.5);
  EXPECT_EQ(p.blind_level, Level::Slow);
  EXPECT_TRUE(p.notDetectedIsZero()) << "robot mode: not detected is evidence of absence";
  EXPECT_EQ(FusionParameters::defaults(FusionMode::Robot).window, 12u);
}

TEST(FusionParameters, NamesOfModesPoliciesAndLevels)
{
  FusionMode mode = FusionMode::Thesis;
  EXPECT_TRUE(parseFusionMode("robot", mode));
  EXPECT_EQ(mode, FusionMode::Robot);
  EXPECT_FALSE(parseFusionMode("Robot", mode));
  EXPECT_EQ(toString(FusionMode::Thesis), "thesis");
  NoDetection policy = NoDetection::Auto;
  EXPECT_TRUE(parseNoDetection("zero", policy));
  EXPECT_EQ(policy, NoDetection::Zero);
  EXPECT_FALSE(parseNoDetection("sometimes", policy));
  EXPECT_EQ(toString(NoDetection::Missing), "missing");
  Level level = Level::Clear;
  EXPECT_TRUE(parseBlindLevel("brake", level));
  EXPECT_EQ(level, Level::Brake);
  EXPECT_FALSE(parseBlindLevel("clear", level)) << "blind must never be CLEAR";
  FusionParameters p;
  p.no_detection = NoDetection::Zero;
  EXPECT_TRUE(p.notDetectedIsZero());
  p.mode = FusionMode::Robot;
  p.no_detection = NoDetection::Missing;
  EXPECT_FALSE(p.notDetectedIsZero());
}

TEST(FusionParameters, EveryBadValueNamesItsParameterAndRange)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expectError([](FusionParameters& p) { p.window = 1; }, "window", "in [2, 1000000]");
  expectError([](FusionParameters& p) { p.window = 0; }, "window", "in [2, 1000000]");
  expectError([](FusionParameters& p) { p.window = 1000001; }, "window", "in [2, 1000000]");
  // values whose squares or sums leave the double range would make the fused score NaN
  expectError([](FusionParameters& p) { p.prior_std = 1e-170; }, "prior_std", "in [1e-6, 10]");
  expectError([](FusionParameters& p) { p.prior_std = 1e200; }, "prior_std", "in [1e-6, 10]");
  expectError([](FusionParameters& p) { p.epsilon = 1e-320; }, "epsilon", "in [1e-12, 1]");
  expectError([](FusionParameters& p) { p.process_noise = 1e308; }, "process_noise", "in [0, 1]");
  expectError([](FusionParameters& p) { p.prior_mean = -0.1; }, "prior_mean", "in [0, 1]");
  expectError([](FusionParameters& p) { p.prior_mean = 1.5; }, "prior_mean", "in [0, 1]");
  expectError([&](FusionParameters& p) { p.prior_mean = nan; }, "prior_mean", "in [0, 1]");
  expectError([](FusionParameters& p) { p.prior_std = 0.0; }, "prior_std", "> 0");
  expectError([](FusionParameters& p) { p.prior_std = -0.05; }, "prior_std", "> 0");
  expectError([&](FusionParameters& p) { p.prior_std = inf; }, "prior_std", "> 0");
  expectError([](FusionParameters& p) { p.epsilon = 0.0; }, "epsilon", "> 0");
  expectError([&](FusionParameters& p) { p.epsilon = nan; }, "epsilon", "> 0");
  expectError([](FusionParameters& p) { p.process_noise = -1e-9; }, "process_noise", ">= 0");
  expectError([&](FusionParameters& p) { p.process_noise = inf; }, "process_noise", ">= 0");
  expectError([](FusionParameters& p) { p.threshold = 1.01; }, "threshold", "in [0, 1]");
  expectError([](FusionParameters& p) { p.threshold = -0.01; }, "threshold", "in [0, 1]");
  expectError([](FusionParameters& p) { p.slow_threshold = 2.0; }, "slow_threshold", "in [0, 1]");
  expectError([](FusionParameters& p) { p.brake_threshold = -1.0; }, "brake_threshold", "in [0, 1]");
  expectError(
      [](FusionParameters& p) {
        p.slow_threshold = 0.8;
        p.brake_threshold = 0.5;
      },
      "brake_threshold", "in [slow_threshold, 1]");
  expectError([](FusionParameters& p) { p.timeout = 0.0; }, "timeout", "in [0.001, 3600] s");
  expectError([&](FusionParameters& p) { p.timeout = nan; }, "timeout", "in [0.001, 3600] s");
  expectError([](FusionParameters& p) { p.process_noise_rate = 0.0; }, "process_noise_rate", "(> 0)");
  expectError([](FusionParameters& p) { p.process_noise_rate = 1e3; }, "process_noise_rate", "in [1e-4, 100]");
  expectError([](FusionParameters& p) { p.variance_floor = 0.0; }, "variance_floor", "in [1e-4, 0.25]");
  expectError([](FusionParameters& p) { p.variance_floor = 0.3; }, "variance_floor", "in [1e-4, 0.25]");
  expectError([](FusionParameters& p) { p.clear_confidence = -1.0; }, "clear_confidence", "in [0, 10]");
  expectError([](FusionParameters& p) { p.jump_gate = 11.0; }, "jump_gate", "in [0, 10]");
  expectError([](FusionParameters& p) { p.blind_level = Level::Clear; }, "blind_level", "'slow' or 'brake'");
}

TEST(FusionParameters, BoundaryValuesAreAccepted)
{
  FusionParameters p;
  p.window = 2;
  p.prior_mean = 0.0;
  p.threshold = 1.0;
  p.slow_threshold = 0.0;
  p.brake_threshold = 0.0;
  p.process_noise = 0.0;
  p.prior_std = 1e-6;
  p.epsilon = 1e-12;
  EXPECT_NO_THROW(p.validate());
  p.window = 1000000;
  p.prior_std = 10.0;
  p.epsilon = 1.0;
  p.process_noise = 1.0;
  EXPECT_NO_THROW(p.validate());
  p.prior_mean = 1.0;
  p.threshold = 0.0;
  p.brake_threshold = 1.0;
  EXPECT_NO_THROW(p.validate());
}
