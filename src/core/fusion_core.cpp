#include "reliability_fusion/fusion_core.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace reliability_fusion
{

ScoreStatus sanitizeScore(double& score)
{
  if (!std::isfinite(score))
  {
    return ScoreStatus::Rejected;
  }
  if (score < 0.0)
  {
    score = 0.0;
    return ScoreStatus::Clamped;
  }
  if (score > 1.0)
  {
    score = 1.0;
    return ScoreStatus::Clamped;
  }
  return ScoreStatus::Accepted;
}

Level levelOf(double fused, double slow_threshold, double brake_threshold)
{
  if (fused >= brake_threshold)
  {
    return Level::Brake;
  }
  if (fused >= slow_threshold)
  {
    return Level::Slow;
  }
  return Level::Clear;
}

FusionCore::FusionCore(const FusionParameters& parameters, const std::vector<std::string>& names)
  : parameters_(parameters), names_(names)
{
  parameters_.validate();
  if (names_.empty())
  {
    throw std::invalid_argument("modalities = [] is out of range: modalities must name at least one modality");
  }
  std::set<std::string> seen;
  for (const auto& name : names_)
  {
    if (name.empty())
    {
      throw std::invalid_argument("modalities contains an empty name: modalities must be distinct, non-empty names");
    }
    if (!seen.insert(name).second)
    {
      throw std::invalid_argument("modalities names '" + name +
                                  "' twice: modalities must be distinct, non-empty names");
    }
  }
  windows_.reserve(names_.size());
  for (std::size_t i = 0; i < names_.size(); ++i)
  {
    windows_.emplace_back(parameters_.window, parameters_.epsilon);
  }
  new_samples_.assign(names_.size(), 0);
  rejected_.assign(names_.size(), 0);
  clamped_.assign(names_.size(), 0);
  resetPrior();
}

std::size_t FusionCore::indexOf(const std::string& name) const
{
  return static_cast<std::size_t>(std::find(names_.begin(), names_.end(), name) - names_.begin());
}

ScoreStatus FusionCore::addScore(std::size_t m, double score)
{
  if (m >= names_.size())
  {
    throw std::out_of_range("modality index out of range");
  }
  const ScoreStatus status = sanitizeScore(score);
  if (status == ScoreStatus::Rejected)
  {
    ++rejected_[m];
    return status;
  }
  if (status == ScoreStatus::Clamped)
  {
    ++clamped_[m];
  }
  windows_[m].add(score);
  ++new_samples_[m];
  return status;
}

FusionResult FusionCore::step()
{
  std::vector<bool> delivered(names_.size());
  for (std::size_t m = 0; m < names_.size(); ++m)
  {
    delivered[m] = new_samples_[m] > 0;
  }
  return step(delivered);
}

FusionResult FusionCore::step(const std::vector<bool>& delivered)
{
  if (delivered.size() != names_.size())
  {
    throw std::invalid_argument("step(): one presence flag per modality expected");
  }
  FusionResult result;
  result.step = ++steps_;
  result.modalities.resize(names_.size());

  // Random-walk prior (method.md section 3): q = 0 is the thesis exactly.
  prior_variance_ += parameters_.process_noise;
  result.prior_mean = prior_mean_;
  result.prior_variance = prior_variance_;

  const double prior_precision = 1.0 / prior_variance_;
  double denominator = prior_precision;
  double numerator = prior_mean_ * prior_precision;
  double baseline_sum = 0.0;
  double baseline_max = -1.0;
  std::size_t baseline_count = 0;

  for (std::size_t m = 0; m < names_.size(); ++m)
  {
    ModalityResult& r = result.modalities[m];
    const WindowedStatistics& w = windows_[m];
    r.window_fill = w.fill();
    r.new_samples = new_samples_[m];
    r.latest = w.fill() ? w.latest() : std::numeric_limits<double>::quiet_NaN();
    r.delivered = delivered[m] && w.fill() > 0;
    if (r.delivered)
    {
      baseline_sum += r.latest;
      baseline_max = std::max(baseline_max, r.latest);
      ++baseline_count;
    }
    if (r.delivered && w.ready())
    {
      r.present = true;
      r.mean = w.mean();
      r.variance = w.variance();
      const double precision = 1.0 / r.variance;
      denominator += precision;
      numerator += r.mean * precision;
      ++result.num_present;
    }
    new_samples_[m] = 0;
  }

  result.fused = numerator / denominator;
  result.variance = 1.0 / denominator;
  bool numerical_failure = false;
  result.prior_weight = prior_precision / denominator;
  for (auto& r : result.modalities)
  {
    if (r.present)
    {
      r.weight = (1.0 / r.variance) / denominator;
    }
  }
  if (!std::isfinite(result.fused) || !std::isfinite(result.variance) || !(result.variance > 0.0))
  {
    // Cannot happen within the validated parameter ranges; fail safe if it does: restart the
    // prior, count it, and report the fused score as 1 (BRAKE), never a NaN that reads as CLEAR.
    ++numerical_resets_;
    resetPrior();
    result.fused = 1.0;
    result.variance = prior_variance_;
    numerical_failure = true;
    result.prior_weight = 1.0;
    for (auto& r : result.modalities)
      r.weight = 0.0;
  }
  if (baseline_count > 0)
  {
    result.average = baseline_sum / static_cast<double>(baseline_count);
    result.maximum = baseline_max;
  }
  result.detected = result.fused >= parameters_.threshold;
  result.level = levelOf(result.fused, parameters_.slow_threshold, parameters_.brake_threshold);

  // Prior update, eqs. 10-11.
  if (!numerical_failure)
  {
    prior_mean_ = result.fused;
    prior_variance_ = result.variance;
  }
  return result;
}

void FusionCore::reset()
{
  for (auto& w : windows_)
  {
    w.clear();
  }
  std::fill(new_samples_.begin(), new_samples_.end(), 0);
  resetPrior();
  steps_ = 0;
}

void FusionCore::resetPrior()
{
  prior_mean_ = parameters_.prior_mean;
  prior_variance_ = parameters_.prior_std * parameters_.prior_std;
}

void FusionCore::setParameters(const FusionParameters& parameters)
{
  parameters.validate();
  const FusionParameters old = parameters_;
  if (parameters.window != old.window || parameters.epsilon != old.epsilon)
  {
    std::vector<WindowedStatistics> windows;
    windows.reserve(windows_.size());
    for (const auto& w : windows_)
    {
      WindowedStatistics nw(parameters.window, parameters.epsilon);
      std::vector<double> kept = w.samples();
      const std::size_t skip = kept.size() > parameters.window ? kept.size() - parameters.window : 0;
      for (std::size_t i = skip; i < kept.size(); ++i)
      {
        nw.add(kept[i]);
      }
      windows.push_back(std::move(nw));
    }
    windows_ = std::move(windows);
  }
  parameters_ = parameters;
  if (parameters.prior_mean != old.prior_mean || parameters.prior_std != old.prior_std)
  {
    resetPrior();
  }
}

}  // namespace reliability_fusion
