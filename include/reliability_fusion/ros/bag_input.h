// Reading a topic of a bag defensively, for the offline tools (score_clouds --bag, score_scans):
// the topic and its type checked up front, and each message's bytes checked (serialized_checks.h)
// before ros::serialization reads them. Header-only; the tools link rosbag.
#pragma once

#include <cstdint>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

#include <boost/make_shared.hpp>
#include <console_bridge/console.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "reliability_fusion/ros/bag_check.h"
#include "reliability_fusion/ros/serialized_checks.h"

namespace reliability_fusion
{

/// Bytes of the largest message read from a bag (a cloud at the readers' limit, 1 GiB, and its fields).
constexpr std::uint32_t kMaxBagMessageBytes = (1u << 30) + (1u << 20);

/// Opens `path` for reading `topic`: checkBagFile first (rosbag itself reads out of bounds on a
/// damaged bag), with the bag libraries' own console output off (their messages come back in the
/// exception). Throws std::runtime_error "cannot read the bag 'PATH': ...".
inline void openBag(rosbag::Bag& bag, const std::string& path, const std::string& topic)
{
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  checkBagFile(path, topic);
  try
  {
    bag.open(path, rosbag::bagmode::Read);
  }
  catch (const rosbag::BagException& e)
  {
    throw std::runtime_error("cannot read the bag '" + path + "': " + e.what());
  }
}

/// Throws std::runtime_error "BAG: no topic T (topics: ...)" or "BAG: topic T is X, not TYPE"
/// unless every connection of `topic` in the bag carries `datatype`.
inline void checkBagTopic(const rosbag::Bag& bag, const std::string& bag_name, const std::string& topic,
                          const std::string& datatype)
{
  rosbag::View all(bag);
  std::set<std::string> topics;
  for (const rosbag::ConnectionInfo* c : all.getConnections())
  {
    topics.insert(c->topic);
    if (c->topic == topic && c->datatype != datatype)
      throw std::runtime_error(bag_name + ": topic " + topic + " is " + c->datatype + ", not " + datatype);
  }
  if (!topics.count(topic))
  {
    std::string list;
    for (const auto& t : topics)
      list += (list.empty() ? "" : ", ") + t;
    throw std::runtime_error(bag_name + ": no topic " + topic + " (topics: " + (list.empty() ? "none" : list) + ")");
  }
}

/// The message of `m` as M, its bytes checked by `check` (e.g. checkSerializedPointCloud2) first.
/// Throws std::invalid_argument (corrupt or truncated message, or larger than kMaxBagMessageBytes),
/// std::runtime_error when it is not an M, or rosbag::BagException from the bag itself.
template <class M>
boost::shared_ptr<M> readCheckedMessage(const rosbag::MessageInstance& m,
                                        void (*check)(const std::uint8_t*, std::size_t))
{
  if (m.getDataType() != ros::message_traits::datatype<M>() ||
      (m.getMD5Sum() != "*" && m.getMD5Sum() != ros::message_traits::md5sum<M>()))
    throw std::runtime_error("a message of type " + m.getDataType() + " (" + m.getMD5Sum() + "), not " +
                             ros::message_traits::datatype<M>());
  const std::uint32_t size = m.size();
  if (size > kMaxBagMessageBytes)
    throw std::invalid_argument("a message of " + std::to_string(size) + " bytes (at most " +
                                std::to_string(kMaxBagMessageBytes) + ")");
  std::unique_ptr<std::uint8_t[]> bytes(new std::uint8_t[size > 0 ? size : 1]);
  ros::serialization::OStream out(bytes.get(), size);
  m.write(out);
  check(bytes.get(), size);
  auto msg = boost::make_shared<M>();
  ros::serialization::IStream in(bytes.get(), size);
  ros::serialization::deserialize(in, *msg);
  return msg;
}

}  // namespace reliability_fusion
