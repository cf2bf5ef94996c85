#include "reliability_fusion/camera/image_files.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "reliability_fusion/io/command_line.h"

namespace reliability_fusion
{

namespace
{
std::uint32_t bigEndian(const unsigned char* p, int bytes)
{
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v = (v << 8) | p[i];
  return v;
}

std::int32_t littleEndian32(const unsigned char* p)
{
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                                   (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24));
}

cv::Size clampedSize(std::uint64_t w, std::uint64_t h)
{
  // a declared size beyond int still has to be refused, not wrapped around
  const std::uint64_t cap = static_cast<std::uint64_t>(kMaxImageSide) + 1;
  return { static_cast<int>(std::min(w, cap)), static_cast<int>(std::min(h, cap)) };
}

/// JPEG: the frame header (SOF0-SOF15 except DHT, JPG and DAC) after the segments before it.
std::optional<cv::Size> jpegSize(std::ifstream& in)
{
  in.seekg(2);
  unsigned char m[9];
  for (int segments = 0; segments < 10000 && in.read(reinterpret_cast<char*>(m), 4); ++segments)
  {
    if (m[0] != 0xFF)
      return std::nullopt;
    const int marker = m[1];
    const std::uint32_t length = bigEndian(m + 2, 2);
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof)
    {
      if (!in.read(reinterpret_cast<char*>(m), 5))
        return std::nullopt;
      return clampedSize(bigEndian(m + 3, 2), bigEndian(m + 1, 2));
    }
    if (length < 2 || marker == 0xD9 || marker == 0xDA)
      return std::nullopt;  // end of image or scan data before a frame header
    in.seekg(static_cast<std::streamoff>(length - 2), std::ios::cur);
  }
  return std::nullopt;
}

/// PNM: "P1".."P6", then width and height as text (comments start with '#').
std::optional<cv::Size> pnmSize(std::ifstream& in)
{
  in.seekg(2);
  std::uint64_t v[2] = { 0, 0 };
  for (std::uint64_t& x : v)
  {
    int c = in.get();
    while (c != EOF && (std::isspace(c) || c == '#'))
    {
      if (c == '#')
        while (c != EOF && c != '\n')
          c = in.get();
      c = in.get();
    }
    if (c == EOF || !std::isdigit(c))
      return std::nullopt;
    for (int digits = 0; c != EOF && std::isdigit(c) && digits < 12; ++digits, c = in.get())
      x = x * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return clampedSize(v[0], v[1]);
}
}  // namespace

std::optional<cv::Size> imageHeaderSize(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char h[26] = {};
  if (!in.read(reinterpret_cast<char*>(h), 2))
    return std::nullopt;
  in.read(reinterpret_cast<char*>(h + 2), sizeof(h) - 2);
  const std::streamsize got = 2 + in.gcount();
  in.clear();
  if (got >= 24 && h[0] == 0x89 && h[1] == 'P' && h[2] == 'N' && h[3] == 'G' && std::string(h + 12, h + 16) == "IHDR")
    return clampedSize(bigEndian(h + 16, 4), bigEndian(h + 20, 4));
  if (h[0] == 0xFF && h[1] == 0xD8)
    return jpegSize(in);
  if (got >= 26 && h[0] == 'B' && h[1] == 'M')
  {
    const std::int64_t w = littleEndian32(h + 18), ht = littleEndian32(h + 22);
    return clampedSize(static_cast<std::uint64_t>(w < 0 ? -w : w), static_cast<std::uint64_t>(ht < 0 ? -ht : ht));
  }
  if (h[0] == 'P' && h[1] >= '1' && h[1] <= '6')
    return pnmSize(in);
  return std::nullopt;
}

bool isImageFile(const std::string& path)
{
  try
  {
    return cv::haveImageReader(path);
  }
  catch (const cv::Exception&)
  {
    return false;
  }
}

void checkFrameSize(const std::string& path, const cv::Size& s)
{
  if (s.width > kMaxImageSide || s.height > kMaxImageSide ||
      static_cast<std::uint64_t>(s.width) * static_cast<std::uint64_t>(s.height) > kMaxImagePixels)
  {
    throw std::runtime_error("'" + path + "': " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                             (s.width > kMaxImageSide || s.height > kMaxImageSide ? "+" : "") +
                             " px is beyond the limit (" + std::to_string(kMaxImagePixels / 1000000) +
                             " megapixels, " + std::to_string(kMaxImageSide) + " px a side)");
  }
}

namespace
{
/// A PNG ends with its IEND chunk (length 0, "IEND", CRC): without it the file was cut off.
bool truncatedPng(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char sig[4] = {};
  if (!in.read(reinterpret_cast<char*>(sig), 4) || sig[0] != 0x89 || sig[1] != 'P' || sig[2] != 'N' || sig[3] != 'G')
    return false;
  in.seekg(-12, std::ios::end);
  unsigned char tail[12] = {};
  return !in.read(reinterpret_cast<char*>(tail), 12) || std::string(tail + 4, tail + 8) != "IEND";
}
}  // namespace

cv::Mat readImageFile(const std::string& path)
{
  requireRegularFile(path);
  if (truncatedPng(path))
    throw std::runtime_error("'" + path + "': a truncated PNG (no IEND chunk at its end)");
  // Only the formats whose header is checked here reach OpenCV: other decoders fail hard on a
  // damaged file (Debian 11's OpenCV decodes DICOM through GDCM, which aborts the process).
  const auto size = imageHeaderSize(path);
  if (!size)
    throw std::runtime_error("'" + path + "': not a PNG, JPEG, BMP or PNM image with a readable header (the formats "
                             "score_video decodes)");
  checkFrameSize(path, *size);
  if (size->area() == 0)
    throw std::runtime_error("'" + path + "': the header declares an empty image (" + std::to_string(size->width) +
                             "x" + std::to_string(size->height) + ")");
  cv::Mat image;
  try
  {
    image = cv::imread(path, cv::IMREAD_COLOR);
  }
  catch (const cv::Exception& e)
  {
    throw std::runtime_error("'" + path + "': OpenCV cannot decode it: " + e.err);
  }
  if (image.empty())
    throw std::runtime_error("'" + path + "': not a readable image (truncated or corrupt)");
  checkFrameSize(path, image.size());
  return image;
}

}  // namespace reliability_fusion
