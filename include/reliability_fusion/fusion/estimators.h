// The two estimators behind the fused score (docs/method.md sections 2-3 and 8). ROS-free.
#pragma once

#include <vector>

#include "reliability_fusion/fusion/inverse_variance_fusion.h"

namespace reliability_fusion
{

/// Thesis mode: a persistent prior updated by eqs. 7-11 once per step, with the optional
/// random-walk term q added to its variance before each step (q = 0 is the thesis exactly).
class ThesisEstimator
{
public:
  explicit ThesisEstimator(const Estimate& initial) : prior_(initial) {}

  struct Outcome
  {
    Estimate prior;           ///< the prior that entered the step (q included)
    Integration integration;  ///< eqs. 7-9
  };

  /// One step over the present modalities; the prior becomes eqs. 10-11 of the result. A step
  /// whose result is not finite restarts the prior at `initial` (the caller reports BRAKE).
  Outcome step(const std::vector<WindowMoments>& present, double process_noise, const Estimate& initial,
               bool& numerical_failure);

  const Estimate& prior() const { return prior_; }
  void restart(const Estimate& initial) { prior_ = initial; }

private:
  Estimate prior_;
};

/// Robot mode: a one-dimensional Kalman filter on the person score. The variance grows by
/// `rate` per second between scores (predict) and each score is fused once, when it is stamped
/// (update), with the measurement variance of its modality's window. A score further than
/// `jump_gate` standard deviations of its innovation from the estimate is taken as a change of the
/// scene (a person appeared or left), not as noise: the variance is first raised to what that
/// innovation implies (docs/method.md section 8.2).
class RobotEstimator
{
public:
  explicit RobotEstimator(const Estimate& initial) : estimate_(initial) {}

  /// Predicts to `stamp` (a stamp older than the newest fused one is fused at that time) and
  /// fuses `score` with variance `measurement_variance`.
  void update(double stamp, double score, double measurement_variance, double rate, double max_variance,
              double jump_gate = 0.0);
  /// The estimate predicted to `now` (the stored state is not changed).
  Estimate at(double now, double rate, double max_variance) const;
  /// The estimate right after the newest score (the initial estimate before the first one).
  const Estimate& latest() const { return estimate_; }

  void restart(const Estimate& initial);

private:
  Estimate estimate_;
  bool has_time_ = false;
  double time_ = 0.0;  ///< stamp of the newest fused score
};

}  // namespace reliability_fusion
