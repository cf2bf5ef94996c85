// pipeline_manager: a nodelet manager that loads its own nodelets, so that one process is the whole
// unit that `respawn="true"` restarts after a crash (no loader processes to reload them). It is a
// nodelet::Loader with the usual ROS API (~load_nodelet, ~unload_nodelet, ~list), so standard
// `nodelet load TYPE MANAGER` loaders can add more nodelets (e.g. a camera driver, for zero copy).
//
//   ~nodelets: [{name: /camera/scorer, type: reliability_fusion/CameraScorerNodelet,
//                remap: {image: /camera/image_raw}, enabled: true}, ...]
// (`enabled: false` leaves an entry out, so that a launch file can switch nodelets with its args).
// A remap's names are resolved in the nodelet's namespace, as a loader's <remap> would be. Each
// nodelet reads its parameters from its own name's namespace. Publishes its process id as ~pid.
#include <unistd.h>

#include <string>
#include <vector>

#include <nodelet/loader.h>
#include <ros/ros.h>

#include "reliability_fusion/ros/parameters.h"

namespace
{
struct Entry
{
  std::string name, type;
  nodelet::M_string remappings;
};

std::string member(XmlRpc::XmlRpcValue& item, const std::string& key)
{
  if (!item.hasMember(key) || item[key].getType() != XmlRpc::XmlRpcValue::TypeString)
    throw std::invalid_argument(reliability_fusion::parameterError(
        "~nodelets", reliability_fusion::describe(item), "a list of {name: NAME, type: PKG/TYPE, remap: {...}}"));
  return static_cast<std::string>(item[key]);
}

std::vector<Entry> readNodelets(const ros::NodeHandle& pnh)
{
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("nodelets", list))
    return {};
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw std::invalid_argument(reliability_fusion::parameterError("~nodelets", reliability_fusion::describe(list),
                                                                   "a list of {name, type, remap}"));
  std::vector<Entry> out;
  for (int i = 0; i < list.size(); ++i)
  {
    XmlRpc::XmlRpcValue& item = list[i];
    if (item.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      throw std::invalid_argument(reliability_fusion::parameterError("~nodelets", reliability_fusion::describe(item),
                                                                     "a list of {name, type, remap}"));
    if (item.hasMember("enabled") && item["enabled"].getType() == XmlRpc::XmlRpcValue::TypeBoolean &&
        !static_cast<bool>(item["enabled"]))
      continue;  // checked first: a nodelet switched off may have empty remaps
    Entry e;
    e.name = ros::names::resolve(member(item, "name"));
    e.type = member(item, "type");
    if (item.hasMember("remap"))
    {
      XmlRpc::XmlRpcValue& remap = item["remap"];
      if (remap.getType() != XmlRpc::XmlRpcValue::TypeStruct)
        throw std::invalid_argument(reliability_fusion::parameterError(
            "~nodelets[" + std::to_string(i) + "].remap", reliability_fusion::describe(remap), "{from: to, ...}"));
      const std::string ns = ros::names::parentNamespace(e.name);
      for (auto it = remap.begin(); it != remap.end(); ++it)
      {
        if (it->second.getType() != XmlRpc::XmlRpcValue::TypeString || static_cast<std::string>(it->second).empty())
          throw std::invalid_argument(reliability_fusion::parameterError(
              "~nodelets[" + std::to_string(i) + "].remap." + it->first, reliability_fusion::describe(it->second),
              "a topic name"));
        e.remappings[ros::names::resolve(ns, it->first, false)] =
            ros::names::resolve(ns, static_cast<std::string>(it->second), false);
      }
    }
    out.push_back(e);
  }
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "pipeline_manager");
  ros::NodeHandle pnh("~");
  std::vector<Entry> nodelets;
  try
  {
    nodelets = readNodelets(pnh);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("%s: refusing to start: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
  nodelet::Loader manager(pnh);  // the manager's services in ~, like `nodelet manager`
  for (const Entry& e : nodelets)
  {
    if (!manager.load(e.name, e.type, e.remappings, nodelet::V_string()))
    {
      ROS_FATAL("%s: could not load %s (%s); exiting (respawn retries)", ros::this_node::getName().c_str(),
                e.name.c_str(), e.type.c_str());
      return 1;
    }
  }
  pnh.setParam("pid", static_cast<int>(::getpid()));
  ROS_INFO("%s: running %zu nodelet(s), pid %d", ros::this_node::getName().c_str(), nodelets.size(),
           static_cast<int>(::getpid()));
  ros::spin();
  return 0;
}
