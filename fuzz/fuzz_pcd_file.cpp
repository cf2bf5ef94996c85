// PCD files: any bytes go through checkPcdHeader (in memory) and through readPcdFile (the header
// check, PCL's PCDReader on a file that passed it, its result checked against the header): points
// or a std::runtime_error naming what is wrong; never a crash, a hang, undefined behaviour or an
// allocation beyond the documented limits. PCL is Debian's build (not instrumented): a crash in it
// is caught, its own out-of-bounds reads that do not crash are not.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>


#include "fuzz_input.h"
#include "reliability_fusion/cloud/cloud_files.h"

namespace
{
const reliability_fusion_fuzz::ScratchFile scratch("pcd", ".pcd");
const std::string& path = scratch.path();
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::istringstream in(bytes);
  bool header_ok = false;
  reliability_fusion::PcdHeader h;
  try
  {
    h = reliability_fusion::checkPcdHeader(in, size);
    header_ok = true;
    if (h.points > reliability_fusion::kMaxCloudPoints || h.points * h.point_step > reliability_fusion::kMaxCloudBytes ||
        h.data_offset > size)
      std::abort();
  }
  catch (const std::runtime_error&)
  {
  }
  scratch.write(data, size);
  try
  {
    const auto points = reliability_fusion::readPcdFile(path);
    if (!header_ok || points.size() != h.points)
      std::abort();  // the file reader and the header check disagree
  }
  catch (const std::runtime_error&)
  {
  }
  return 0;
}
