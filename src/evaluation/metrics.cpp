// Ground truth, confusion and eqs. 13-16 (docs/method.md section 7).
#include "reliability_fusion/evaluation/metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace reliability_fusion
{

std::vector<bool> groundTruth(const Condition& condition, double threshold, std::size_t stable_from, std::size_t frames)
{
  validateCondition(condition);
  std::array<bool, kPhases> reliable{};
  for (std::size_t k = 0; k < kPhases; ++k)
  {
    reliable[k] = condition.stds[k] == 'l' && phaseMean(condition, k) >= threshold;
  }
  std::vector<bool> truth(frames);
  for (std::size_t t = 0; t < frames; ++t)
  {
    truth[t] = reliable[phaseOf(t)] || t >= stable_from;
  }
  return truth;
}

std::vector<bool> decide(const std::vector<double>& scores, double threshold)
{
  std::vector<bool> d(scores.size());
  for (std::size_t t = 0; t < scores.size(); ++t)
  {
    d[t] = scores[t] >= threshold;  // false for NaN
  }
  return d;
}

Confusion confusion(const std::vector<bool>& decisions, const std::vector<bool>& truth)
{
  if (decisions.size() != truth.size())
  {
    throw std::invalid_argument("confusion(): decisions and truth differ in length");
  }
  Confusion c;
  for (std::size_t t = 0; t < truth.size(); ++t)
  {
    if (truth[t])
    {
      ++(decisions[t] ? c.tp : c.fn);
    }
    else
    {
      ++(decisions[t] ? c.fp : c.tn);
    }
  }
  return c;
}

std::size_t countTrue(const std::vector<bool>& values)
{
  return static_cast<std::size_t>(std::count(values.begin(), values.end(), true));
}

double ratioOrZero(std::size_t numerator, std::size_t denominator)
{
  return denominator ? static_cast<double>(numerator) / static_cast<double>(denominator) : 0.0;
}

Metrics metricsOf(const Confusion& c)
{
  Metrics m;
  m.accuracy = ratioOrZero(c.tp + c.tn, c.total());  // eq. 13
  m.precision = ratioOrZero(c.tp, c.tp + c.fp);      // eq. 14
  m.recall = ratioOrZero(c.tp, c.tp + c.fn);         // eq. 15
  m.specificity = ratioOrZero(c.tn, c.tn + c.fp);    // eq. 16
  return m;
}

Summary summarize(const std::vector<Confusion>& runs)
{
  Summary s;
  s.runs = runs.size();
  if (runs.empty())
  {
    return s;
  }
  std::vector<Metrics> ms;
  ms.reserve(runs.size());
  for (const Confusion& c : runs)
  {
    ms.push_back(metricsOf(c));
    s.tp += static_cast<double>(c.tp);
    s.fp += static_cast<double>(c.fp);
    s.tn += static_cast<double>(c.tn);
    s.fn += static_cast<double>(c.fn);
  }
  const double n = static_cast<double>(runs.size());
  s.tp /= n;
  s.fp /= n;
  s.tn /= n;
  s.fn /= n;
  double Metrics::*fields[] = { &Metrics::accuracy, &Metrics::precision, &Metrics::recall, &Metrics::specificity };
  for (double Metrics::*f : fields)
  {
    double sum = 0.0;
    for (const Metrics& m : ms)
    {
      sum += m.*f;
    }
    const double mean = sum / n;
    double ss = 0.0;
    for (const Metrics& m : ms)
    {
      ss += (m.*f - mean) * (m.*f - mean);
    }
    s.mean.*f = mean;
    s.std.*f = runs.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
  }
  return s;
}

}  // namespace reliability_fusion
