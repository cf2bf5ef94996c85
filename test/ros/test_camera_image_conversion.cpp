// imageToBgr (the camera wrapper's cv_bridge conversion): bgr8 shared without a copy, the other
// encodings converted, bad images refused with one line. No master needed.
#include <gtest/gtest.h>

#include <string>

#include "reliability_fusion/ros/camera_scorer_ros.h"

using reliability_fusion::imageToBgr;

namespace
{
sensor_msgs::ImagePtr image(const std::string& encoding, int width, int height, std::size_t step,
                            std::vector<std::uint8_t> data, bool big_endian = false)
{
  sensor_msgs::ImagePtr m(new sensor_msgs::Image);
  m->encoding = encoding;
  m->width = static_cast<std::uint32_t>(width);
  m->height = static_cast<std::uint32_t>(height);
  m->step = static_cast<std::uint32_t>(step);
  m->is_bigendian = big_endian;
  m->data = std::move(data);
  return m;
}

std::string message(const sensor_msgs::ImagePtr& m)
{
  try
  {
    imageToBgr(m);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST(CameraImageConversion, Bgr8IsSharedAndEveryOtherEncodingIsConverted)
{
  // a 4x2 image: pixel (0, 0) is pure red
  const int w = 4, h = 2;
  std::vector<std::uint8_t> rgb(w * h * 3, 0), bgr(w * h * 3, 0), rgba(w * h * 4, 255), bgra(w * h * 4, 255),
      mono(w * h, 77), mono16(w * h * 2, 0);
  rgb[0] = 255;
  bgr[2] = 255;
  rgba[0] = 255;
  rgba[1] = rgba[2] = 0;
  bgra[2] = 255;
  bgra[0] = bgra[1] = 0;
  mono16[0] = 0x00;
  mono16[1] = 0x80;  // little-endian 0x8000 -> 128
  const auto shared = image("bgr8", w, h, w * 3, bgr);
  const auto b = imageToBgr(shared);
  EXPECT_EQ(b->image.data, shared->data.data()) << "bgr8 is scored in place";
  EXPECT_EQ(b->image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  const auto r = imageToBgr(image("rgb8", w, h, w * 3, rgb));
  EXPECT_EQ(r->image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(imageToBgr(image("rgba8", w, h, w * 4, rgba))->image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(imageToBgr(image("bgra8", w, h, w * 4, bgra))->image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  const auto m8 = imageToBgr(image("mono8", w, h, w, mono));
  EXPECT_EQ(m8->image.type(), CV_8UC3);
  EXPECT_EQ(m8->image.at<cv::Vec3b>(1, 3), cv::Vec3b(77, 77, 77));
  EXPECT_EQ(imageToBgr(image("mono16", w, h, w * 2, mono16))->image.at<cv::Vec3b>(0, 0), cv::Vec3b(128, 128, 128));
  // the same bytes read big-endian: 0x0080 -> 0
  EXPECT_EQ(imageToBgr(image("mono16", w, h, w * 2, mono16, true))->image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  // yuv422 (UYVY): a grey pair (video range: Y 100 -> 98)
  const auto yuv = imageToBgr(image("yuv422", 2, 1, 4, { 128, 100, 128, 100 }));
  EXPECT_EQ(yuv->image.at<cv::Vec3b>(0, 1), cv::Vec3b(98, 98, 98));
  // big-endian 16-bit colour too: red 0xff00 = 65280 -> 254 (read little-endian it would be 1)
  EXPECT_EQ(imageToBgr(image("rgb16", 1, 1, 6, { 0xff, 0x00, 0x00, 0x00, 0x00, 0x00 }, true))->image.at<cv::Vec3b>(0, 0),
            cv::Vec3b(0, 0, 254));
  // bayer: converted too (a uniform mosaic gives a uniform colour image)
  EXPECT_EQ(imageToBgr(image("bayer_rggb8", 4, 4, 4, std::vector<std::uint8_t>(16, 50)))->image.at<cv::Vec3b>(2, 2),
            cv::Vec3b(50, 50, 50));
  // a padded step is fine
  const auto padded = image("bgr8", w, h, w * 3 + 4, std::vector<std::uint8_t>(h * (w * 3 + 4), 0));
  EXPECT_EQ(imageToBgr(padded)->image.size(), cv::Size(w, h));
}

TEST(CameraImageConversion, BadImagesAreRefusedWithOneLine)
{
  const std::vector<std::uint8_t> data(4 * 2 * 3, 0);
  EXPECT_EQ(message(image("weird", 4, 2, 12, data)).rfind("unsupported encoding 'weird'", 0), 0u);
  EXPECT_EQ(message(image("32FC1", 2, 3, 8, data)).rfind("unsupported encoding '32FC1': cv_bridge cannot", 0), 0u)
      << "cv_bridge does not turn a float image into colour";
  // an OpenCV error inside cv_bridge (a 2-channel "16UC2" has no colour conversion) is one line too
  const std::string two = message(image("16UC2", 1, 1, 4, { 0, 0, 0, 0 }));
  EXPECT_EQ(two.rfind("unsupported encoding '16UC2'", 0), 0u) << two;
  EXPECT_EQ(two.find('\n'), std::string::npos);
  EXPECT_NE(message(image("bgr8", 0, 0, 0, {})).find("empty image"), std::string::npos);
  EXPECT_NE(message(image("bgr8", 4, 2, 12, std::vector<std::uint8_t>(23))).find("malformed image"), std::string::npos);
  EXPECT_NE(message(image("bgr8", 4, 2, 8, std::vector<std::uint8_t>(16))).find("expected step >= 12"),
            std::string::npos);
  EXPECT_NE(message(image("mono8", 4, 2, 4, data)).find("malformed image: 24 bytes"), std::string::npos);
  EXPECT_EQ(message(image("bgr8", 4, 2, 12, data)), "accepted");
}
