#include "reliability_fusion/fusion/fusion_parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace reliability_fusion
{

std::string toString(FusionMode mode)
{
  return mode == FusionMode::Robot ? "robot" : "thesis";
}

std::string toString(NoDetection policy)
{
  switch (policy)
  {
    case NoDetection::Missing:
      return "missing";
    case NoDetection::Zero:
      return "zero";
    case NoDetection::Auto:
      break;
  }
  return "auto";
}

bool parseFusionMode(const std::string& text, FusionMode& mode)
{
  if (text == "thesis" || text == "robot")
  {
    mode = text == "robot" ? FusionMode::Robot : FusionMode::Thesis;
    return true;
  }
  return false;
}

bool parseNoDetection(const std::string& text, NoDetection& policy)
{
  if (text == "auto")
    policy = NoDetection::Auto;
  else if (text == "missing")
    policy = NoDetection::Missing;
  else if (text == "zero")
    policy = NoDetection::Zero;
  else
    return false;
  return true;
}

bool parseBlindLevel(const std::string& text, Level& level)
{
  if (text == "slow" || text == "brake")
  {
    level = text == "brake" ? Level::Brake : Level::Slow;
    return true;
  }
  return false;
}

FusionParameters FusionParameters::thesisDefaults()
{
  return FusionParameters();
}

FusionParameters FusionParameters::robotDefaults()
{
  FusionParameters p;
  p.mode = FusionMode::Robot;
  p.window = 12;
  p.prior_std = 0.5;  // nothing is known before the first score
  return p;
}

FusionParameters FusionParameters::defaults(FusionMode mode)
{
  return mode == FusionMode::Robot ? robotDefaults() : thesisDefaults();
}

bool FusionParameters::notDetectedIsZero() const
{
  if (no_detection == NoDetection::Auto)
  {
    return mode == FusionMode::Robot;
  }
  return no_detection == NoDetection::Zero;
}

namespace
{
void requireIn(const char* name, double value, double low, double high, const std::string& range)
{
  if (!(value >= low && value <= high))
  {
    throw std::invalid_argument(parameterError(name, value, range));
  }
}
}  // namespace

void FusionParameters::validate() const
{
  if (window < 2 || window > kMaxWindow)
  {
    throw std::invalid_argument(parameterError("window", std::to_string(window), "an integer in [2, 1000000]"));
  }
  requireIn("prior_mean", prior_mean, 0.0, 1.0, "in [0, 1]");
  // Bounds keep every precision finite: a variance that underflows to 0 or overflows to inf
  // would make the fused score NaN.
  requireIn("prior_std", prior_std, 1e-6, 10.0, "in [1e-6, 10] (> 0)");
  requireIn("epsilon", epsilon, 1e-12, 1.0, "in [1e-12, 1] (> 0)");
  requireIn("process_noise", process_noise, 0.0, 1.0, "in [0, 1] (>= 0)");
  requireIn("threshold", threshold, 0.0, 1.0, "in [0, 1]");
  requireIn("slow_threshold", slow_threshold, 0.0, 1.0, "in [0, 1]");
  requireIn("brake_threshold", brake_threshold, 0.0, 1.0, "in [0, 1]");
  if (brake_threshold < slow_threshold)
  {
    std::ostringstream range;
    range << "in [slow_threshold, 1] = [" << slow_threshold << ", 1]";
    throw std::invalid_argument(parameterError("brake_threshold", brake_threshold, range.str()));
  }
  requireIn("timeout", timeout, 1e-3, 3600.0, "in [0.001, 3600] s");
  // The estimate's uncertainty must grow with time, or the robot mode latches like the thesis.
  requireIn("process_noise_rate", process_noise_rate, 1e-4, 100.0, "in [1e-4, 100] per second (> 0)");
  requireIn("variance_floor", variance_floor, 1e-4, 0.25, "in [1e-4, 0.25]");
  requireIn("jump_gate", jump_gate, 0.0, 10.0, "in [0, 10] (0: off)");
  requireIn("clear_confidence", clear_confidence, 0.0, 10.0, "in [0, 10]");
  if (blind_level != Level::Slow && blind_level != Level::Brake)
  {
    throw std::invalid_argument(parameterError("blind_level", "'" + toString(blind_level) + "'", "'slow' or 'brake'"));
  }
}

}  // namespace reliability_fusion
