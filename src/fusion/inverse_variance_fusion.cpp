#include "reliability_fusion/fusion/inverse_variance_fusion.h"

#include <algorithm>

namespace reliability_fusion
{

Integration integrate(const std::vector<WindowMoments>& present, const Estimate& prior)
{
  const double prior_precision = 1.0 / prior.variance;
  double numerator = prior.mean * prior_precision;  // eq. 7, the prior's term
  double denominator = prior_precision;             // eq. 8, the prior's term
  for (const WindowMoments& m : present)
  {
    numerator += m.mean / m.variance;  // eq. 7: sum_m mu_m / sigma2_m
    denominator += 1.0 / m.variance;   // eq. 8: sum_m 1 / sigma2_m
  }
  return { numerator / denominator, denominator };  // eq. 9
}

double weightOf(double variance, double denominator)
{
  return (1.0 / variance) / denominator;
}

Estimate priorUpdate(const Integration& integration)
{
  return { integration.fused, 1.0 / integration.denominator };  // eqs. 10-11
}

bool decide(double fused, double threshold)
{
  return fused >= threshold;  // eq. 12
}

Estimate predict(const Estimate& estimate, double rate, double dt, double max_variance)
{
  Estimate e = estimate;
  if (dt > 0.0)
  {
    e.variance = std::min(e.variance + rate * dt, std::max(max_variance, estimate.variance));
  }
  return e;
}

double measurementVariance(double window_variance, double floor)
{
  return std::max(window_variance, floor);
}

Estimate jumpAdapt(const Estimate& estimate, double score, double measurement_variance, double gate,
                   double max_variance)
{
  Estimate e = estimate;
  const double innovation = score - e.mean;
  if (sticksOut(score, e.mean, e.variance + measurement_variance, gate))
  {
    e.variance = std::min(std::max(e.variance, innovation * innovation - measurement_variance), max_variance);
  }
  return e;
}

bool sticksOut(double x, double mean, double variance, double gate)
{
  return gate > 0.0 && (x - mean) * (x - mean) > gate * gate * variance;
}

Estimate kalmanUpdate(const Estimate& estimate, double score, double measurement_variance)
{
  const double gain = estimate.variance / (estimate.variance + measurement_variance);
  return { estimate.mean + gain * (score - estimate.mean), estimate.variance * (1.0 - gain) };
}

}  // namespace reliability_fusion
