// FullScanWorker: one job at a time, results taken once, errors reported, a lower thread priority.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "reliability_fusion/camera/full_scan_worker.h"

using namespace reliability_fusion;

namespace
{
int threadNice()
{
  return ::getpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)));
}

FullScanJob job(std::uint64_t index, int rows = 48, int cols = 64)
{
  FullScanJob j;
  j.frame = cv::Mat(rows, cols, CV_8UC3, cv::Scalar::all(7));
  j.frame_index = index;
  j.generation = 3;
  j.track_id = 9;
  j.track_centre = cv::Point2d(1.5, 2.5);
  return j;
}
}  // namespace

TEST(FullScanWorker, TakesOneFrameAtATimeAndHandsTheResultOverOnce)
{
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::atomic<int> seen_cols{ 0 };
  FullScanWorker w([&](const cv::Mat& frame) {
    gate.wait();
    seen_cols = frame.cols;
    return std::vector<Detection>{ { cv::Rect2d(1, 2, 3, 4), 0.8, 0.9, "fake" } };
  });
  EXPECT_TRUE(w.idle());
  EXPECT_FALSE(w.take());
  EXPECT_TRUE(w.submit(job(5)));
  EXPECT_FALSE(w.idle());
  EXPECT_FALSE(w.submit(job(6))) << "busy: a second frame is refused, not queued";
  EXPECT_FALSE(w.take()) << "nothing finished yet";
  release.set_value();
  w.waitForResult();
  EXPECT_FALSE(w.idle()) << "a result waits to be taken";
  EXPECT_FALSE(w.submit(job(7)));
  auto r = w.take();
  ASSERT_TRUE(r);
  EXPECT_EQ(seen_cols.load(), 64);
  EXPECT_EQ(r->job.frame_index, 5u);
  EXPECT_EQ(r->job.generation, 3u);
  EXPECT_EQ(r->job.track_id, 9u);
  EXPECT_EQ(r->job.track_centre, cv::Point2d(1.5, 2.5));
  EXPECT_TRUE(r->job.frame.empty()) << "the worker lets go of the frame";
  EXPECT_EQ(r->frame_size, cv::Size(64, 48));
  ASSERT_EQ(r->detections.size(), 1u);
  EXPECT_EQ(r->detections[0].source, "fake");
  EXPECT_TRUE(r->error.empty());
  EXPECT_GE(r->milliseconds, 0.0);
  EXPECT_FALSE(w.take()) << "taken once";
  EXPECT_TRUE(w.idle());
  EXPECT_EQ(w.scans(), 1u);
  EXPECT_TRUE(w.submit(job(8)));
  w.waitForResult();
  EXPECT_EQ(w.take()->job.frame_index, 8u);
}

TEST(FullScanWorker, AScanThatThrowsIsReportedAndTheWorkerGoesOn)
{
  int calls = 0;
  FullScanWorker w([&](const cv::Mat&) -> std::vector<Detection> {
    if (calls++ == 0)
      throw std::runtime_error("the network failed");
    return {};
  });
  ASSERT_TRUE(w.submit(job(1)));
  w.waitForResult();
  auto r = w.take();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->error, "the network failed");
  EXPECT_TRUE(r->detections.empty());
  ASSERT_TRUE(w.submit(job(2)));
  w.waitForResult();
  EXPECT_TRUE(w.take()->error.empty());
  EXPECT_EQ(w.scans(), 2u);
}

TEST(FullScanWorker, RunsAtALowerPriorityThanItsCaller)
{
  std::atomic<int> nice{ -100 };
  const int caller = threadNice();
  FullScanWorker w([&](const cv::Mat&) {
    nice = threadNice();
    return std::vector<Detection>{};
  }, 5);
  ASSERT_TRUE(w.submit(job(1)));
  w.waitForResult();
  EXPECT_EQ(nice.load(), std::min(19, caller + 5));
  EXPECT_EQ(threadNice(), caller) << "the caller's own priority is untouched";
}

TEST(FullScanWorker, DestroyedWhileScanningItWaitsForTheScan)
{
  std::atomic<bool> started{ false }, finished{ false };
  {
    FullScanWorker w([&](const cv::Mat&) {
      started = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      finished = true;
      return std::vector<Detection>{};
    });
    ASSERT_TRUE(w.submit(job(1)));
    while (!started)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(finished.load());
}
