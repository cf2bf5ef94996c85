#include "reliability_fusion/fusion/windowed_statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace reliability_fusion
{

namespace
{
std::size_t defaultResumInterval(std::size_t window)
{
  return std::max<std::size_t>(4 * window, 4096);
}
}  // namespace

WindowedStatistics::WindowedStatistics(std::size_t window, double epsilon, std::size_t resum_interval)
  : capacity_(window), epsilon_(epsilon), resum_interval_(resum_interval)
{
  if (window < 2 || window > 1000000)
  {
    throw std::invalid_argument("window = " + std::to_string(window) +
                                " is out of range: window must be an integer in [2, 1000000]");
  }
  if (!(epsilon > 0.0) || !std::isfinite(epsilon))
  {
    throw std::invalid_argument("epsilon = " + std::to_string(epsilon) +
                                " is out of range: epsilon must be finite and > 0");
  }
  if (resum_interval_ == 0)
  {
    resum_interval_ = defaultResumInterval(window);
  }
  // The buffer grows with the samples (a huge window costs memory only once it is filled).
  buffer_.reserve(std::min<std::size_t>(capacity_, 64));
}

void WindowedStatistics::add(double sample)
{
  if (count_ < capacity_)
  {
    // Growing window: Welford's update.
    const std::size_t at = (head_ + count_) % capacity_;
    if (at == buffer_.size())
    {
      buffer_.push_back(sample);
    }
    else
    {
      buffer_[at] = sample;
    }
    ++count_;
    const double delta = sample - mean_;
    mean_ += delta / static_cast<double>(count_);
    m2_ += delta * (sample - mean_);
  }
  else
  {
    // Full window: the oldest sample leaves as the new one enters.
    const double old = buffer_[head_];
    buffer_[head_] = sample;
    if (++head_ == capacity_)
    {
      head_ = 0;
    }
    const double old_mean = mean_;
    mean_ += (sample - old) / static_cast<double>(count_);
    m2_ += (sample - old) * (sample - mean_ + old - old_mean);
    if (m2_ < 0.0)
    {
      m2_ = 0.0;  // rounding on a (near) constant window
    }
  }
  if (++since_resum_ >= resum_interval_)
  {
    resum();
  }
}

void WindowedStatistics::resum()
{
  since_resum_ = 0;
  if (count_ == 0)
  {
    mean_ = 0.0;
    m2_ = 0.0;
    return;
  }
  // One pass over the samples, shifted by the running mean (close to the true mean, so the
  // shifted sums do not cancel). The samples occupy [head_, head_ + count_) modulo capacity_:
  // at most two contiguous runs.
  const double shift = mean_;
  const std::size_t first_end = std::min(head_ + count_, capacity_);
  const std::size_t wrapped = head_ + count_ - first_end;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (std::size_t i = head_; i < first_end; ++i)
  {
    const double d = buffer_[i] - shift;
    sum += d;
    sum_sq += d * d;
  }
  for (std::size_t i = 0; i < wrapped; ++i)
  {
    const double d = buffer_[i] - shift;
    sum += d;
    sum_sq += d * d;
  }
  const double n = static_cast<double>(count_);
  mean_ = shift + sum / n;
  m2_ = std::max(0.0, sum_sq - sum * sum / n);
}

void WindowedStatistics::clear()
{
  head_ = 0;
  count_ = 0;
  mean_ = 0.0;
  m2_ = 0.0;
  since_resum_ = 0;
}

void WindowedStatistics::resize(std::size_t window)
{
  if (window < 2)
  {
    throw std::invalid_argument("window = " + std::to_string(window) + " is out of range: window must be >= 2");
  }
  std::vector<double> kept = samples();
  if (kept.size() > window)
  {
    kept.erase(kept.begin(), kept.end() - static_cast<std::ptrdiff_t>(window));
  }
  capacity_ = window;
  resum_interval_ = defaultResumInterval(window);
  buffer_ = std::move(kept);
  head_ = 0;
  count_ = buffer_.size();
  resum();
}

double WindowedStatistics::variance() const
{
  if (count_ < 2)
  {
    return epsilon_;
  }
  return m2_ / static_cast<double>(count_ - 1) + epsilon_;
}

double WindowedStatistics::latest() const
{
  if (count_ == 0)
  {
    return 0.0;
  }
  return buffer_[(head_ + count_ - 1) % capacity_];
}

std::vector<double> WindowedStatistics::samples() const
{
  std::vector<double> out;
  out.reserve(count_);
  for (std::size_t i = 0; i < count_; ++i)
  {
    out.push_back(buffer_[(head_ + i) % capacity_]);
  }
  return out;
}

}  // namespace reliability_fusion
