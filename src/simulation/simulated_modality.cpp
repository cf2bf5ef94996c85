// The simulated modality and the synthetic modality 1 (docs/method.md section 7, thesis Table 1,
// Fig. 3 and section 4.1.1).
#include "reliability_fusion/simulation/simulated_modality.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <stdexcept>

namespace reliability_fusion
{

std::uint64_t simulatedSeed(std::uint64_t seed)
{
  return seed;
}

std::uint64_t modality1Seed(std::uint64_t seed)
{
  return seed ^ 0x9E3779B97F4A7C15ULL;
}

// ---- The simulated modality -----------------------------------------------------------------

PatternLevels patternLevels(int pattern)
{
  if (pattern == 1)
  {
    return { 0.15, 0.75, 0.90, 0.015, 0.030, 0.13 };
  }
  if (pattern == 2)
  {
    return { 0.25, 0.50, 0.80, 0.030, 0.050, 0.15 };
  }
  throw std::invalid_argument("pattern = " + std::to_string(pattern) + " is out of range: pattern must be 1 or 2");
}

std::string Condition::label() const
{
  return "p" + std::to_string(pattern) + " " + means + "/" + stds;
}

void validateCondition(const Condition& condition)
{
  patternLevels(condition.pattern);
  for (const std::string* letters : { &condition.means, &condition.stds })
  {
    if (letters->size() != kPhases || letters->find_first_not_of("lmh") != std::string::npos)
    {
      throw std::invalid_argument("condition '" + *letters + "' is malformed: mu_s and sigma_s must be four letters of l, m, h");
    }
  }
}

std::size_t phaseOf(std::size_t frame)
{
  return std::min(frame / kPhaseFrames, kPhases - 1);
}

namespace
{
double level(char letter, double l, double m, double h)
{
  return letter == 'l' ? l : letter == 'm' ? m : h;
}
}  // namespace

double phaseMean(const Condition& condition, std::size_t phase)
{
  const PatternLevels p = patternLevels(condition.pattern);
  return level(condition.means.at(phase), p.mean_l, p.mean_m, p.mean_h);
}

double phaseStd(const Condition& condition, std::size_t phase)
{
  const PatternLevels p = patternLevels(condition.pattern);
  return level(condition.stds.at(phase), p.std_l, p.std_m, p.std_h);
}

std::vector<double> standardNormals(std::uint64_t seed, std::size_t frames)
{
  SeededRandom random(simulatedSeed(seed));
  std::vector<double> z(frames);
  for (double& v : z)
  {
    v = random.normal();
  }
  return z;
}

std::vector<double> simulateModality(const Condition& condition, const std::vector<double>& z)
{
  validateCondition(condition);
  std::array<double, kPhases> mu{}, sigma{};
  for (std::size_t k = 0; k < kPhases; ++k)
  {
    mu[k] = phaseMean(condition, k);
    sigma[k] = phaseStd(condition, k);
  }
  std::vector<double> scores(z.size());
  for (std::size_t t = 0; t < z.size(); ++t)
  {
    const std::size_t k = phaseOf(t);
    scores[t] = std::min(1.0, std::max(0.0, mu[k] + sigma[k] * z[t]));
  }
  return scores;
}

// ---- Modality 1 -------------------------------------------------------------------------------

namespace
{
/// Shortest of %g for parameters such as 1e-06 or 0.75.
std::string shortNumber(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}
}  // namespace

std::string SyntheticModality1::describe() const
{
  return "frames 0-" + std::to_string(undetected_until - 1) + " not detected; frames " +
         std::to_string(undetected_until) + "-" + std::to_string(stable_from - 1) + " unstable: detected with probability " +
         shortNumber(unstable_detection) + ", score ~ U(" + shortNumber(unstable_low) + ", " +
         shortNumber(unstable_high) + "); frames " + std::to_string(stable_from) +
         "-559 stable and high: score ~ N(" + shortNumber(stable_mean) + ", " + shortNumber(stable_std) +
         ") clamped to [0, 1]";
}

Modality1Trace syntheticModality1(const SyntheticModality1& shape, std::uint64_t seed, std::size_t frames)
{
  if (!(shape.undetected_until <= shape.stable_from))
  {
    throw std::invalid_argument("synthetic modality 1: undetected_until must not exceed stable_from");
  }
  SeededRandom random(modality1Seed(seed));
  Modality1Trace trace;
  trace.source = "synthetic";
  trace.stable_from = shape.stable_from;
  trace.scores.assign(frames, kMissing);
  for (std::size_t t = 0; t < frames; ++t)
  {
    if (t < shape.undetected_until)
    {
      continue;
    }
    if (t < shape.stable_from)
    {
      const double detect = random.uniform();
      const double u = random.uniform();
      if (detect < shape.unstable_detection)
      {
        trace.scores[t] = shape.unstable_low + (shape.unstable_high - shape.unstable_low) * u;
      }
      continue;
    }
    const double x = shape.stable_mean + shape.stable_std * random.normal();
    trace.scores[t] = std::min(1.0, std::max(0.0, x));
  }
  return trace;
}

}  // namespace reliability_fusion
