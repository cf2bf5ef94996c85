// Bag messages from raw bytes, as score_clouds --bag and score_scans read them and as the nodes
// receive them: the serialized-layout check (serialized_checks.h), then ros::serialization of a
// PointCloud2, a LaserScan or a ModalityScore, then what each tool or node does with it
// (cloudToPoints; planarScanFromMessage, checkScan and the laser scorer; the fusion core and its
// FusedScore). Bytes the check passes must deserialize exactly (no exception, every byte used).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "reliability_fusion/ros/conversions.h"
#include "reliability_fusion/ros/fusion_conversions.h"
#include "reliability_fusion/ros/laser_scorer_ros.h"
#include "reliability_fusion/ros/serialized_checks.h"

namespace
{
template <class M>
bool deserializeChecked(const uint8_t* data, std::size_t size, void (*check)(const std::uint8_t*, std::size_t), M& msg)
{
  try
  {
    check(data, size);
  }
  catch (const std::invalid_argument&)
  {
    return false;
  }
  try
  {
    ros::serialization::IStream in(const_cast<uint8_t*>(data), static_cast<uint32_t>(size));
    ros::serialization::deserialize(in, msg);
    if (in.getLength() != 0 || ros::serialization::serializationLength(msg) != size)
      std::abort();  // the check passed bytes that are not exactly one message
  }
  catch (const std::exception&)
  {
    std::abort();  // the check passed a message ros::serialization refuses
  }
  return true;
}

void cloud(const uint8_t* data, std::size_t size)
{
  sensor_msgs::PointCloud2 msg;
  if (!deserializeChecked(data, size, reliability_fusion::checkSerializedPointCloud2, msg))
    return;
  try
  {
    if (reliability_fusion::cloudToPoints(msg).size() != static_cast<std::uint64_t>(msg.width) * msg.height)
      std::abort();
  }
  catch (const std::invalid_argument&)
  {
  }
}

void scan(const uint8_t* data, std::size_t size)
{
  sensor_msgs::LaserScan msg;
  if (!deserializeChecked(data, size, reliability_fusion::checkSerializedLaserScan, msg))
    return;
  reliability_fusion::LaserScorerParameters p;
  const reliability_fusion::PlanarScan s = reliability_fusion::planarScanFromMessage(msg);
  if (!reliability_fusion::checkScan(s, p.max_beams).empty())
    return;
  reliability_fusion::LaserScorer scorer(p);
  const reliability_fusion::LaserScore r = scorer.process(s);
  if (r.detected && !(r.score > 0.0f && r.score < 1.0f))
    std::abort();
}

// The fusion node's handling: the modality by name, the stamp (0: now), the position when finite.
void score(const uint8_t* data, std::size_t size)
{
  reliability_fusion::ModalityScore msg;
  if (!deserializeChecked(data, size, reliability_fusion::checkSerializedModalityScore, msg))
    return;
  const std::vector<std::string> names = { "camera", "cloud", "laser" };
  reliability_fusion::FusionCore core(
      reliability_fusion::FusionParameters::defaults(reliability_fusion::FusionMode::Robot), names);
  std::vector<reliability_fusion::RosInputCounters> counters(names.size());
  const double now = 1000.0;
  for (std::size_t m = 0; m < names.size(); ++m)
  {
    if (msg.modality != names[m])
    {
      ++counters[m].rejected_name;
      continue;
    }
    const double stamp = msg.header.stamp.isZero() ? now : msg.header.stamp.toSec();
    reliability_fusion::ScoreInput in = reliability_fusion::toScoreInput(msg, stamp);
    in.has_position = msg.detected && msg.has_position;
    in.position = Eigen::Vector3d(msg.position.x, msg.position.y, msg.position.z);
    core.addScore(m, in, now);
  }
  const reliability_fusion::FusionResult r = core.step(now);
  const auto out = reliability_fusion::toMessage(r, core, "base_link", counters);
  if (!(out->score >= 0.0 && out->score <= 1.0) || out->level > 2)
    std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  if (size == 0)
    return 0;
  switch (data[0] % 3)
  {
    case 0: cloud(data + 1, size - 1); break;
    case 1: scan(data + 1, size - 1); break;
    default: score(data + 1, size - 1); break;
  }
  return 0;
}
