// A direct, deliberately naive implementation of docs/method.md sections 1-5: every window is
// recomputed from scratch at every step. Independent of FusionCore; used by the tests as a
// reference and by the benchmark as the baseline.
#pragma once

#include <cmath>
#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

namespace naive
{

struct Step
{
  double fused, variance, prior_variance, average, maximum;
  std::vector<bool> present;
  std::vector<double> weight, mean, var;
};

class NaiveFusion
{
public:
  NaiveFusion(std::size_t modalities, std::size_t window, double prior_mean, double prior_std, double eps, double q)
    : windows_(modalities), fresh_(modalities, false), window_(window), mu_p_(prior_mean),
      var_p_(prior_std * prior_std), eps_(eps), q_(q)
  {
  }

  void add(std::size_t m, double x)
  {
    if (!std::isfinite(x))
      return;
    x = x < 0 ? 0 : (x > 1 ? 1 : x);
    windows_[m].push_back(x);
    if (windows_[m].size() > window_)
      windows_[m].pop_front();
    fresh_[m] = true;
  }

  Step step()
  {
    const std::size_t n = windows_.size();
    Step s;
    s.present.assign(n, false);
    s.weight.assign(n, 0.0);
    s.mean.assign(n, std::numeric_limits<double>::quiet_NaN());
    s.var.assign(n, std::numeric_limits<double>::quiet_NaN());
    var_p_ += q_;
    s.prior_variance = var_p_;
    double num = mu_p_ / var_p_, den = 1.0 / var_p_, sum = 0.0, mx = -1.0;
    std::size_t delivered = 0;
    for (std::size_t m = 0; m < n; ++m)
    {
      const auto& w = windows_[m];
      if (!fresh_[m])
        continue;
      fresh_[m] = false;
      sum += w.back();
      mx = w.back() > mx ? w.back() : mx;
      ++delivered;
      if (w.size() < 2)
        continue;
      double mean = 0.0;
      for (double v : w)
        mean += v;
      mean /= static_cast<double>(w.size());
      double m2 = 0.0;
      for (double v : w)
        m2 += (v - mean) * (v - mean);
      const double var = m2 / static_cast<double>(w.size() - 1) + eps_;
      s.present[m] = true;
      s.mean[m] = mean;
      s.var[m] = var;
      num += mean / var;
      den += 1.0 / var;
    }
    for (std::size_t m = 0; m < n; ++m)
      if (s.present[m])
        s.weight[m] = (1.0 / s.var[m]) / den;
    s.fused = num / den;
    s.variance = 1.0 / den;
    s.average = delivered ? sum / static_cast<double>(delivered) : std::numeric_limits<double>::quiet_NaN();
    s.maximum = delivered ? mx : std::numeric_limits<double>::quiet_NaN();
    mu_p_ = s.fused;
    var_p_ = s.variance;
    return s;
  }

private:
  std::vector<std::deque<double>> windows_;
  std::vector<bool> fresh_;
  std::size_t window_;
  double mu_p_, var_p_, eps_, q_;
};

}  // namespace naive
