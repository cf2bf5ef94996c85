// CameraScorer on real vtest.avi frames (Debian's opencv-doc): synchronous and asynchronous
// whole-frame passes, degenerate frames, and parameter validation. (Image encodings are cv_bridge's:
// test/ros/test_camera_image_conversion.cpp.)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/videoio.hpp>

#include "reliability_fusion/camera/camera_scorer.h"

using namespace reliability_fusion;

namespace
{
const char* kVideo = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";
}

TEST(CameraScorer, TracksAPersonAcrossConsecutiveRealFrames)
{
  cv::VideoCapture video(kVideo);
  ASSERT_TRUE(video.isOpened()) << kVideo << " missing: scripts/install-deps installs opencv-doc";
  CameraScorer scorer{ CameraScorerParameters() };
  cv::HOGDescriptor hog;
  hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  std::map<std::uint32_t, int> frames_per_id;
  int detected = 0, agree = 0, checked = 0;
  const int n = 60;
  for (int i = 0; i < n; ++i)
  {
    cv::Mat frame;
    ASSERT_TRUE(video.read(frame));
    const CameraScore s = scorer.process(frame);
    if (!s.detected)
      continue;
    ++detected;
    ++frames_per_id[s.track_id];
    EXPECT_GE(s.score, 0.0);
    EXPECT_LE(s.score, 1.0);
    if (i % 10 == 0)
    {
      // a person is where the scorer says: HOG (independent) finds a box there, run on the
      // region around the tracked box enlarged so that a far person fills its 64x128 window
      const cv::Rect2d grown(s.box.x - s.box.width, s.box.y - s.box.height / 2, 3 * s.box.width, 2 * s.box.height);
      const cv::Rect crop = cv::Rect(grown) & cv::Rect(0, 0, frame.cols, frame.rows);
      const double k = std::max(1.0, 200.0 / s.box.height);
      cv::Mat region;
      cv::resize(frame(crop), region, cv::Size(), k, k, cv::INTER_LINEAR);
      std::vector<cv::Rect> found;
      hog.detectMultiScale(region, found, 0, cv::Size(8, 8), cv::Size(), 1.05, 2, false);
      ++checked;
      for (const auto& r : found)
      {
        const cv::Rect2d back(crop.x + r.x / k, crop.y + r.y / k, r.width / k, r.height / k);
        if (iou(back, s.box) > 0.3)
        {
          ++agree;
          break;
        }
      }
    }
  }
  EXPECT_GE(detected, 35) << "tracked person found in too few of " << n << " frames";
  int longest = 0;
  for (const auto& kv : frames_per_id)
    longest = std::max(longest, kv.second);
  EXPECT_GE(longest, 30) << "the same track id should hold while the person stays in view";
  EXPECT_LE(frames_per_id.size(), 3u);
  EXPECT_GE(agree, checked - 1) << agree << " of " << checked;
  EXPECT_LT(scorer.fullScans(), static_cast<std::uint64_t>(n / 2)) << "the region search should do most frames";
}

TEST(CameraScorer, TheWholeFramePassIsSeparableAndBoxesStayInTheImage)
{
  cv::VideoCapture video(kVideo);
  cv::Mat frame;
  for (int i = 0; i <= 30; ++i)
    video.read(frame);
  ASSERT_FALSE(frame.empty());
  CameraScorerParameters p;
  EXPECT_EQ(p.detectors, std::string(kDefaultDetectors));
  CameraScorer scorer(p);
  // the first frame has no track: a full scan, whose detections are the separable pass's
  const std::vector<Detection> full = scorer.fullFrameDetections(frame);
  const CameraScore s = scorer.process(frame);
  EXPECT_TRUE(s.full_scan);
  ASSERT_EQ(s.detections.size(), full.size());
  for (std::size_t i = 0; i < full.size(); ++i)
  {
    EXPECT_NEAR(iou(s.detections[i].box, full[i].box), 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(s.detections[i].score, full[i].score);
  }
  ASSERT_TRUE(s.detected) << "vtest.avi frame 30 shows walking people";
  EXPECT_GT(s.score, 0.5);
  EXPECT_LE(s.score, kMaxDetectionScore);
  // a person's box from a cascade extended past the image is clipped to the image
  CameraScorerParameters c;
  c.detectors = "ssd,upperbody,face";
  CameraScorer with_cascades(c);
  cv::Mat bottom_cut = frame(cv::Rect(0, 0, frame.cols, frame.rows / 2)).clone();
  for (const cv::Mat* img : { &frame, &bottom_cut })
  {
    for (const auto& d : with_cascades.memberDetections(*img))
    {
      EXPECT_GE(d.box.x, 0.0) << d.source;
      EXPECT_GE(d.box.y, 0.0) << d.source;
      EXPECT_LE(d.box.x + d.box.width, img->cols + 1e-9) << d.source;
      EXPECT_LE(d.box.y + d.box.height, img->rows + 1e-9) << d.source;
      EXPECT_GE(d.score, kMinDetectionScore);
      EXPECT_LE(d.score, kMaxDetectionScore);
    }
  }
  EXPECT_TRUE(scorer.fullFrameDetections(cv::Mat()).empty());
}

TEST(CameraScorer, BlankAndNoiseImagesGiveNoConfidentPerson)
{
  CameraScorer scorer{ CameraScorerParameters() };
  cv::Mat blank(576, 768, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::Mat noise(576, 768, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  for (int i = 0; i < 5; ++i)
  {
    const CameraScore a = scorer.process(blank);
    EXPECT_TRUE(!a.detected || a.score < 0.2);
    const CameraScore b = scorer.process(noise);
    EXPECT_TRUE(!b.detected || b.score < 0.2) << b.score;
  }
  // an empty image: not detected, no crash
  EXPECT_FALSE(scorer.process(cv::Mat()).detected);
}

TEST(CameraScorer, CroppedBackgroundHasNoPerson)
{
  // The top band of vtest.avi is the hall's wall: no person.
  cv::VideoCapture video(kVideo);
  cv::Mat frame;
  ASSERT_TRUE(video.read(frame));
  CameraScorer scorer{ CameraScorerParameters() };
  const cv::Mat wall = frame(cv::Rect(0, 0, frame.cols, 150)).clone();
  for (int i = 0; i < 3; ++i)
  {
    const CameraScore s = scorer.process(wall);
    EXPECT_TRUE(!s.detected || s.score < 0.2) << s.score;
  }
}

TEST(CameraScorer, DegenerateFramesAreRefusedWithAClearMessage)
{
  CameraScorer scorer{ CameraScorerParameters() };
  auto message = [&](const cv::Mat& m) {
    try
    {
      scorer.process(m);
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // 20000x1 would be scaled to 1920x0 by the max_width downscale (cv::resize asserts on it)
  EXPECT_EQ(message(cv::Mat(1, 20000, CV_8UC3, cv::Scalar::all(0))),
            "degenerate frame 20000x1: 1920x0 px after the max_width downscale, at least 16 px a side needed");
  EXPECT_NE(message(cv::Mat(8, 640, CV_8UC3, cv::Scalar::all(0))).find("degenerate frame 640x8"), std::string::npos);
  EXPECT_NE(message(cv::Mat(64, 64, CV_16UC1, cv::Scalar::all(0))).find("8-bit frames only"), std::string::npos);
  EXPECT_EQ(message(cv::Mat(16, 16, CV_8UC3, cv::Scalar::all(0))), "accepted");
  EXPECT_THROW(scorer.fullFrameDetections(cv::Mat(1, 20000, CV_8UC3)), std::invalid_argument);
}

TEST(CameraScorer, AsynchronousModeNeverWaitsForTheWholeFramePass)
{
  cv::VideoCapture video(kVideo);
  std::vector<cv::Mat> frames;
  cv::Mat f;
  while (frames.size() < 60 && video.read(f))
    frames.push_back(f.clone());
  ASSERT_EQ(frames.size(), 60u);
  CameraScorerParameters p;
  p.full_scan_thread = true;
  CameraScorer scorer(p);
  // frame 0: no track and no scan finished yet: nothing has looked at it, the scan starts
  const auto t0 = std::chrono::steady_clock::now();
  const CameraScore first = scorer.process(frames[0]);
  const double first_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(first.scored);
  EXPECT_FALSE(first.detected);
  EXPECT_FALSE(first.full_scan);
  scorer.waitForFullScan();
  // frame 1: the scan of frame 0 is merged (a track starts), and frame 1's region search finds the person
  const CameraScore second = scorer.process(frames[1]);
  EXPECT_TRUE(second.scored);
  EXPECT_TRUE(second.full_scan);
  EXPECT_EQ(second.scan_lag, 1);
  EXPECT_TRUE(second.detected) << "vtest.avi frame 1 shows walking people";
  EXPECT_EQ(second.track_id, 1u);
  EXPECT_EQ(scorer.fullScans(), 1u);
  EXPECT_LT(first_ms, 0.5 * scorer.lastScanMilliseconds()) << "process() must not run the whole-frame pass";
  // then at the frame rate's pace: scans merge whenever they finish; the track holds
  int detected = 0;
  std::map<std::uint32_t, int> frames_per_id;
  for (std::size_t i = 2; i < frames.size(); ++i)
  {
    const CameraScore s = scorer.process(frames[i]);
    EXPECT_TRUE(s.scored);
    if (s.detected)
    {
      ++detected;
      ++frames_per_id[s.track_id];
    }
  }
  EXPECT_GE(detected, 40) << "of 58 frames";
  int longest = 0;
  for (const auto& kv : frames_per_id)
    longest = std::max(longest, kv.second);
  EXPECT_GE(longest, 30);
  EXPECT_GE(scorer.fullScans(), 2u) << "the periodic scan (every 15 frames) keeps running";
  EXPECT_EQ(scorer.scanErrors(), 0u);
}

TEST(CameraScorer, AResetDropsTheScanInFlight)
{
  cv::VideoCapture video(kVideo);
  cv::Mat frame;
  ASSERT_TRUE(video.read(frame));
  CameraScorerParameters p;
  p.full_scan_thread = true;
  CameraScorer scorer(p);
  EXPECT_FALSE(scorer.process(frame).scored);
  scorer.reset();  // the scan of the old sequence is running
  scorer.waitForFullScan();
  const CameraScore s = scorer.process(frame);
  EXPECT_FALSE(s.full_scan) << "a scan from before the reset is not merged";
  EXPECT_FALSE(s.detected);
  EXPECT_EQ(scorer.fullScans(), 0u);
  scorer.waitForFullScan();
  EXPECT_TRUE(scorer.process(frame).full_scan);
}

TEST(CameraScorer, ParametersAreValidated)
{
  auto expectError = [](void (*change)(CameraScorerParameters&), const std::string& name) {
    CameraScorerParameters p;
    change(p);
    try
    {
      p.validate();
      ADD_FAILURE() << name << " accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_EQ(std::string(e.what()).rfind(name + " = ", 0), 0u) << e.what();
    }
  };
  expectError([](CameraScorerParameters& p) { p.detectors = "hog,sift"; }, "detectors");
  expectError([](CameraScorerParameters& p) { p.detectors = ""; }, "detectors");
  expectError([](CameraScorerParameters& p) { p.max_width = 10; }, "max_width");
  expectError([](CameraScorerParameters& p) { p.full_scan_every = 0; }, "full_scan_every");
  expectError([](CameraScorerParameters& p) { p.full_scan_nice = 20; }, "full_scan_nice");
  expectError([](CameraScorerParameters& p) { p.roi_margin = -1; }, "roi_margin");
  expectError([](CameraScorerParameters& p) { p.tracker.lost_frames = -1; }, "lost_frames");
  expectError([](CameraScorerParameters& p) { p.tracker.iou_gate = 0; }, "iou_gate");
  expectError([](CameraScorerParameters& p) { p.hog.gain = 0; }, "hog_gain");
  expectError([](CameraScorerParameters& p) { p.close_height = 2; }, "close_height");
  expectError([](CameraScorerParameters& p) { p.hog.offset = std::nan(""); }, "hog_offset");
  expectError([](CameraScorerParameters& p) { p.upperbody.offset = INFINITY; }, "upperbody_offset");
  expectError([](CameraScorerParameters& p) { p.dnn.person_class = -6; }, "dnn_class");
  expectError([](CameraScorerParameters& p) { p.dnn.scale = 0; }, "dnn_scale");
  expectError([](CameraScorerParameters& p) { p.face.min_size = 1; }, "face_min_size");
  expectError([](CameraScorerParameters& p) { p.ssd.region_size = 8; }, "ssd_region_size");
  expectError([](CameraScorerParameters& p) { p.ssd.confidence_floor = -1; }, "ssd_floor");
  expectError([](CameraScorerParameters& p) { p.detectors = "ssd,sift"; }, "detectors");
  CameraScorerParameters p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.detectors, "ssd");
  EXPECT_EQ(p.max_width, 1920);
  EXPECT_FALSE(p.full_scan_thread) << "the core is synchronous (deterministic) unless asked";
  p.detectors = "dnn";
  p.dnn.model = "/nonexistent.onnx";
  EXPECT_THROW(CameraScorer bad(p), std::invalid_argument);
}
