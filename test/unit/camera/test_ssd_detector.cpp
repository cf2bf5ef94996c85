// The `ssd` member: parsing of the DetectionOutput blob, the whole-frame windows, the errors for
// a missing model, and (when scripts/install-deps has installed it) the real pedestrian graph on
// vtest.avi frames (Debian's opencv-doc).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <unistd.h>

#include <opencv2/videoio.hpp>

#include "reliability_fusion/camera/camera_scorer.h"
#include "reliability_fusion/camera/ssd_detector.h"

using namespace reliability_fusion;

namespace
{
const char* kVideo = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";

cv::Mat blob(const std::vector<std::array<float, 7>>& rows)
{
  const int size[4] = { 1, 1, static_cast<int>(rows.size()), 7 };
  cv::Mat m(4, size, CV_32F);
  for (std::size_t i = 0; i < rows.size(); ++i)
    std::copy(rows[i].begin(), rows[i].end(), m.ptr<float>() + 7 * i);
  return m;
}

std::string errorOf(const SsdParameters& p)
{
  try
  {
    SsdDetector d(p);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}

bool modelInstalled()
{
  const SsdParameters p;
  return std::ifstream(p.model).good() && std::ifstream(p.config).good();
}

double logit(double p)
{
  return std::log(p / (1.0 - p));
}
}  // namespace

TEST(SsdDetector, ParsesDetectionOutputRowsIntoImagePixels)
{
  SsdParameters p;
  p.confidence_floor = 0.3;
  p.gain = 0.5;
  p.offset = 1.0;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const cv::Mat out = blob({
      { 0, 1, 0.9f, 0.25f, 0.1f, 0.5f, 0.9f },    // a person: kept
      { 0, 2, 0.9f, 0.1f, 0.1f, 0.2f, 0.2f },     // another class: dropped
      { 0, 1, 0.2f, 0.1f, 0.1f, 0.2f, 0.2f },     // below the floor: dropped
      { 0, 1, nan, 0.1f, 0.1f, 0.2f, 0.2f },      // not finite: dropped
      { 0, 1, 0.8f, 0.6f, 0.1f, 0.5f, 0.2f },     // x2 < x1: dropped
      { 0, 1, 1.0f, 0.6f, -0.2f, 1.3f, 0.5f },    // saturated, past the window: clipped, score < 1
  });
  // the window the network saw: 200x100 at (40, 20) of a 300x200 image
  const cv::Rect window(40, 20, 200, 100);
  const auto d = parseSsdOutput(out, window, cv::Size(300, 200), p);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0].box.x, 40 + 0.25 * 200, 1e-4);
  EXPECT_NEAR(d[0].box.y, 20 + 0.1 * 100, 1e-4);
  EXPECT_NEAR(d[0].box.width, 0.25 * 200, 1e-4);
  EXPECT_NEAR(d[0].box.height, 0.8 * 100, 1e-4);
  EXPECT_NEAR(d[0].raw, 0.9, 1e-6);
  EXPECT_NEAR(d[0].score, 1.0 / (1.0 + std::exp(-0.5 * (logit(0.9) - 1.0))), 1e-6);
  EXPECT_EQ(d[0].source, "ssd");
  // clipped to the window (x 160..240, y 20..70)
  EXPECT_NEAR(d[1].box.x, 40 + 0.6 * 200, 1e-4);
  EXPECT_NEAR(d[1].box.x + d[1].box.width, 240.0, 1e-4);
  EXPECT_NEAR(d[1].box.y, 20.0, 1e-4);
  EXPECT_NEAR(d[1].box.y + d[1].box.height, 70.0, 1e-4);
  EXPECT_LE(d[1].score, kMaxDetectionScore);
  EXPECT_LT(d[1].score, 1.0);
  // the same rows seen through a window whose left and bottom edges are inside the image: the
  // boxes touching them are cut off by the window, not by the image, and are dropped
  const auto cut = parseSsdOutput(out, window, cv::Size(300, 200), p, { false, false, true, false });
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NEAR(cut[0].raw, 0.9, 1e-6);
  EXPECT_TRUE(parseSsdOutput(out, window, cv::Size(300, 200), p, { false, true, false, false }).size() == 1u);
  EXPECT_EQ(parseSsdOutput(out, window, cv::Size(300, 200), p, { false, false, false, true }).size(), 2u);
  // a window that reaches past the image: boxes stay inside the image
  const auto past = parseSsdOutput(out, cv::Rect(200, 150, 200, 100), cv::Size(300, 200), p);
  for (const auto& x : past)
  {
    EXPECT_LE(x.box.x + x.box.width, 300.0);
    EXPECT_LE(x.box.y + x.box.height, 200.0);
  }
}

TEST(SsdDetector, RejectsABlobOfAnotherShape)
{
  const SsdParameters p;
  EXPECT_THROW(parseSsdOutput(cv::Mat(10, 7, CV_32F, cv::Scalar(0)), cv::Rect(0, 0, 10, 10), cv::Size(10, 10), p),
               std::invalid_argument);
  const int size[4] = { 1, 1, 3, 6 };
  EXPECT_THROW(parseSsdOutput(cv::Mat(4, size, CV_32F, cv::Scalar(0)), cv::Rect(0, 0, 10, 10), cv::Size(10, 10), p),
               std::invalid_argument);
  EXPECT_TRUE(parseSsdOutput(blob({}), cv::Rect(0, 0, 10, 10), cv::Size(10, 10), p).empty());
}

TEST(SsdDetector, WholeFrameWindowsAreTheFrameAndSquareTilesOfItsShortSide)
{
  auto w = ssdWindows(cv::Size(640, 480), true);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0], cv::Rect(0, 0, 640, 480));
  EXPECT_EQ(w[1], cv::Rect(0, 0, 480, 480));
  EXPECT_EQ(w[2], cv::Rect(160, 0, 480, 480));
  w = ssdWindows(cv::Size(1600, 900), true);  // (1600 - 900) / (0.75 * 900) -> 2 steps, 3 tiles
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[2], cv::Rect(350, 0, 900, 900));
  EXPECT_EQ(w[3], cv::Rect(700, 0, 900, 900));
  w = ssdWindows(cv::Size(480, 640), true);  // portrait: tiles down the frame
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[2], cv::Rect(0, 160, 480, 480));
  EXPECT_EQ(ssdWindows(cv::Size(300, 320), true).size(), 1u);  // square enough
  EXPECT_EQ(ssdWindows(cv::Size(640, 480), false).size(), 1u);
}

TEST(SsdDetector, AMissingModelIsAClearError)
{
  SsdParameters p;
  p.model = "/nonexistent/frozen_inference_graph.pb";
  std::string e = errorOf(p);
  EXPECT_NE(e.find("ssd_model = '/nonexistent/frozen_inference_graph.pb' cannot be read"), std::string::npos) << e;
  EXPECT_NE(e.find("scripts/install-deps"), std::string::npos) << e;
  // the graph is there, its text graph is not
  const std::string graph = ::testing::TempDir() + "graph_" + std::to_string(::getpid()) + ".pb";
  std::ofstream(graph) << "not a graph";
  p.model = graph;
  p.config = "/nonexistent/ssd_graph.pbtxt";
  e = errorOf(p);
  EXPECT_NE(e.find("ssd_config = '/nonexistent/ssd_graph.pbtxt' cannot be read"), std::string::npos) << e;
  // both present but not a TensorFlow graph: OpenCV's error, named
  p.config = graph;
  e = errorOf(p);
  EXPECT_NE(e.find("cannot be loaded by OpenCV DNN"), std::string::npos) << e;
  std::remove(graph.c_str());
  // and through the camera scorer, with the member in ~detectors
  CameraScorerParameters c;
  c.detectors = "ssd";
  c.ssd.model = "/nonexistent/frozen_inference_graph.pb";
  EXPECT_THROW(CameraScorer s(c), std::invalid_argument);
}

TEST(SsdDetector, ParametersAreValidated)
{
  SsdParameters p;
  p.input_width = 8;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = SsdParameters();
  p.region_size = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = SsdParameters();
  p.confidence_floor = 1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = SsdParameters();
  p.gain = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = SsdParameters();
  p.offset = std::numeric_limits<double>::infinity();
  EXPECT_THROW(p.validate(), std::invalid_argument);
  EXPECT_NO_THROW(SsdParameters().validate());
}

// The real pedestrian graph (scripts/install-deps installs it into the workspace).
TEST(SsdDetector, RealGraphFindsThePeopleOfARealFrame)
{
  if (!modelInstalled())
    GTEST_SKIP() << "the pedestrian SSD is not installed (" << SsdParameters().model
                 << "): scripts/install-deps installs it; the parsing and error tests above ran without it";
  cv::VideoCapture video(kVideo);
  cv::Mat frame;
  for (int i = 0; i <= 100; ++i)
    video.read(frame);
  ASSERT_FALSE(frame.empty()) << kVideo << " missing: scripts/install-deps installs opencv-doc";
  SsdDetector ssd{ SsdParameters() };
  const auto d = ssd.detect(frame, cv::Rect());
  int confident = 0;
  for (const auto& x : d)
  {
    EXPECT_GE(x.score, kMinDetectionScore);
    EXPECT_LE(x.score, kMaxDetectionScore);
    EXPECT_GE(x.box.x, 0.0);
    EXPECT_GE(x.box.y, 0.0);
    EXPECT_LE(x.box.x + x.box.width, frame.cols);
    EXPECT_LE(x.box.y + x.box.height, frame.rows);
    if (x.score >= 0.5)
    {
      ++confident;
      EXPECT_GT(x.box.height, x.box.width) << "people are upright in vtest.avi";
    }
  }
  EXPECT_GE(confident, 2) << "vtest.avi frame 100 shows several walking people";
  // the best person found again by a region search around it, in full-image coordinates
  const Detection best = *std::max_element(d.begin(), d.end(), [](auto& a, auto& b) { return a.score < b.score; });
  const cv::Rect roi(cvRound(best.box.x - best.box.width / 2), cvRound(best.box.y - best.box.height / 2),
                     cvRound(best.box.width * 2), cvRound(best.box.height * 2));
  double best_iou = 0.0;
  for (const auto& x : ssd.detect(frame, roi))
    best_iou = std::max(best_iou, iou(x.box, best.box));
  EXPECT_GT(best_iou, 0.5);
  // no person in a blank or a noise image
  cv::Mat noise(480, 640, CV_8UC3);
  cv::RNG(5).fill(noise, cv::RNG::UNIFORM, 0, 256);
  for (const cv::Mat& img : { cv::Mat(480, 640, CV_8UC3, cv::Scalar(120, 120, 120)), noise })
    for (const auto& x : ssd.detect(img, cv::Rect()))
      EXPECT_LT(x.score, 0.5);
}
