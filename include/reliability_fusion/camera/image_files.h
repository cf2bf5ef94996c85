// Image and video files for the offline camera tool (score_video, issue 13): every file is checked
// before OpenCV decodes it (a regular file; an image's size from its header, within the limits
// below), and every failure is a std::runtime_error naming the file and what is wrong.
// ROS-free: standard library and OpenCV.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace reliability_fusion
{

/// The largest image score_video decodes: 100 megapixels (300 MB as BGR), 65535 px a side (below
/// OpenCV's own limits, 2^30 pixels and 2^20 px a side, which make cv::imread throw).
constexpr std::uint64_t kMaxImagePixels = 100000000;
constexpr int kMaxImageSide = 65535;

/// The width and height a PNG, JPEG, BMP or PNM (PBM/PGM/PPM) file's header declares; empty for
/// other formats or a header too short to tell. Reads the header only.
std::optional<cv::Size> imageHeaderSize(const std::string& path);

/// True when OpenCV has a decoder for the file's signature (an image, not a video).
bool isImageFile(const std::string& path);

/// Decodes a PNG, JPEG, BMP or PNM file into 8-bit BGR. Throws std::runtime_error "'PATH': ..."
/// when the file is missing, not a regular file, not one of those formats with a readable header
/// (other OpenCV decoders are never reached: some abort on a damaged file), declares a size beyond
/// the limits above (before decoding), or does not decode (truncated, corrupt).
cv::Mat readImageFile(const std::string& path);

/// Throws std::runtime_error "'PATH': ..." when `frame` is beyond the limits above.
void checkFrameSize(const std::string& path, const cv::Size& frame);

}  // namespace reliability_fusion
