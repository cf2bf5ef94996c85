// sensor_msgs/Image -> 8-bit BGR for the camera scorer (the nodelet's path; fuzzed by
// fuzz/fuzz_image_conversion.cpp). cv_bridge does the encodings; this checks the message first.
#pragma once

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/Image.h>

namespace reliability_fusion
{

/// The image as 8-bit BGR through cv_bridge: bgr8 shared (the Mat points into the message's data,
/// no copy), every other encoding cv_bridge turns into bgr8 (rgb8, bgra8, rgba8, mono8, mono16 of
/// either byte order (swapped here first: cv_bridge 1.16 loses the channel count of a swapped
/// image), bayer_*, yuv422, ...) converted. Throws std::invalid_argument with one line on an empty
/// image, an unknown encoding, data whose size is not height x step (step >= width x bytes per
/// pixel), or an encoding cv_bridge cannot turn into bgr8 (e.g. 32FC1).
cv_bridge::CvImageConstPtr imageToBgr(const sensor_msgs::ImageConstPtr& msg);

}  // namespace reliability_fusion
