// Reading private parameters with a clear error (the parameter and what it should be). The range
// checks themselves live in the ROS-free cores' validate().
#pragma once

#include <stdexcept>
#include <string>

#include <ros/node_handle.h>

#include "reliability_fusion/fusion_parameters.h"

namespace reliability_fusion
{

/// Reads ~name into value when it is set; a value of the wrong type throws std::invalid_argument
/// "~name = <value> is out of range: ~name must be <range>".
template <typename T>
void readParameter(const ros::NodeHandle& pnh, const std::string& name, T& value, const std::string& range)
{
  if (pnh.hasParam(name) && !pnh.getParam(name, value))
  {
    XmlRpc::XmlRpcValue v;
    pnh.getParam(name, v);
    throw std::invalid_argument(parameterError("~" + name, v.toXml(), range));
  }
}

/// The same for a float (ROS stores doubles).
inline void readParameter(const ros::NodeHandle& pnh, const std::string& name, float& value, const std::string& range)
{
  double d = value;
  readParameter(pnh, name, d, range);
  value = static_cast<float>(d);
}

}  // namespace reliability_fusion
