#include "reliability_fusion/ros/image_conversion.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <sensor_msgs/image_encodings.h>

namespace reliability_fusion
{

namespace
{
/// The image in the host's byte order (cv_bridge 1.16 drops the channel count of a swapped image).
sensor_msgs::ImageConstPtr swappedBytes(const sensor_msgs::Image& msg, std::size_t depth)
{
  sensor_msgs::ImagePtr out(new sensor_msgs::Image(msg));
  out->is_bigendian = !msg.is_bigendian;
  const std::size_t row = out->data.size() / out->height, used = row - row % depth;
  for (std::size_t r = 0; r < out->height; ++r)
    for (std::size_t c = 0; c < used; c += depth)
      std::reverse(out->data.begin() + static_cast<long>(r * row + c),
                   out->data.begin() + static_cast<long>(r * row + c + depth));
  return out;
}
}  // namespace

cv_bridge::CvImageConstPtr imageToBgr(const sensor_msgs::ImageConstPtr& msg)
{
  namespace enc = sensor_msgs::image_encodings;
  std::size_t pixel_bytes = 0;
  try
  {
    pixel_bytes = static_cast<std::size_t>(enc::numChannels(msg->encoding) * enc::bitDepth(msg->encoding) / 8);
  }
  catch (const std::runtime_error&)
  {
    throw std::invalid_argument("unsupported encoding '" + msg->encoding +
                                "' (cv_bridge converts bgr8, rgb8, bgra8, rgba8, mono8, mono16, bayer_*, yuv422)");
  }
  if (msg->width == 0 || msg->height == 0)
    throw std::invalid_argument("empty image (" + std::to_string(msg->width) + "x" + std::to_string(msg->height) + ")");
  const std::size_t row = static_cast<std::size_t>(msg->width) * pixel_bytes;
  if (msg->step < row || msg->data.size() != static_cast<std::size_t>(msg->step) * msg->height)
  {
    throw std::invalid_argument("malformed image: " + std::to_string(msg->data.size()) + " bytes of data for " +
                                std::to_string(msg->width) + "x" + std::to_string(msg->height) + " " + msg->encoding +
                                " with step " + std::to_string(msg->step) + " (expected step >= " + std::to_string(row) +
                                " and height x step = " +
                                std::to_string(static_cast<std::size_t>(msg->step) * msg->height) + ")");
  }
  try
  {
    const std::size_t depth = static_cast<std::size_t>(enc::bitDepth(msg->encoding) / 8);
    const std::uint16_t probe = 1;
    const bool host_big_endian = *reinterpret_cast<const std::uint8_t*>(&probe) == 0;
    if (depth > 1 && (msg->is_bigendian != 0) != host_big_endian)
      return cv_bridge::toCvShare(swappedBytes(*msg, depth), enc::BGR8);
    return cv_bridge::toCvShare(msg, enc::BGR8);  // bgr8: a header on the message's data
  }
  catch (const std::exception& e)  // cv_bridge::Exception, or cv::Exception from its cvtColor
  {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw std::invalid_argument("unsupported encoding '" + msg->encoding + "': cv_bridge cannot turn it into bgr8 (" +
                                what + ")");
  }
}

}  // namespace reliability_fusion
