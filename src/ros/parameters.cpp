#include "reliability_fusion/ros/parameters.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace reliability_fusion
{

std::string describe(const XmlRpc::XmlRpcValue& value)
{
  XmlRpc::XmlRpcValue copy = value;
  switch (copy.getType())
  {
    case XmlRpc::XmlRpcValue::TypeString:
      return "'" + static_cast<std::string>(copy) + "'";
    case XmlRpc::XmlRpcValue::TypeArray:
    {
      std::string s = "[";
      for (int i = 0; i < copy.size(); ++i)
      {
        s += (i ? ", " : "") + describe(copy[i]);
      }
      return s + "]";
    }
    default:
    {
      std::ostringstream out;
      copy.write(out);
      return out.str();
    }
  }
}

namespace
{
bool fetch(const ros::NodeHandle& pnh, const std::string& name, XmlRpc::XmlRpcValue& v)
{
  return pnh.getParam(name, v);
}

[[noreturn]] void wrongType(const std::string& name, const XmlRpc::XmlRpcValue& v, const std::string& range)
{
  throw std::invalid_argument(parameterError("~" + name, describe(v), range));
}

std::string trimmed(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t'\"");
  const auto e = s.find_last_not_of(" \t'\"");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}
}  // namespace

void readParameter(const ros::NodeHandle& pnh, const std::string& name, double& value, const std::string& range)
{
  XmlRpc::XmlRpcValue v;
  if (!fetch(pnh, name, v))
    return;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    value = static_cast<double>(v);
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    value = static_cast<int>(v);
  else
    wrongType(name, v, "a number " + range);
}

void readParameter(const ros::NodeHandle& pnh, const std::string& name, float& value, const std::string& range)
{
  double d = value;
  readParameter(pnh, name, d, range);
  value = static_cast<float>(d);
}

namespace
{
long long readInteger(const ros::NodeHandle& pnh, const std::string& name, long long value, const std::string& range)
{
  XmlRpc::XmlRpcValue v;
  if (!fetch(pnh, name, v))
    return value;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    return static_cast<int>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
  {
    const double d = static_cast<double>(v);
    if (std::floor(d) == d && std::fabs(d) < 1e15)
      return static_cast<long long>(d);
  }
  wrongType(name, v, "an integer " + range);
}
}  // namespace

void readParameter(const ros::NodeHandle& pnh, const std::string& name, int& value, const std::string& range)
{
  const long long v = readInteger(pnh, name, value, range);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw std::invalid_argument(parameterError("~" + name, std::to_string(v), "an integer " + range));
  value = static_cast<int>(v);
}

void readParameter(const ros::NodeHandle& pnh, const std::string& name, std::size_t& value, const std::string& range)
{
  const long long v = readInteger(pnh, name, static_cast<long long>(value), range);
  if (v < 0)
    throw std::invalid_argument(parameterError("~" + name, std::to_string(v), "an integer " + range));
  value = static_cast<std::size_t>(v);
}

void readParameter(const ros::NodeHandle& pnh, const std::string& name, bool& value, const std::string& range)
{
  XmlRpc::XmlRpcValue v;
  if (!fetch(pnh, name, v))
    return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
    wrongType(name, v, range);
  value = static_cast<bool>(v);
}

void readParameter(const ros::NodeHandle& pnh, const std::string& name, std::string& value, const std::string& range)
{
  XmlRpc::XmlRpcValue v;
  if (!fetch(pnh, name, v))
    return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    wrongType(name, v, range);
  value = static_cast<std::string>(v);
}

void readParameter(const ros::NodeHandle& pnh, const std::string& name, std::vector<std::string>& value,
                   const std::string& range)
{
  XmlRpc::XmlRpcValue v;
  if (!fetch(pnh, name, v))
    return;
  std::vector<std::string> items;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeArray)
  {
    for (int i = 0; i < v.size(); ++i)
    {
      if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString)
        wrongType(name, v, range);
      items.push_back(static_cast<std::string>(v[i]));
    }
  }
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeString)
  {
    std::string text = static_cast<std::string>(v);
    const auto open = text.find_first_not_of(" \t");
    if (open != std::string::npos && text[open] == '[')
    {
      const auto close = text.find_last_not_of(" \t");
      if (text[close] != ']')
        wrongType(name, v, range);
      text = text.substr(open + 1, close - open - 1);
    }
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
      items.push_back(trimmed(item));
    if (items.size() == 1 && items[0].empty())
      items.clear();
  }
  else
  {
    wrongType(name, v, range);
  }
  value = items;
}

std::string privateParameterError(const std::string& core_message)
{
  // "NAME = V is out of range: NAME must be R" -> "~NAME = V is out of range: ~NAME must be R"
  std::string message = core_message;
  const std::string name = message.substr(0, message.find(" = "));
  const std::string must = ": " + name + " must";
  const auto at = message.find(must);
  if (at != std::string::npos)
  {
    message.replace(at, must.size(), ": ~" + name + " must");
  }
  return "~" + message;
}

}  // namespace reliability_fusion
