// score_video on bad inputs (issue 13): every one ends with exit 2 and one line naming the file;
// image headers are read before decoding; good images and a video still work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <opencv2/imgcodecs.hpp>

#include "reliability_fusion/camera/image_files.h"
#include "reliability_fusion/camera/score_video.h"

using namespace reliability_fusion;

namespace
{
std::string temporaryFolder()
{
  char pattern[] = "/tmp/test_score_video_XXXXXX";
  const char* d = ::mkdtemp(pattern);
  return d ? d : "/tmp";
}

struct Outcome
{
  int status = 0;
  std::string out, err;
};

Outcome run(const std::vector<std::string>& args)
{
  std::ostringstream out, err;
  Outcome r;
  r.status = scoreVideoMain(args, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

void write(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string bigEndian32(std::uint32_t v)
{
  return { static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v) };
}

/// A PNG signature and IHDR declaring width x height (no image data).
std::string pngHeader(std::uint32_t width, std::uint32_t height)
{
  return std::string("\x89PNG\r\n\x1a\n", 8) + bigEndian32(13) + "IHDR" + bigEndian32(width) + bigEndian32(height) +
         std::string("\x08\x02\x00\x00\x00", 5) + bigEndian32(0);
}

std::size_t lines(const std::string& s)
{
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

const std::string dir = temporaryFolder();
}  // namespace

TEST(ScoreVideo, EveryBadInputEndsWithExitTwoAndOneLineNamingTheFile)
{
  cv::imwrite(dir + "/wide.png", cv::Mat(1, 20000, CV_8UC3, cv::Scalar::all(90)));
  cv::imwrite(dir + "/good.png", cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(90)));
  std::ifstream good(dir + "/good.png", std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(good)), std::istreambuf_iterator<char>());
  write(dir + "/truncated.png", png.substr(0, png.size() / 2));
  write(dir + "/huge.png", pngHeader(200000, 200000) + png.substr(33));
  write(dir + "/too_many_pixels.png", pngHeader(40000, 30000) + png.substr(33));
  write(dir + "/empty.avi", "");
  write(dir + "/text.avi", "not a video\n");
  ::mkdir((dir + "/folder").c_str(), 0700);
  ASSERT_TRUE(cv::imwrite(dir + "/photo.tiff", cv::Mat(20, 30, CV_8UC3, cv::Scalar::all(90))));
  // a PNM signature with a garbled header, and a DICOM tag at byte 128 (Debian 11's OpenCV handed
  // such a file to GDCM, which aborted the process)
  write(dir + "/garbled.pgm", std::string("P5#?") + std::string(124, '\x16') + "DICM(\xff");
  const std::vector<std::pair<std::string, std::string>> cases{
    { "photo.tiff", "not a PNG, JPEG, BMP or PNM image with a readable header" },
    { "garbled.pgm", "not a PNG, JPEG, BMP or PNM image with a readable header" },
    { "wide.png", "degenerate frame 20000x1: 1920x0 px after the max_width downscale" },
    { "truncated.png", "a truncated PNG" },
    { "huge.png", "beyond the limit" },
    { "too_many_pixels.png", "40000x30000 px is beyond the limit (100 megapixels" },
    { "empty.avi", "neither an image nor a video OpenCV can read" },
    { "text.avi", "neither an image nor a video OpenCV can read" },
    { "folder", "is a directory, not a file" },
    { "missing.png", "no such file" },
  };
  for (const auto& [name, what] : cases)
  {
    const std::string path = dir + "/" + name;
    const Outcome r = run({ "--detectors", "hog", path });
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_EQ(lines(r.err), 1u) << name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("score_video: '" + path + "'", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  }
  // a bad image among good ones stops at it, named
  const Outcome mixed = run({ "--detectors", "hog", dir + "/good.png", dir + "/truncated.png" });
  EXPECT_EQ(mixed.status, 2);
  EXPECT_NE(mixed.err.find(dir + "/truncated.png"), std::string::npos);
  // several inputs must all be images
  const Outcome video_among = run({ "--detectors", "hog", dir + "/good.png", dir + "/text.avi" });
  EXPECT_EQ(video_among.status, 2);
  EXPECT_NE(video_among.err.find("several inputs must all be images"), std::string::npos);
}

TEST(ScoreVideo, BadOptionsEndWithExitTwo)
{
  for (const auto& args : std::vector<std::vector<std::string>>{
           { "--bogus", "x.png" }, { "--frames", "-3", "x.png" }, { "--max-width", "wide", "x.png" },
           { "--detectors", "sift", "x.png" }, {}, { "--detections" } })
  {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 2) << (args.empty() ? "" : args[0]);
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("score_video: ", 0), 0u) << r.err;
  }
  EXPECT_EQ(run({ "--help" }).status, 0);
  cv::imwrite(dir + "/good.png", cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(90)));
  ::mkdir((dir + "/folder").c_str(), 0700);
  const Outcome unwritable = run({ "--detectors", "hog", "--detections", dir + "/folder", dir + "/good.png" });
  EXPECT_EQ(unwritable.status, 2);
  EXPECT_NE(unwritable.err.find("'" + dir + "/folder': cannot be written"), std::string::npos) << unwritable.err;
}

TEST(ScoreVideo, GoodImagesAndAVideoAreScored)
{
  cv::imwrite(dir + "/a.png", cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(90)));
  cv::imwrite(dir + "/b.jpg", cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(60)));
  const Outcome images = run({ "--detectors", "hog", dir + "/a.png", dir + "/b.jpg" });
  EXPECT_EQ(images.status, 0) << images.err;
  EXPECT_EQ(images.out, "frame,detected,score,x,y,width,height\n0,0,0,,,,\n1,0,0,,,,\n");
  EXPECT_TRUE(images.err.empty());
  const Outcome video = run({ "--frames", "3", "/usr/share/doc/opencv-doc/examples/data/vtest.avi" });
  EXPECT_EQ(video.status, 0) << video.err;
  EXPECT_EQ(lines(video.out), 4u);
  EXPECT_NE(video.out.find("\n0,1,"), std::string::npos) << "the default (ssd) finds a walker in frame 0";
}

TEST(ImageFiles, HeadersGiveTheSizeBeforeDecoding)
{
  const cv::Mat m(23, 37, CV_8UC3, cv::Scalar::all(1)), gray(23, 37, CV_8UC1, cv::Scalar::all(1));
  for (const char* ext : { "png", "jpg", "bmp", "ppm", "pgm" })
  {
    const std::string path = dir + "/size." + ext;
    ASSERT_TRUE(cv::imwrite(path, std::string(ext) == "pgm" ? gray : m)) << ext;
    const auto s = imageHeaderSize(path);
    ASSERT_TRUE(s) << ext;
    EXPECT_EQ(*s, cv::Size(37, 23)) << ext;
    EXPECT_TRUE(isImageFile(path)) << ext;
  }
  write(dir + "/claims.png", pngHeader(70000, 5));
  EXPECT_EQ(*imageHeaderSize(dir + "/claims.png"), cv::Size(kMaxImageSide + 1, 5)) << "capped, never wrapped";
  write(dir + "/commented.pgm", "P5\n# a comment\n640 480\n255\n");
  EXPECT_EQ(*imageHeaderSize(dir + "/commented.pgm"), cv::Size(640, 480));
  write(dir + "/short.png", "\x89PN");
  EXPECT_FALSE(imageHeaderSize(dir + "/short.png"));
  EXPECT_FALSE(imageHeaderSize(dir + "/none"));
  write(dir + "/text.avi", "not a video\n");
  EXPECT_FALSE(isImageFile(dir + "/text.avi"));
  EXPECT_THROW(checkFrameSize("f", cv::Size(10001, 10000)), std::runtime_error);
  EXPECT_NO_THROW(checkFrameSize("f", cv::Size(10000, 10000)));
}
