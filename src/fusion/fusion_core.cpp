#include "reliability_fusion/fusion/fusion_core.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>

#include "reliability_fusion/fusion/position_fusion.h"

namespace reliability_fusion
{

namespace
{
/// Robot mode: the measurement variance of a modality with a single sample in its window, whose
/// reliability is not known yet: the variance of a score spread evenly over [0, 1].
constexpr double kUnknownVariance = 1.0 / 12.0;
/// Robot mode: the estimate's variance never grows beyond this (a score in [0, 1] has at most 0.25).
constexpr double kMaxRobotVariance = 0.25;

void validateNames(const std::vector<std::string>& names)
{
  if (names.empty())
  {
    throw std::invalid_argument("modalities = [] is out of range: modalities must name at least one modality");
  }
  std::set<std::string> seen;
  for (const auto& name : names)
  {
    if (name.empty())
    {
      throw std::invalid_argument("modalities contains an empty name: modalities must be distinct, non-empty names");
    }
    if (!seen.insert(name).second)
    {
      throw std::invalid_argument("modalities names '" + name + "' twice: modalities must be distinct, non-empty names");
    }
  }
}

double robotMeasurementVariance(const WindowedStatistics& window, double floor)
{
  return measurementVariance(window.ready() ? window.variance() : kUnknownVariance, floor);
}
}  // namespace

FusionCore::FusionCore(const FusionParameters& parameters, const std::vector<std::string>& names)
  : parameters_(parameters), names_(names), thesis_(Estimate()), robot_(Estimate())
{
  parameters_.validate();
  validateNames(names_);
  channels_.reserve(names_.size());
  for (const auto& name : names_)
  {
    channels_.emplace_back(name, parameters_.window, parameters_.epsilon);
  }
  thesis_.restart(initialEstimate());
  robot_.restart(initialEstimate());
}

std::size_t FusionCore::indexOf(const std::string& name) const
{
  return static_cast<std::size_t>(std::find(names_.begin(), names_.end(), name) - names_.begin());
}

Estimate FusionCore::initialEstimate() const
{
  return { parameters_.prior_mean, parameters_.prior_std * parameters_.prior_std };
}

Estimate FusionCore::estimate() const
{
  if (parameters_.mode == FusionMode::Robot)
  {
    return robot_.at(clock_, parameters_.process_noise_rate, std::max(kMaxRobotVariance, initialEstimate().variance));
  }
  return thesis_.prior();
}

bool FusionCore::checkClock(double now)
{
  const bool jumped = has_clock_ && now < clock_;
  if (jumped)
  {
    // The clock went backwards (a bag restarted, /use_sim_time): nothing before is comparable.
    reset();
    ++time_jumps_;
    pending_time_jump_ = true;
  }
  has_clock_ = true;
  clock_ = now;
  return jumped;
}

InputStatus FusionCore::addScore(std::size_t m, const ScoreInput& input, double now)
{
  if (m >= channels_.size())
  {
    return InputStatus::UnknownModality;
  }
  if (std::isfinite(now))
  {
    checkClock(now);
  }
  const double tolerance = std::max(parameters_.timeout, 1.0);
  return channels_[m].add(input, now, tolerance, parameters_.notDetectedIsZero());
}

FusionResult FusionCore::step(double now)
{
  checkClock(now);
  FusionResult result;
  result.mode = parameters_.mode;
  result.step = ++steps_;
  result.stamp = now;
  result.time_jump = pending_time_jump_;
  pending_time_jump_ = false;
  result.modalities.resize(channels_.size());
  if (parameters_.mode == FusionMode::Robot)
  {
    stepRobot(now, result);
  }
  else
  {
    stepThesis(now, result);
  }
  finish(result);
  return result;
}

void FusionCore::fillModalities(double now, FusionResult& result) const
{
  for (std::size_t m = 0; m < channels_.size(); ++m)
  {
    const ModalityChannel& c = channels_[m];
    ModalityResult& r = result.modalities[m];
    r.stale = !c.fresh(now, parameters_.timeout);
    r.age = c.age(now);
    r.window_fill = c.window().fill();
    r.latest = c.window().fill() ? c.window().latest() : std::numeric_limits<double>::quiet_NaN();
    r.has_position = c.hasPosition() && !r.stale;
    if (r.has_position)
    {
      r.position = c.position();
    }
  }
}

// Sections 2-3 and 6: present = new scores since the previous step, fresh, and >= 2 samples.
void FusionCore::stepThesis(double now, FusionResult& result)
{
  std::vector<WindowMoments> present;
  for (std::size_t m = 0; m < channels_.size(); ++m)
  {
    ModalityChannel& c = channels_[m];
    for (const PendingScore& p : c.pending())
    {
      c.window().add(p.score);
    }
    ModalityResult& r = result.modalities[m];
    r.new_samples = c.pendingCount();
    c.clearPending();
    r.delivered = c.fresh(now, parameters_.timeout) && r.new_samples > 0 && c.window().fill() > 0;
    if (r.delivered && c.window().ready())
    {
      r.present = true;
      r.mean = c.window().mean();
      r.variance = c.window().variance();
      present.push_back({ r.mean, r.variance });
    }
  }
  fillModalities(now, result);
  bool failure = false;
  const ThesisEstimator::Outcome out = thesis_.step(present, parameters_.process_noise, initialEstimate(), failure);
  result.prior_mean = out.prior.mean;
  result.prior_variance = out.prior.variance;
  result.fused = out.integration.fused;
  result.variance = 1.0 / out.integration.denominator;
  result.prior_weight = weightOf(out.prior.variance, out.integration.denominator);
  for (auto& r : result.modalities)
  {
    r.weight = r.present ? weightOf(r.variance, out.integration.denominator) : 0.0;
  }
  if (failure)
  {
    // Fail safe: report the fused score as 1 (BRAKE), never a NaN that reads as CLEAR.
    ++numerical_resets_;
    result.fused = 1.0;
    result.variance = thesis_.prior().variance;
    result.prior_weight = 1.0;
    for (auto& r : result.modalities)
      r.weight = 0.0;
  }
  result.posterior_variance = result.variance;
  result.level = levelOf(result.fused, parameters_.slow_threshold, parameters_.brake_threshold);
}

// Section 8: every queued score is fused once, in stamp order; a modality is present while fresh.
void FusionCore::stepRobot(double now, FusionResult& result)
{
  const FusionParameters& p = parameters_;
  const double max_variance = std::max(kMaxRobotVariance, initialEstimate().variance);
  const Estimate prior = robot_.at(now, p.process_noise_rate, max_variance);
  std::vector<std::tuple<double, std::size_t, double>>& queued = queued_;  // stamp, modality, score
  queued.clear();
  for (std::size_t m = 0; m < channels_.size(); ++m)
  {
    for (const PendingScore& s : channels_[m].pending())
    {
      queued.emplace_back(s.stamp, m, s.score);
    }
    channels_[m].clearPending();
  }
  std::sort(queued.begin(), queued.end());
  for (const auto& [stamp, m, score] : queued)
  {
    WindowedStatistics& w = channels_[m].window();
    // A jump of the scene shows in the modality's own scores first: the score must also stand out of
    // its own window (a steady scorer that keeps disagreeing with another is weighed, not believed).
    const bool moved = !w.ready() || sticksOut(score, w.mean(), w.variance() + p.variance_floor, p.jump_gate);
    w.add(score);
    robot_.update(stamp, score, robotMeasurementVariance(w, p.variance_floor), p.process_noise_rate, max_variance,
                  moved ? p.jump_gate : 0.0);
    ++result.modalities[m].new_samples;
  }
  double denominator = 1.0 / prior.variance;
  for (std::size_t m = 0; m < channels_.size(); ++m)
  {
    ModalityChannel& c = channels_[m];
    ModalityResult& r = result.modalities[m];
    if (!c.fresh(now, p.timeout))
    {
      c.window().clear();  // a reliability must be earned again after an outage
      continue;
    }
    if (c.window().fill() > 0)
    {
      r.present = r.delivered = true;
      r.mean = c.window().mean();
      r.variance = robotMeasurementVariance(c.window(), p.variance_floor);
      denominator += 1.0 / r.variance;
    }
  }
  fillModalities(now, result);
  const Estimate current = robot_.at(now, p.process_noise_rate, max_variance);
  result.prior_mean = prior.mean;
  result.prior_variance = prior.variance;
  result.prior_weight = weightOf(prior.variance, denominator);
  result.fused = current.mean;
  result.variance = current.variance;
  for (auto& r : result.modalities)
  {
    r.weight = r.present ? weightOf(r.variance, denominator) : 0.0;
  }
  // The level and the colour judge the estimate by eq. 11's form with the modalities' measurement
  // variances: 1 / (1 / prior + sum_m 1 / R_m), what one score of every fresh modality leaves. It does
  // not jump with whichever modality happened to send last.
  result.posterior_variance = 1.0 / denominator;
  result.upper_bound = current.mean + p.clear_confidence * std::sqrt(result.posterior_variance);
  bool any_fresh = false;
  for (const auto& r : result.modalities)
    any_fresh = any_fresh || !r.stale;
  double level_mean = current.mean;
  if (!std::isfinite(result.fused) || !std::isfinite(result.variance) || !std::isfinite(result.upper_bound))
  {
    ++numerical_resets_;
    robot_.restart(initialEstimate());
    result.fused = level_mean = 1.0;
    result.variance = result.posterior_variance = initialEstimate().variance;
  }
  result.level = robotLevelOf(level_mean, result.posterior_variance, any_fresh, p.slow_threshold, p.brake_threshold,
                              p.clear_confidence, p.blind_level);
}

// Both modes: the decision, the baselines and the fused position.
void FusionCore::finish(FusionResult& result) const
{
  result.detected = decide(result.fused, parameters_.threshold);
  double sum = 0.0;
  double maximum = -1.0;
  std::size_t count = 0;
  std::vector<WeightedPosition> positions;
  result.blind = true;
  for (const auto& r : result.modalities)
  {
    result.blind = result.blind && r.stale;
    if (r.delivered)
    {
      sum += r.latest;
      maximum = std::max(maximum, r.latest);
      ++count;
    }
    if (r.present)
    {
      ++result.num_present;
      if (r.has_position)
      {
        positions.push_back({ r.position, r.weight });
      }
    }
  }
  if (count > 0)
  {
    result.average = sum / static_cast<double>(count);
    result.maximum = maximum;
  }
  const auto position = fusePositions(positions);
  result.has_position = static_cast<bool>(position);
  if (position)
  {
    result.position = *position;
  }
}

void FusionCore::reset()
{
  for (auto& c : channels_)
  {
    c.reset();
  }
  thesis_.restart(initialEstimate());
  robot_.restart(initialEstimate());
  steps_ = 0;
}

void FusionCore::setParameters(const FusionParameters& parameters)
{
  parameters.validate();
  const FusionParameters old = parameters_;
  parameters_ = parameters;
  if (parameters.window != old.window || parameters.epsilon != old.epsilon)
  {
    for (auto& c : channels_)
    {
      c.setWindow(parameters.window, parameters.epsilon);
    }
  }
  if (parameters.mode != old.mode || parameters.prior_mean != old.prior_mean || parameters.prior_std != old.prior_std)
  {
    thesis_.restart(initialEstimate());
    robot_.restart(initialEstimate());
  }
}

}  // namespace reliability_fusion
