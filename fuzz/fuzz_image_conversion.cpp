// sensor_msgs/Image -> BGR (imageToBgr, the camera nodelet's path) on a message built from the fuzz
// bytes: any encoding name (the known ones, unknown ones, 16-bit and float), width, height, step,
// byte order and data length. The result is a 3-channel 8-bit image of the message's size, or a
// std::invalid_argument; never a crash, an out-of-bounds read or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "fuzz_input.h"
#include "reliability_fusion/ros/image_conversion.h"

namespace
{
using reliability_fusion_fuzz::take;

const char* const kEncodings[] = { "bgr8",   "rgb8",   "bgra8",       "rgba8",       "mono8",       "mono16",
                                   "bgr16",  "rgb16",  "32FC1",       "16UC1",       "8UC3",        "8UC1",
                                   "bayer_rggb8", "bayer_bggr16", "yuv422", "64FC4", "jpeg", "" };
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  sensor_msgs::ImagePtr m(new sensor_msgs::Image);
  const uint8_t mode = take<uint8_t>(data, size), which = take<uint8_t>(data, size);
  const std::size_t known = sizeof(kEncodings) / sizeof(kEncodings[0]);
  if (mode & 0x80)
  {
    const std::size_t n = which % 12;  // an encoding name from the bytes
    for (std::size_t i = 0; i < n && size > 0; ++i)
      m->encoding += static_cast<char>(take<uint8_t>(data, size));
  }
  else
  {
    m->encoding = kEncodings[which % known];
  }
  // small sizes mostly; sometimes any 32 bits (step and height x step near 2^32)
  m->width = (mode & 0x40) ? take<uint32_t>(data, size) : take<uint8_t>(data, size) % 64;
  m->height = (mode & 0x20) ? take<uint32_t>(data, size) : take<uint8_t>(data, size) % 64;
  const uint8_t pad = take<uint8_t>(data, size);
  m->step = (mode & 0x10) ? take<uint32_t>(data, size) : static_cast<uint32_t>(m->width * 3u + (pad % 8));
  m->is_bigendian = mode & 0x08;
  // the data: what is left, or exactly height x step (capped) so that the conversion runs
  std::size_t bytes = size;
  if ((mode & 0x04) && static_cast<std::uint64_t>(m->height) * m->step <= (1u << 20))
    bytes = static_cast<std::size_t>(m->height) * m->step;
  m->data.resize(bytes);
  for (std::size_t i = 0; i < bytes; ++i)
    m->data[i] = i < size ? data[i] : static_cast<uint8_t>(i);
  try
  {
    const cv_bridge::CvImageConstPtr bgr = reliability_fusion::imageToBgr(m);
    if (!bgr || bgr->image.type() != CV_8UC3 || bgr->image.cols != static_cast<int>(m->width) ||
        bgr->image.rows != static_cast<int>(m->height))
      std::abort();  // a result that is not the BGR image of the message
    volatile uint8_t sink = bgr->image.data[bgr->image.step * (bgr->image.rows - 1) + bgr->image.cols * 3 - 1];
    (void)sink;  // the last pixel is readable
  }
  catch (const std::invalid_argument&)
  {
    // refused with its one-line reason (the nodelet counts it)
  }
  return 0;
}
