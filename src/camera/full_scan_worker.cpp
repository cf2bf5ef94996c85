#include "reliability_fusion/camera/full_scan_worker.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <exception>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace reliability_fusion
{

namespace
{
/// Lowers the calling thread's priority by `nice` steps (Linux: nice values are per thread).
void lowerThreadPriority(int nice)
{
#ifdef __linux__
  if (nice <= 0)
    return;
  const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
  errno = 0;
  const int current = ::getpriority(PRIO_PROCESS, tid);
  if (errno == 0)
    ::setpriority(PRIO_PROCESS, tid, std::min(19, current + nice));  // an unprivileged raise always works
#else
  (void)nice;
#endif
}
}  // namespace

FullScanWorker::FullScanWorker(Scan scan, int nice) : scan_(std::move(scan))
{
  thread_ = std::thread([this, nice] { run(nice); });
}

FullScanWorker::~FullScanWorker()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool FullScanWorker::idle() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return !job_ && !running_ && !result_;
}

bool FullScanWorker::submit(FullScanJob job)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (job_ || running_ || result_)
      return false;
    job_ = std::move(job);
  }
  wake_.notify_one();
  return true;
}

std::optional<FullScanResult> FullScanWorker::take()
{
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<FullScanResult> out = std::move(result_);
  result_.reset();
  return out;
}

void FullScanWorker::waitForResult()
{
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return !job_ && !running_; });
}

std::uint64_t FullScanWorker::scans() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return scans_;
}

void FullScanWorker::run(int nice)
{
  lowerThreadPriority(nice);
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;)
  {
    wake_.wait(lock, [this] { return stop_ || job_.has_value(); });
    if (stop_)
      return;
    FullScanJob job = std::move(*job_);
    job_.reset();
    running_ = true;
    lock.unlock();
    FullScanResult r;
    r.frame_size = job.frame.size();
    const auto t0 = std::chrono::steady_clock::now();
    try
    {
      r.detections = scan_(job.frame);
    }
    catch (const std::exception& e)  // cv::Exception from a member: reported, the worker goes on
    {
      r.error = e.what();
    }
    catch (...)
    {
      r.error = "unknown error";
    }
    r.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    job.frame.release();
    r.job = std::move(job);
    lock.lock();
    running_ = false;
    result_ = std::move(r);
    ++scans_;
    done_.notify_all();
  }
}

}  // namespace reliability_fusion
