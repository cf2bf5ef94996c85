// Windowed statistics of one modality's scores (docs/method.md section 1, thesis eqs. 5-6).
// ROS-free: standard library only.
#pragma once

#include <cstddef>
#include <vector>

namespace reliability_fusion
{

/// Mean and unbiased variance (+ epsilon) over the W most recent samples.
///
/// Each add() is O(1): the samples live in a ring buffer and the mean and the sum of
/// squared deviations (M2) are updated incrementally (Welford's update, extended to the
/// sample that leaves a full window). Every `resum_interval` additions both are recomputed
/// from the buffer (one pass, shifted by the running mean), which bounds rounding drift at an amortised O(1) cost.
class WindowedStatistics
{
public:
  /// @param window  W >= 2 (std::invalid_argument otherwise)
  /// @param epsilon eps > 0 added to the variance (std::invalid_argument otherwise)
  /// @param resum_interval additions between exact recomputations; 0 = max(4 W, 4096)
  WindowedStatistics(std::size_t window, double epsilon, std::size_t resum_interval = 0);

  /// Adds a sample (the caller has already checked it is finite and clamped it).
  void add(double sample);
  /// Forgets every sample.
  void clear();
  /// Changes W, keeping the newest min(fill, W) samples.
  void resize(std::size_t window);

  std::size_t window() const { return capacity_; }
  std::size_t fill() const { return count_; }
  /// At least 2 samples: the modality can be used at a fusion step.
  bool ready() const { return count_ >= 2; }
  /// Mean of the window (0 when empty).
  double mean() const { return count_ ? mean_ : 0.0; }
  /// Unbiased sample variance + epsilon (epsilon when fewer than 2 samples).
  double variance() const;
  /// The newest sample (0 when empty).
  double latest() const;
  double epsilon() const { return epsilon_; }
  /// The samples, oldest first (for tests and for resize()).
  std::vector<double> samples() const;

  /// Recomputes mean and M2 from the buffer (called periodically by add()).
  void resum();

private:
  std::vector<double> buffer_;
  std::size_t capacity_;
  std::size_t head_ = 0;   // index of the oldest sample
  std::size_t count_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;        // sum of squared deviations from the mean
  double epsilon_;
  std::size_t resum_interval_;
  std::size_t since_resum_ = 0;
};

}  // namespace reliability_fusion
