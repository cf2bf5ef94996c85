// PersonDetector members, their calibration and the NMS merge; real vtest.avi frames
// (Debian's opencv-doc) and a tiny Darknet network written by the test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unistd.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "reliability_fusion/camera/person_detector.h"
#include "tiny_darknet.h"

using namespace reliability_fusion;

namespace
{
const char* kVideo = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";

cv::Mat vtestFrame(int index)
{
  cv::VideoCapture v(kVideo);
  cv::Mat f;
  for (int i = 0; i <= index; ++i)
    v.read(f);
  return f;
}
}  // namespace

TEST(PersonDetector, LogisticIsMonotoneAndCentredOnTheOffset)
{
  EXPECT_DOUBLE_EQ(logisticScore(0.5, 3.0, 0.5), 0.5);
  EXPECT_NEAR(logisticScore(1.5, 3.0, 0.5), 1.0 / (1.0 + std::exp(-3.0)), 1e-15);
  double previous = 0.0;
  for (double m = -3.0; m <= 5.0; m += 0.25)
  {
    const double s = logisticScore(m, 3.0, 0.5);
    EXPECT_GT(s, previous);
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
    previous = s;
  }
}

TEST(PersonDetector, CalibratedScoresNeverReachZeroOrOne)
{
  EXPECT_DOUBLE_EQ(calibratedScore(0.5, 3.0, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(calibratedScore(1.0, 2.0, 0.0), logisticScore(1.0, 2.0, 0.0));
  // a saturated logistic (exactly 1.0 or 0.0 in double) stays inside the limits
  EXPECT_EQ(logisticScore(100.0, 3.0, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(calibratedScore(100.0, 3.0, 0.5), kMaxDetectionScore);
  EXPECT_DOUBLE_EQ(calibratedScore(-100.0, 3.0, 0.5), kMinDetectionScore);
  EXPECT_GT(kMinDetectionScore, 0.0);
  EXPECT_LT(kMaxDetectionScore, 1.0);
}

TEST(PersonDetector, IouByHand)
{
  EXPECT_DOUBLE_EQ(iou(cv::Rect2d(0, 0, 10, 10), cv::Rect2d(5, 0, 10, 10)), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(iou(cv::Rect2d(0, 0, 10, 10), cv::Rect2d(20, 20, 5, 5)), 0.0);
  EXPECT_DOUBLE_EQ(iou(cv::Rect2d(0, 0, 0, 0), cv::Rect2d(0, 0, 0, 0)), 0.0);
}

TEST(PersonDetector, NmsKeepsTheBestOfOverlappingBoxes)
{
  std::vector<Detection> d{ { cv::Rect2d(0, 0, 10, 20), 0.6, 0, "a" },
                            { cv::Rect2d(1, 1, 10, 20), 0.9, 0, "b" },
                            { cv::Rect2d(50, 0, 10, 20), 0.8, 0, "c" },
                            { cv::Rect2d(52, 2, 4, 8), 0.3, 0, "a" } };  // lies inside the third
  const auto kept = nonMaximumSuppression(d, 0.4);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].source, "b");
  EXPECT_EQ(kept[1].source, "c");
}

TEST(PersonDetector, HogFindsPeopleInARealFrame)
{
  const cv::Mat frame = vtestFrame(100);
  ASSERT_FALSE(frame.empty()) << kVideo << " missing: scripts/install-deps installs opencv-doc";
  const HogParameters hp;
  HogDetector hog(hp);
  const auto d = hog.detect(frame, cv::Rect());
  ASSERT_GE(d.size(), 1u);
  for (const auto& x : d)
  {
    EXPECT_GE(x.score, kMinDetectionScore);
    EXPECT_LE(x.score, kMaxDetectionScore);
    EXPECT_DOUBLE_EQ(x.score, calibratedScore(x.raw, hp.gain, hp.offset));
    EXPECT_GT(x.box.height, x.box.width);  // people are upright
  }
  // the same person found in a region around it, in full-image coordinates
  const Detection best = *std::max_element(d.begin(), d.end(), [](auto& a, auto& b) { return a.score < b.score; });
  const cv::Rect roi(cvRound(best.box.x - best.box.width), cvRound(best.box.y - best.box.height / 2),
                     cvRound(best.box.width * 3), cvRound(best.box.height * 2));
  const auto r = hog.detect(frame, roi);
  double best_iou = 0.0;
  for (const auto& x : r)
    best_iou = std::max(best_iou, iou(x.box, best.box));
  EXPECT_GT(best_iou, 0.5);
}

TEST(PersonDetector, NoPersonInBlankOrNoiseImages)
{
  cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat noise(480, 640, CV_8UC3);
  cv::RNG rng(1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  HogDetector hog{ HogParameters() };
  HogParameters dp;
  dp.daimler = true;
  dp.gain = 2.04;
  dp.offset = 2.49;
  HogDetector daimler(dp);
  CascadeDetector upper{ CascadeParameters() };
  for (const cv::Mat* img : { &blank, &noise })
  {
    for (PersonDetector* det : std::initializer_list<PersonDetector*>{ &hog, &daimler, &upper })
    {
      for (const auto& x : det->detect(*img, cv::Rect()))
        EXPECT_LT(x.score, 0.2) << det->name();
    }
  }
}

TEST(PersonDetector, CascadeBoxIsExtendedToABody)
{
  CascadeParameters p;
  CascadeDetector upper(p);
  EXPECT_EQ(upper.name(), "upperbody");
  EXPECT_TRUE(upper.forClosePeople());
  EXPECT_EQ(upper.minimumSize(), cv::Size(80, 80));  // 40 px at detect_scale 0.5
  p.file = "/nonexistent/cascade.xml";
  try
  {
    CascadeDetector bad(p);
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("cascade_file"), std::string::npos);
  }
}

// A network written by the test: loading, preprocessing (scale, swapRB) and output parsing.
TEST(PersonDetector, DnnLoadsAndParsesATinyDarknetNetwork)
{
  const std::string dir = ::testing::TempDir();
  const std::string cfg = dir + "tiny_" + std::to_string(::getpid()) + ".cfg";
  const std::string weights = dir + "tiny_" + std::to_string(::getpid()) + ".weights";
  tiny_darknet::write(cfg, weights, 0.0f, 4.0f, 2.0f);
  DnnParameters p;
  p.model = weights;
  p.config = cfg;
  p.input_width = 32;
  p.input_height = 32;
  p.confidence_floor = 0.0;
  DnnDetector dnn(p);
  auto sigmoid = [](double x) { return 1.0 / (1.0 + std::exp(-x)); };
  // red = 0: objectness sigmoid(0); red = 255 (scale 1/255 -> 1): sigmoid(4). Class sigmoid(2).
  for (int red : { 0, 255 })
  {
    const cv::Mat img(64, 128, CV_8UC3, cv::Scalar(0, 0, red));  // BGR: red is the last channel
    const auto d = dnn.detect(img, cv::Rect());
    const double expected = sigmoid(red ? 4.0 : 0.0) * sigmoid(2.0);
    ASSERT_EQ(d.size(), 16u) << "4x4 grid, boxes that do not overlap by more than the NMS threshold";
    for (const auto& x : d)
    {
      EXPECT_NEAR(x.score, expected, 1e-4);
      // anchor 8x16 of a 32x32 input = 0.25 x 0.5 of the image
      EXPECT_NEAR(x.box.width, 0.25 * 128, 1e-3);
      EXPECT_NEAR(x.box.height, 0.5 * 64, 1e-3);
    }
    // cell (0, 0): centre at (0.5 / 4) of the image
    double min_x = 1e9;
    for (const auto& x : d)
      min_x = std::min(min_x, x.box.x + x.box.width / 2);
    EXPECT_NEAR(min_x, 128 * 0.125, 1e-3);
  }
  // the floor drops rows below it; a region maps boxes into full-image coordinates
  p.confidence_floor = 0.5;
  DnnDetector floored(p);
  EXPECT_EQ(floored.detect(cv::Mat(64, 128, CV_8UC3, cv::Scalar(0, 0, 0)), cv::Rect()).size(), 0u);
  const auto in_roi = floored.detect(cv::Mat(64, 128, CV_8UC3, cv::Scalar(0, 0, 255)), cv::Rect(64, 32, 64, 32));
  ASSERT_EQ(in_roi.size(), 16u);
  for (const auto& x : in_roi)
  {
    EXPECT_GE(x.box.x + x.box.width / 2, 64.0);
    EXPECT_GE(x.box.y + x.box.height / 2, 32.0);
  }
  std::remove(cfg.c_str());
  std::remove(weights.c_str());
  p.model = "/nonexistent.onnx";
  EXPECT_THROW(DnnDetector bad(p), std::invalid_argument);
}
