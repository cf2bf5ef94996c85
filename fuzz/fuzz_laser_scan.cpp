// LaserScan -> the laser core (the nodelet's path: planarScanFromMessage, checkScan, then
// LaserScorer::process on the scans that pass) on a sequence of scans built from the fuzz bytes:
// any angles, increments, limits, lengths, NaN/inf/huge ranges and stamps. A malformed scan is
// refused with a message; a well-formed one is scored: never a crash, a hang or undefined
// behaviour, and every result is sane (a score in (0, 1) and a finite position when detected).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "fuzz_input.h"
#include "reliability_fusion/ros/laser_scorer_ros.h"

namespace
{
using reliability_fusion_fuzz::take;

// A raw float (NaN, inf, huge, subnormal) when `raw`, else `plausible`.
float anyFloat(bool raw, float plausible, const uint8_t*& data, std::size_t& size)
{
  return raw ? take<float>(data, size) : plausible;
}

float range(const uint8_t*& data, std::size_t& size)
{
  const uint8_t code = take<uint8_t>(data, size);
  if (code < 200)
    return 0.05f + 0.05f * code;  // 5 cm .. 10 m
  switch (code)
  {
    case 200: return std::numeric_limits<float>::quiet_NaN();
    case 201: return std::numeric_limits<float>::infinity();
    case 202: return -std::numeric_limits<float>::infinity();
    case 203: return take<float>(data, size);
    default: return 0.3f + 0.001f * take<uint8_t>(data, size);  // a leg-sized wiggle
  }
}

sensor_msgs::LaserScan scanFrom(const uint8_t*& data, std::size_t& size, double& stamp)
{
  sensor_msgs::LaserScan m;
  const uint8_t mode = take<uint8_t>(data, size);
  const std::size_t n = (mode & 0x80) ? take<uint16_t>(data, size) % 1500 : 1 + take<uint8_t>(data, size) * 2;
  m.angle_increment = anyFloat(mode & 1, 2.0f * static_cast<float>(M_PI) / 720.0f, data, size);
  m.angle_min = anyFloat(mode & 2, -0.5f * m.angle_increment * static_cast<float>(n), data, size);
  m.angle_max = (mode & 4) ? take<float>(data, size) : m.angle_min + static_cast<float>(n - 1) * m.angle_increment;
  m.range_min = anyFloat(mode & 8, 0.05f, data, size);
  m.range_max = anyFloat(mode & 8, 20.0f, data, size);
  stamp += (mode & 0x10) ? static_cast<double>(take<int16_t>(data, size)) : 0.1;
  if (stamp < 0.0 || stamp > 4e9)
    stamp = 1000.0;
  m.header.stamp = ros::Time(stamp);
  m.ranges.resize(n);
  for (auto& r : m.ranges)
    r = range(data, size);
  if (mode & 0x20)
    m.intensities.assign((mode & 0x40) ? n : take<uint8_t>(data, size), 100.0f);
  return m;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  reliability_fusion::LaserScorerParameters p;
  const uint8_t setup = take<uint8_t>(data, size);
  p.ego_motion = setup & 1;
  p.pairing.method = (setup & 2) ? "grid" : "all_pairs";
  reliability_fusion::LaserScorer scorer(p);
  double stamp = 1000.0;
  for (int k = 0; k < 5 && size > 0; ++k)
  {
    const sensor_msgs::LaserScan msg = scanFrom(data, size, stamp);
    const reliability_fusion::PlanarScan scan = reliability_fusion::planarScanFromMessage(msg);
    if (!reliability_fusion::checkScan(scan, p.max_beams).empty())
      continue;  // the nodelet counts it as malformed
    reliability_fusion::LaserScore r;
    try
    {
      r = scorer.process(scan);
    }
    catch (const std::invalid_argument&)
    {
      std::abort();  // checkScan passed: process must not refuse it
    }
    if (r.detected && (!(r.score > 0.0f && r.score < 1.0f) || !r.position.allFinite()))
      std::abort();
  }
  return 0;
}
