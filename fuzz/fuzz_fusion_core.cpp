// FusionCore under any sequence of scores, stamps, clocks and steps (what any ModalityScore
// publisher can send): no crash, no undefined behaviour, and every result stays sane — a fused
// score in [0, 1] (or 1 after a numerical reset), weights in [0, 1] summing to 1, a level in range.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "fuzz_input.h"
#include "reliability_fusion/fusion/fusion_core.h"

namespace
{
using reliability_fusion_fuzz::take;

double anyDouble(const uint8_t*& data, std::size_t& size)
{
  // half the time a raw double (NaN, inf, huge, subnormal), else a plausible value
  const uint8_t kind = take<uint8_t>(data, size);
  if (kind & 1)
    return take<double>(data, size);
  return (take<uint16_t>(data, size) / 65535.0) * 2.0 - 0.5;
}

void check(const reliability_fusion::FusionResult& r)
{
  if (!(r.fused >= -1e-9 && r.fused <= 1.0 + 1e-9) || !std::isfinite(r.variance) || static_cast<int>(r.level) > 2)
    std::abort();
  double sum = r.prior_weight;
  for (const auto& m : r.modalities)
  {
    if (!(m.weight >= 0.0 && m.weight <= 1.0))
      std::abort();
    sum += m.weight;
  }
  if (std::fabs(sum - 1.0) > 1e-6)
    std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  if (size < 2)
    return 0;
  const uint8_t setup = take<uint8_t>(data, size);
  reliability_fusion::FusionParameters p = reliability_fusion::FusionParameters::defaults(
      (setup & 1) ? reliability_fusion::FusionMode::Robot : reliability_fusion::FusionMode::Thesis);
  p.window = 2 + (setup >> 1) % 20;
  p.timeout = 0.1 + (setup >> 5);
  reliability_fusion::FusionCore core(p, { "camera", "cloud", "laser" });
  double clock = 100.0;
  while (size > 0)
  {
    const uint8_t op = take<uint8_t>(data, size);
    switch (op % 4)
    {
      case 0:  // the clock moves (forwards mostly, sometimes back)
        clock += (op & 0x80) ? -anyDouble(data, size) * 10.0 : std::fabs(anyDouble(data, size));
        if (!std::isfinite(clock) || std::fabs(clock) > 1e12)
          clock = 100.0;
        break;
      case 1:
      case 2:
      {
        reliability_fusion::ScoreInput in;
        in.stamp = (op & 0x40) ? anyDouble(data, size) * 1e3 : clock - std::fabs(anyDouble(data, size));
        in.detected = !(op & 0x20);
        in.score = anyDouble(data, size);
        in.has_position = op & 0x10;
        in.position = Eigen::Vector3d(anyDouble(data, size), anyDouble(data, size), anyDouble(data, size));
        core.addScore((op >> 2) % 4, in, clock);  // index 3 is unknown on purpose
        break;
      }
      default:
        check(core.step(clock));
        break;
    }
  }
  check(core.step(clock));
  return 0;
}
