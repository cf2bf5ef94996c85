// The replay CSV parser and the fusion behind it, both modes: any bytes either give output or a
// std::runtime_error with a line number; never a crash, a hang or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "reliability_fusion/io/replay.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  if (size == 0)
    return 0;
  // the first byte picks the mode and a window; the rest is the file
  const bool robot = data[0] & 1;
  reliability_fusion::FusionParameters p = reliability_fusion::FusionParameters::defaults(
      robot ? reliability_fusion::FusionMode::Robot : reliability_fusion::FusionMode::Thesis);
  p.window = 2 + (data[0] >> 1) % 16;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  std::ostringstream out;
  try
  {
    reliability_fusion::runReplay(in, out, p);
  }
  catch (const std::runtime_error&)
  {
    // malformed input: the documented outcome
  }
  return 0;
}
