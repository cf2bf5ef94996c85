// Camera scorer vs plain full-frame HOG (OpenCV's sample settings) on the same frames of
// vtest.avi, both on one core (cv::setNumThreads(1)), measured in the same run.
// Prints frames per second, the speed-up (the ratio to full-frame HOG), and how often the scorer
// finds the person that full-frame HOG + the same tracker follows; also the full-frame SSD pass
// run on every frame, which the scorer runs only on its periodic full scans. Then a camera at 30 Hz
// in real time (frames arrive on the wall clock; the scorer takes the newest one whenever it is
// free, like the nodelet's queue_size 1): per-frame latency and dropped frames with the whole-frame
// pass in process() (synchronous) and on the scorer's worker thread (asynchronous, the nodelet's
// default). Run: scripts/bench
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/videoio.hpp>

#include "reliability_fusion/camera/camera_scorer.h"

using namespace reliability_fusion;

namespace
{
double percentile(std::vector<double> v, double q)
{
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const double k = (v.size() - 1) * q / 100.0;
  const std::size_t lo = static_cast<std::size_t>(k), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (k - static_cast<double>(lo));
}

/// The frames as a 30 Hz camera delivers them, scored in real time: frame k arrives at k / 30 s;
/// whenever the scorer is free it takes the newest frame (older ones are dropped). Latency: arrival
/// to the end of process().
void realTime(const std::vector<cv::Mat>& frames, bool asynchronous)
{
  using clock = std::chrono::steady_clock;
  CameraScorerParameters p;
  p.full_scan_thread = asynchronous;
  CameraScorer scorer(p);
  const double period = 1.0 / 30.0;
  std::vector<double> latency;
  std::size_t detected = 0, unscored = 0;
  long last = -1;
  const auto t0 = clock::now();
  while (last + 1 < static_cast<long>(frames.size()))
  {
    const double now = std::chrono::duration<double>(clock::now() - t0).count();
    const long newest = std::min(static_cast<long>(now / period), static_cast<long>(frames.size()) - 1);
    if (newest <= last)
    {
      std::this_thread::sleep_for(std::chrono::duration<double>((last + 1) * period - now));
      continue;
    }
    const CameraScore s = scorer.process(frames[static_cast<std::size_t>(newest)]);
    latency.push_back(1e3 * (std::chrono::duration<double>(clock::now() - t0).count() - newest * period));
    detected += s.detected ? 1 : 0;
    unscored += s.scored ? 0 : 1;
    last = newest;
  }
  const std::size_t scored = latency.size() - unscored;
  std::printf("%-34s %7zu/%-4zu %6.1f%% %8.1f %8.1f %8.1f %8.1f %9zu %6llu\n",
              asynchronous ? "scorer ssd, whole frame on a thread" : "scorer ssd, whole frame in process()", scored,
              frames.size(), 100.0 * (1.0 - double(scored) / frames.size()), percentile(latency, 50),
              percentile(latency, 95), percentile(latency, 99), percentile(latency, 100), detected,
              static_cast<unsigned long long>(scorer.fullScans()));
}
struct Baseline
{
  std::vector<CameraTrackUpdate> updates;
  std::vector<std::vector<Detection>> detections;
  double seconds = 0.0;
};

/// Baseline: full-frame HOG as in OpenCV's peopledetect sample, every frame, full size.
Baseline fullFrameHog(const std::vector<cv::Mat>& frames)
{
  cv::HOGDescriptor hog;
  hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  CameraTracker tracker;
  Baseline b;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& frame : frames)
  {
    std::vector<cv::Rect> found;
    std::vector<double> weights;
    hog.detectMultiScale(frame, found, weights, 0, cv::Size(8, 8), cv::Size(), 1.05, 2, false);
    std::vector<Detection> d;
    for (std::size_t i = 0; i < found.size(); ++i)
    {
      cv::Rect2d r(found[i]);
      r.x += r.width * 0.1;
      r.width *= 0.8;
      r.y += r.height * 0.07;
      r.height *= 0.8;
      d.push_back({ r, logisticScore(weights[i], 3.0, 0.5), weights[i], "hog" });
    }
    b.updates.push_back(tracker.update(d, {}, frame.size()));
    b.detections.push_back(d);
  }
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

/// The full-frame SSD pass alone, every frame (what a detector without the tracker would cost).
void ssdEveryFrame(const std::vector<cv::Mat>& frames, double baseline_s)
{
  using clock = std::chrono::steady_clock;
  SsdDetector ssd{ SsdParameters() };
  const auto t0 = clock::now();
  std::size_t found = 0;
  for (const auto& frame : frames)
  {
    const auto d = ssd.detect(frame, cv::Rect());
    found += std::any_of(d.begin(), d.end(), [](const Detection& x) { return x.score >= 0.5; }) ? 1 : 0;
  }
  const double s = std::chrono::duration<double>(clock::now() - t0).count();
  std::printf("%-34s %10.1f %10.1f %8.2fx %7zu/%-4zu %14s   %zu windows a frame\n", "full-frame SSD, every frame",
              1e3 * s / frames.size(), frames.size() / s, baseline_s / s, found, frames.size(), "-",
              ssdWindows(frames[0].size(), SsdParameters().tiles).size());
}
}  // namespace

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : "/usr/share/doc/opencv-doc/examples/data/vtest.avi";
  const int limit = argc > 2 ? std::atoi(argv[2]) : 400;
  cv::setNumThreads(1);
  cv::VideoCapture video(path);
  std::vector<cv::Mat> frames;
  cv::Mat f;
  while (static_cast<int>(frames.size()) < limit && video.read(f))
    frames.push_back(f.clone());
  if (frames.empty())
  {
    std::fprintf(stderr, "camera_benchmark: cannot read %s\n", path.c_str());
    return 2;
  }
  using clock = std::chrono::steady_clock;

  const Baseline b = fullFrameHog(frames);
  const std::vector<CameraTrackUpdate>& baseline = b.updates;
  const std::vector<std::vector<Detection>>& baseline_detections = b.detections;
  const double baseline_s = b.seconds;
  clock::time_point t0;

  CameraScorerParameters p;
  std::printf("camera scorer benchmark: %zu frames of %s (%dx%d), one core\n", frames.size(), path.c_str(),
              frames[0].cols, frames[0].rows);
  std::printf("%-34s %10s %10s %9s %12s %14s\n", "configuration", "ms/frame", "fps", "speed-up", "detected",
              "agreement");
  std::printf("%-34s %10.1f %10.1f %8.1fx %7zu/%-4zu %14s\n", "full-frame HOG (OpenCV sample)",
              1e3 * baseline_s / frames.size(), frames.size() / baseline_s, 1.0,
              static_cast<std::size_t>(std::count_if(baseline.begin(), baseline.end(),
                                                     [](const CameraTrackUpdate& u) { return u.detected; })),
              frames.size(), "-");
  ssdEveryFrame(frames, baseline_s);
  const std::string configurations[] = { std::string(kDefaultDetectors) + " (default)", "ssd,hog", "hog",
                                          "hog,upperbody,face" };
  for (const std::string& configuration : configurations)
  {
    const std::string detectors = configuration.substr(0, configuration.find(' '));
    p.detectors = detectors;
    CameraScorer scorer(p);
    std::vector<CameraScore> scores;
    t0 = clock::now();
    for (const auto& frame : frames)
      scores.push_back(scorer.process(frame));
    const double s = std::chrono::duration<double>(clock::now() - t0).count();
    std::size_t both = 0, reference = 0, detected = 0;
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      detected += scores[i].detected ? 1 : 0;
      // Does full-frame HOG find the person the scorer tracks (its box, or its prediction)?
      bool hog_finds_it = false;
      for (const auto& d : baseline_detections[i])
        hog_finds_it = hog_finds_it || (scores[i].track_id != 0 && iou(d.box, scores[i].box) >= 0.3);
      if (!hog_finds_it)
        continue;
      ++reference;
      both += scores[i].detected ? 1 : 0;
    }
    char agreement[64];
    std::snprintf(agreement, sizeof(agreement), "%zu/%zu (%.1f%%)", both, reference,
                  reference ? 100.0 * both / reference : 0.0);
    std::printf("%-34s %10.1f %10.1f %8.1fx %7zu/%-4zu %14s   full scans %llu\n", ("scorer " + configuration).c_str(),
                1e3 * s / frames.size(), frames.size() / s, baseline_s / s, detected, frames.size(), agreement,
                static_cast<unsigned long long>(scorer.fullScans()));
  }
  std::printf("agreement: frames where the scorer finds its tracked person, of the frames where full-frame HOG\n"
              "finds that person (a full-frame HOG box overlaps the tracked box by IoU >= 0.3).\n\n");
  std::printf("a 30 Hz camera in real time (the newest frame when the scorer is free, OpenCV on one thread):\n");
  std::printf("%-34s %12s %7s %8s %8s %8s %8s %9s %6s\n", "configuration", "scored", "dropped", "p50 ms", "p95 ms",
              "p99 ms", "max ms", "detected", "scans");
  for (bool asynchronous : { false, true })
    realTime(frames, asynchronous);
  std::printf("latency: from the frame's arrival to the end of process(); scored: frames with a verdict (the\n"
              "asynchronous scorer has none before its first whole-frame scan finishes).\n");
  return 0;
}
