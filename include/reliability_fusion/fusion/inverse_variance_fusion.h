// The equations the package exists for, one function each (docs/method.md sections 2-3 and 8;
// thesis eqs. 7-12). ROS-free: standard library only. The windowed mean and variance (eqs. 5-6)
// are WindowedStatistics.
#pragma once

#include <vector>

namespace reliability_fusion
{

/// A Gaussian belief about the person score: mean and variance.
struct Estimate
{
  double mean = 0.5;
  double variance = 0.0025;
};

/// One present modality at a thesis step: mu_m(T) and sigma2_m(T) of its window (eqs. 5-6).
struct WindowMoments
{
  double mean = 0.0;
  double variance = 1.0;
};

/// The integral of eqs. 7-9 and its denominator.
struct Integration
{
  double fused = 0.5;        ///< I(T)
  double denominator = 1.0;  ///< sum_m 1/sigma2_m + 1/sigma2_p
};

/// Eqs. 7-9: I(T) = (sum_m mu_m / sigma2_m + mu_p / sigma2_p) / (sum_m 1 / sigma2_m + 1 / sigma2_p),
/// over the present modalities; with none present, I(T) = mu_p.
Integration integrate(const std::vector<WindowMoments>& present, const Estimate& prior);

/// A modality's (or the prior's) weight: its share of the denominator, (1 / variance) / denominator.
double weightOf(double variance, double denominator);

/// Eqs. 10-11: mu_p(T+1) = I(T), sigma2_p(T+1) = 1 / denominator.
Estimate priorUpdate(const Integration& integration);

/// Eq. 12: R(T) = 1 when I(T) >= theta.
bool decide(double fused, double threshold);

/// Robot mode, predict: the person score is a random walk, sigma2 += rate * dt (dt >= 0 s), capped at
/// `max_variance` (a score in [0, 1] has no use for more).
Estimate predict(const Estimate& estimate, double rate, double dt, double max_variance);

/// Robot mode: the variance of one score of a modality, R_m = max(sigma2_m, floor), where sigma2_m
/// is the variance of its window with the new score in it.
double measurementVariance(double window_variance, double floor);

/// Robot mode, the jump test before an update: when the innovation nu = x - mu is larger than `gate`
/// standard deviations of its own spread, nu^2 > gate^2 (sigma2 + R), the scene changed (a person
/// appeared or left): sigma2 becomes max(sigma2, nu^2 - R) (at most max_variance), so that the score
/// is believed. gate = 0: never.
Estimate jumpAdapt(const Estimate& estimate, double score, double measurement_variance, double gate,
                   double max_variance);

/// True when x lies more than `gate` standard deviations (sqrt(variance)) from `mean`.
bool sticksOut(double x, double mean, double variance, double gate);

/// Robot mode, update with one score x of variance R (a 1-D Kalman filter):
/// K = sigma2 / (sigma2 + R), mu += K (x - mu), sigma2 *= (1 - K).
Estimate kalmanUpdate(const Estimate& estimate, double score, double measurement_variance);

}  // namespace reliability_fusion
