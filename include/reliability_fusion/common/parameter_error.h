// The format of every parameter error of the package: "NAME = VALUE is out of range: NAME must be
// RANGE". Header-only, standard library only: every core (fusion, camera, cloud, laser) uses it.
#pragma once

#include <sstream>
#include <string>

namespace reliability_fusion
{

inline std::string parameterError(const std::string& name, const std::string& value, const std::string& range)
{
  return name + " = " + value + " is out of range: " + name + " must be " + range;
}

inline std::string parameterError(const std::string& name, double value, const std::string& range)
{
  std::ostringstream v;
  v << value;
  return parameterError(name, v.str(), range);
}

}  // namespace reliability_fusion
