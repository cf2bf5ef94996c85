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
  if (window < 2 || window > kMaxWindow)
  {
    throw std::invalid_argument(parameterError("window", std::to_string(window), "an integer in [2, 1000000]"));
  }
  requireUnit("prior_mean", prior_mean);
  // Bounds keep every precision finite: a variance that underflows to 0 or overflows to inf
  // would make the fused score NaN.
  if (!(prior_std >= 1e-6 && prior_std <= 10.0))
  {
    throw std::invalid_argument(parameterError("prior_std", prior_std, "in [1e-6, 10] (> 0)"));
  }
  if (!(epsilon >= 1e-12 && epsilon <= 1.0))
  {
    throw std::invalid_argument(parameterError("epsilon", epsilon, "in [1e-12, 1] (> 0)"));
  }
  if (!(process_noise >= 0.0 && process_noise <= 1.0))
  {
    throw std::invalid_argument(parameterError("process_noise", process_noise, "in [0, 1] (>= 0)"));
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
