// The one way the package's ROS wrappers read private parameters: a value of the wrong type stops
// the nodelet with "~name = <value> is out of range: ~name must be <range>". The range checks
// themselves live in the ROS-free cores' validate().
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "reliability_fusion/common/parameter_error.h"

namespace reliability_fusion
{

/// A parameter value as a user wrote it ('text' for strings, [a, b] for lists).
std::string describe(const XmlRpc::XmlRpcValue& value);

/// Each reads ~name into `value` when it is set and leaves it unchanged otherwise. Numbers accept
/// integers and doubles; integers accept doubles with an integral value.
void readParameter(const ros::NodeHandle& pnh, const std::string& name, double& value, const std::string& range);
void readParameter(const ros::NodeHandle& pnh, const std::string& name, float& value, const std::string& range);
void readParameter(const ros::NodeHandle& pnh, const std::string& name, int& value, const std::string& range);
void readParameter(const ros::NodeHandle& pnh, const std::string& name, std::size_t& value, const std::string& range);
void readParameter(const ros::NodeHandle& pnh, const std::string& name, bool& value, const std::string& range);
void readParameter(const ros::NodeHandle& pnh, const std::string& name, std::string& value, const std::string& range);
/// A list of strings; also accepts the string "[a, b, c]" or "a,b,c" (what `rosrun ... _name:=[a, b]`
/// sets, since roscpp stores command-line values as strings).
void readParameter(const ros::NodeHandle& pnh, const std::string& name, std::vector<std::string>& value,
                   const std::string& range);

/// "~" + the message of a core's validate() with every parameter name prefixed by "~".
std::string privateParameterError(const std::string& core_message);

}  // namespace reliability_fusion
