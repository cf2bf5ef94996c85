// Shared by the rostests (tier 2): waiting without timing luck, the newest diagnostics and every
// /rosout message as they arrive, and the checks that a bad parameter stops a nodelet (through a
// real manager's load service) and a plain node (exit status 1), with a message naming it.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

namespace reliability_fusion
{
namespace rostest
{

/// Polls `condition` until it holds or `seconds` of wall time passed.
inline bool waitUntil(const std::function<bool()>& condition, double seconds, double poll = 0.02)
{
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(seconds);
  while (!condition())
  {
    if (ros::WallTime::now() >= until)
      return false;
    ros::WallDuration(poll).sleep();
  }
  return true;
}

/// The value of `key` in a status, or "<missing KEY>".
inline std::string valueOf(const diagnostic_msgs::DiagnosticStatus& s, const std::string& key)
{
  for (const auto& kv : s.values)
    if (kv.key == key)
      return kv.value;
  return "<missing " + key + ">";
}

/// The newest diagnostics status per name and every /rosout message.
class Monitor
{
public:
  explicit Monitor(ros::NodeHandle& nh)
  {
    diagnostics_sub_ = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mutex_);
          for (const auto& s : m->status)
            diagnostics_[s.name] = s;
        });
    log_sub_ = nh.subscribe<rosgraph_msgs::Log>("/rosout", 1000, [this](const rosgraph_msgs::Log::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex_);
      logs_.push_back(m->msg);
    });
  }

  /// The newest status whose name contains `part`.
  bool status(const std::string& part, diagnostic_msgs::DiagnosticStatus& out)
  {
    std::lock_guard<std::mutex> l(mutex_);
    for (const auto& kv : diagnostics_)
    {
      if (kv.first.find(part) != std::string::npos)
      {
        out = kv.second;
        return true;
      }
    }
    return false;
  }

  /// The value of `key` in the newest status whose name contains `part`.
  std::string value(const std::string& part, const std::string& key)
  {
    diagnostic_msgs::DiagnosticStatus s;
    return status(part, s) ? valueOf(s, key) : "<no status " + part + ">";
  }

  /// /rosout messages that contain both `a` and `b`.
  std::size_t logsContaining(const std::string& a, const std::string& b = "")
  {
    std::lock_guard<std::mutex> l(mutex_);
    std::size_t n = 0;
    for (const auto& m : logs_)
      n += m.find(a) != std::string::npos && m.find(b) != std::string::npos ? 1 : 0;
    return n;
  }

  bool waitForLog(const std::string& a, const std::string& b, double seconds)
  {
    return waitUntil([&] { return logsContaining(a, b) > 0; }, seconds);
  }

private:
  std::mutex mutex_;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> diagnostics_;
  std::vector<std::string> logs_;
  ros::Subscriber diagnostics_sub_, log_sub_;
};

/// Loads `type` as nodelet `name` into `manager` (e.g. "/manager") after setting ~param = value;
/// success when the manager refuses it and "NAME: refusing to start: ..." with `message` is logged.
inline ::testing::AssertionResult refusesToLoad(ros::NodeHandle& nh, Monitor& monitor, const std::string& manager,
                                                const std::string& type, const std::string& name,
                                                const std::string& param, const XmlRpc::XmlRpcValue& value,
                                                const std::string& message)
{
  ros::ServiceClient load = nh.serviceClient<nodelet::NodeletLoad>(manager + "/load_nodelet");
  if (!load.waitForExistence(ros::Duration(20.0)))
    return ::testing::AssertionFailure() << "no " << manager << "/load_nodelet service";
  XmlRpc::XmlRpcValue v = value;
  nh.setParam(name + "/" + param, v);
  nodelet::NodeletLoad srv;
  srv.request.name = name;
  srv.request.type = type;
  if (load.call(srv) && srv.response.success)
    return ::testing::AssertionFailure() << type << " loaded with a bad ~" << param;
  if (!monitor.waitForLog(name + ": refusing to start: ", message, 10.0))
    return ::testing::AssertionFailure() << "no refusal of " << name << " naming '" << message << "'";
  return ::testing::AssertionSuccess();
}

/// Runs the plain node `executable` as `name` with ~param = yaml (set with `rosparam set`, parsed like a
/// launch file's value); success when it exits with status 1 and its output contains `message`.
inline ::testing::AssertionResult nodeRefuses(const std::string& executable, const std::string& name,
                                              const std::string& param, const std::string& yaml,
                                              const std::string& message)
{
  const std::string set = "rosparam set " + name + "/" + param + " \"" + yaml + "\"";
  if (std::system(set.c_str()) != 0)
    return ::testing::AssertionFailure() << set << " failed";
  const std::string cmd = "timeout 20 '" + executable + "' __name:=" + name.substr(1) + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p)
    return ::testing::AssertionFailure() << "cannot run " << executable;
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof(buf), p))
    output += buf;
  const int status = ::pclose(p);
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 1))
    return ::testing::AssertionFailure() << "exit status " << status << ", not 1: " << output;
  if (output.find(message) == std::string::npos)
    return ::testing::AssertionFailure() << "'" << message << "' not in: " << output;
  return ::testing::AssertionSuccess();
}

}  // namespace rostest
}  // namespace reliability_fusion
