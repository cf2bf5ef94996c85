// CameraScorer on real vtest.avi frames (Debian's opencv-doc), image conversion of every
// encoding, and parameter validation.
#include <gtest/gtest.h>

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

TEST(CameraScorer, EveryAcceptedEncodingConvertsToBgr)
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
  bool copied = true;
  cv::Mat m = imageToBgr("bgr8", w, h, w * 3, bgr.data(), bgr.size(), &copied);
  EXPECT_FALSE(copied);  // bgr8 wraps the caller's buffer
  EXPECT_EQ(m.data, bgr.data());
  EXPECT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  m = imageToBgr("rgb8", w, h, w * 3, rgb.data(), rgb.size(), &copied);
  EXPECT_TRUE(copied);
  EXPECT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  m = imageToBgr("rgba8", w, h, w * 4, rgba.data(), rgba.size());
  EXPECT_EQ(m.type(), CV_8UC3);
  EXPECT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  m = imageToBgr("bgra8", w, h, w * 4, bgra.data(), bgra.size());
  EXPECT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  m = imageToBgr("mono8", w, h, w, mono.data(), mono.size());
  EXPECT_EQ(m.at<cv::Vec3b>(1, 3), cv::Vec3b(77, 77, 77));
  m = imageToBgr("mono16", w, h, w * 2, mono16.data(), mono16.size());
  EXPECT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(128, 128, 128));
  // the same bytes read big-endian: 0x0080 -> 0
  m = imageToBgr("mono16", w, h, w * 2, mono16.data(), mono16.size(), nullptr, true);
  EXPECT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  // a padded step is fine
  std::vector<std::uint8_t> padded(h * (w * 3 + 4), 0);
  EXPECT_NO_THROW(imageToBgr("bgr8", w, h, w * 3 + 4, padded.data(), padded.size()));
}

TEST(CameraScorer, BadImagesAreRejectedWithAClearMessage)
{
  std::vector<std::uint8_t> data(4 * 2 * 3, 0);
  auto message = [&](const std::string& enc, int w, int h, std::size_t step, std::size_t size) {
    try
    {
      imageToBgr(enc, w, h, step, data.data(), size);
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("yuv422", 4, 2, 8, 16).find("unsupported encoding 'yuv422'"), std::string::npos);
  EXPECT_NE(message("32FC1", 4, 2, 16, 32).find("unsupported encoding"), std::string::npos);
  EXPECT_NE(message("bgr8", 0, 0, 0, 0).find("empty image"), std::string::npos);
  EXPECT_NE(message("bgr8", 4, 2, 12, 23).find("malformed image"), std::string::npos);  // data too short
  EXPECT_NE(message("bgr8", 4, 2, 8, 16).find("malformed image"), std::string::npos);   // step < width x 3
  EXPECT_NE(message("mono8", 4, 2, 4, 24).find("malformed image"), std::string::npos);  // data too long
  EXPECT_NE(message("mono16", 3, 2, 7, 14).find("not a multiple of 2"), std::string::npos);
  EXPECT_EQ(message("bgr8", 4, 2, 12, 24), "accepted");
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
  p.detectors = "dnn";
  p.dnn.model = "/nonexistent.onnx";
  EXPECT_THROW(CameraScorer bad(p), std::invalid_argument);
}
