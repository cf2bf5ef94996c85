#include "reliability_fusion/fusion_parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace reliability_fusion
{

std::string parameterError(const std::string& name, const std::string& value, const std::string& range)
{
  return name + " = " + value + " is out of range: " + name + " must be " + range;
}

std::string parameterError(const std::string& name, double value, const std::string& range)
{
  std::ostringstream v;
  v << value;
  return parameterError(name, v.str(), range);
}

namespace
{
void requireUnit(const char* name, double value)
{
  if (!(value >= 0.0 && value <= 1.0))
  {
    throw std::invalid_argument(parameterError(name, value, "in [0, 1]"));
  }
}
}  // namespace

void FusionParameters::validate() const
{
  if (window < 2)
  {
    throw std::invalid_argument(parameterError("window", std::to_string(window), "an integer >= 2"));
  }
  requireUnit("prior_mean", prior_mean);
  if (!(prior_std > 0.0) || !std::isfinite(prior_std))
  {
    throw std::invalid_argument(parameterError("prior_std", prior_std, "finite and > 0"));
  }
  if (!(epsilon > 0.0) || !std::isfinite(epsilon))
  {
    throw std::invalid_argument(parameterError("epsilon", epsilon, "finite and > 0"));
  }
  if (!(process_noise >= 0.0) || !std::isfinite(process_noise))
  {
    throw std::invalid_argument(parameterError("process_noise", process_noise, "finite and >= 0"));
  }
  requireUnit("threshold", threshold);
  requireUnit("slow_threshold", slow_threshold);
  requireUnit("brake_threshold", brake_threshold);
  if (brake_threshold < slow_threshold)
  {
    std::ostringstream range;
    range << "in [slow_threshold, 1] = [" << slow_threshold << ", 1]";
    throw std::invalid_argument(parameterError("brake_threshold", brake_threshold, range.str()));
  }
}

}  // namespace reliability_fusion
