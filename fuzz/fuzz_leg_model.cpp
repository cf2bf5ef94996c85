// score_scans --model FILE: the leg model reader (readLegModel, a line-based "key: [numbers]"
// file) on any bytes, then the laser scorer with a model that passed on a scene with two legs: the
// model or a std::runtime_error naming the file and line; any valid model (weights up to 1e4) gives
// sane scores. Never a crash or undefined behaviour.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>


#include "fuzz_input.h"
#include "reliability_fusion/laser/laser_scorer.h"

namespace
{
const reliability_fusion_fuzz::ScratchFile scratch("leg_model", ".yaml");
const std::string& path = scratch.path();

// 361 beams over 180 degrees: a wall at 4 m and two leg-sized blobs at 2 m.
reliability_fusion::PlanarScan twoLegs(double stamp)
{
  reliability_fusion::PlanarScan s;
  s.stamp = stamp;
  s.angle_increment = static_cast<float>(M_PI / 360.0);
  s.angle_min = static_cast<float>(-M_PI / 2.0);
  s.angle_max = s.angle_min + 360.0f * s.angle_increment;
  s.range_min = 0.05f;
  s.range_max = 20.0f;
  s.ranges.assign(361, 4.0f);
  for (int i = 175; i < 179; ++i)
    s.ranges[static_cast<std::size_t>(i)] = 2.0f;
  for (int i = 183; i < 187; ++i)
    s.ranges[static_cast<std::size_t>(i)] = 2.0f;
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  scratch.write(data, size);
  reliability_fusion::LaserScorerParameters p;
  p.ego_motion = false;  // the model does not enter scan matching (fuzz_laser_scan covers it)
  try
  {
    p.model = reliability_fusion::readLegModel(path);
  }
  catch (const std::runtime_error&)
  {
    return 0;
  }
  reliability_fusion::LaserScorer scorer(p);
  for (int k = 0; k < 4; ++k)
  {
    const reliability_fusion::LaserScore r = scorer.process(twoLegs(100.0 + 0.1 * k));
    if (r.detected && !(r.score > 0.0f && r.score < 1.0f))
      std::abort();
    for (const float q : r.leg_probability)
      if (!(q >= 0.0f && q <= 1.0f))
        std::abort();
  }
  return 0;
}
