#include "reliability_fusion/fusion/estimators.h"

#include <algorithm>
#include <cmath>

namespace reliability_fusion
{

ThesisEstimator::Outcome ThesisEstimator::step(const std::vector<WindowMoments>& present, double process_noise,
                                               const Estimate& initial, bool& numerical_failure)
{
  Outcome out;
  prior_.variance += process_noise;  // random-walk prior (section 3); q = 0 is the thesis
  out.prior = prior_;
  out.integration = integrate(present, prior_);
  const double variance = 1.0 / out.integration.denominator;
  numerical_failure = !std::isfinite(out.integration.fused) || !std::isfinite(variance) || !(variance > 0.0);
  if (numerical_failure)
  {
    // Cannot happen within the validated parameter ranges; if it does, restart the prior.
    prior_ = initial;
  }
  else
  {
    prior_ = priorUpdate(out.integration);  // eqs. 10-11
  }
  return out;
}

void RobotEstimator::update(double stamp, double score, double measurement_variance, double rate,
                            double max_variance, double jump_gate)
{
  if (has_time_)
  {
    estimate_ = predict(estimate_, rate, stamp - time_, max_variance);
  }
  if (!has_time_ || stamp > time_)
  {
    time_ = stamp;
    has_time_ = true;
  }
  estimate_ = jumpAdapt(estimate_, score, measurement_variance, jump_gate, std::max(max_variance, estimate_.variance));
  estimate_ = kalmanUpdate(estimate_, score, measurement_variance);
}

Estimate RobotEstimator::at(double now, double rate, double max_variance) const
{
  return has_time_ ? predict(estimate_, rate, now - time_, max_variance) : estimate_;
}

void RobotEstimator::restart(const Estimate& initial)
{
  estimate_ = initial;
  has_time_ = false;
  time_ = 0.0;
}

}  // namespace reliability_fusion
