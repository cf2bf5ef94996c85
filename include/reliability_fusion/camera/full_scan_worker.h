// The camera scorer's whole-frame scans on a thread of their own (the asynchronous full scan,
// docs/camera.md): the per-frame path hands it a frame when a scan is due and the worker is idle,
// and takes the finished scan at a later frame. One scan at a time, no queue: a frame handed in
// while the worker is busy is refused, so the worker always scans a recent frame and never falls
// behind. ROS-free: standard library and OpenCV core.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "reliability_fusion/camera/person_detector.h"

namespace reliability_fusion
{

/// A frame to scan whole, and what the per-frame path needs to merge the result later.
struct FullScanJob
{
  cv::Mat frame;                     ///< owned by the job (a copy, or a buffer nobody else writes)
  std::uint64_t frame_index = 0;     ///< the scorer's frame counter at that frame
  std::uint64_t generation = 0;      ///< the scorer's reset count: results of an older one are dropped
  std::uint32_t track_id = 0;        ///< the track at that frame (0: none)
  cv::Point2d track_centre;          ///< its box centre at that frame
};

struct FullScanResult
{
  FullScanJob job;                   ///< without its frame
  cv::Size frame_size;
  std::vector<Detection> detections; ///< in the frame's pixels
  double milliseconds = 0.0;         ///< the scan's wall time on the worker
  std::string error;                 ///< non-empty: the scan threw (the message); no detections
};

class FullScanWorker
{
public:
  using Scan = std::function<std::vector<Detection>(const cv::Mat&)>;

  /// Starts the thread. `nice`: added to the thread's nice value (Linux; 0 leaves it), so that
  /// the per-frame path and the other scorers come first when the CPU is short.
  explicit FullScanWorker(Scan scan, int nice = 0);
  /// Waits for a scan in progress to finish, then joins the thread.
  ~FullScanWorker();
  FullScanWorker(const FullScanWorker&) = delete;
  FullScanWorker& operator=(const FullScanWorker&) = delete;

  /// No job pending or running and no result waiting to be taken.
  bool idle() const;
  /// Hands a frame to the worker if it is idle (true); false, frame not taken, while it is busy.
  bool submit(FullScanJob job);
  /// The finished scan, once (empty while none is finished).
  std::optional<FullScanResult> take();
  /// Blocks until the job handed in has been scanned (returns at once when there is none).
  void waitForResult();
  /// Scans finished since start.
  std::uint64_t scans() const;

private:
  void run(int nice);
  Scan scan_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::optional<FullScanJob> job_;
  std::optional<FullScanResult> result_;
  bool running_ = false;   ///< a job is being scanned
  bool stop_ = false;
  std::uint64_t scans_ = 0;
  std::thread thread_;     ///< last: started when everything above exists
};

}  // namespace reliability_fusion
