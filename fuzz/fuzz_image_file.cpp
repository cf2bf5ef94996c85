// Image files (score_video's reader, readImageFile): any bytes, written to a file, go through the
// header checks (size from a PNG, JPEG, BMP or PNM header against the limits, a truncated PNG) and,
// when they pass, Debian's OpenCV decoders. The result is a non-empty 8-bit BGR image within the
// limits, or a std::runtime_error naming the file; never a crash, a hang or an allocation beyond the
// limits. OpenCV is not instrumented: a crash in it is caught, its silent bad reads are not.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>


#include "fuzz_input.h"
#include "reliability_fusion/camera/image_files.h"

namespace
{
const reliability_fusion_fuzz::ScratchFile scratch("image", ".img");
const std::string& path = scratch.path();
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  scratch.write(data, size);
  try
  {
    const cv::Mat image = reliability_fusion::readImageFile(path);
    if (image.empty() || image.type() != CV_8UC3 || image.cols > reliability_fusion::kMaxImageSide ||
        image.rows > reliability_fusion::kMaxImageSide ||
        static_cast<std::uint64_t>(image.cols) * static_cast<std::uint64_t>(image.rows) >
            reliability_fusion::kMaxImagePixels)
      std::abort();  // an image the reader should have refused
  }
  catch (const std::runtime_error& e)
  {
    if (std::string(e.what()).find(path) == std::string::npos)
      std::abort();  // every refusal names the file
  }
  return 0;
}
