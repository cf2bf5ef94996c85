// The thesis' simulated modality (modality 2; docs/method.md section 7, thesis Table 1) and the
// synthetic modality 1 (the shape of the thesis' RGB trace, thesis Fig. 3 and section 4.1.1), drawn
// from SeededRandom so that every machine draws the same scores. Shared by `evaluate` and the
// ScoreSimulator nodelet. ROS-free: standard library only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "reliability_fusion/simulation/seeded_random.h"

namespace reliability_fusion
{

constexpr std::size_t kExperimentFrames = 560;  ///< N of the thesis (Table 1)
constexpr std::size_t kPhaseFrames = 140;       ///< four phases of 140 frames
constexpr std::size_t kPhases = 4;

/// Engine seed of the simulated modality for experiment seed `seed` (the seed itself).
std::uint64_t simulatedSeed(std::uint64_t seed);
/// Engine seed of the synthetic modality 1 for experiment seed `seed` (seed XOR 0x9E3779B97F4A7C15).
std::uint64_t modality1Seed(std::uint64_t seed);

// ---- The simulated modality (modality 2) ------------------------------------------------------

/// The levels of a pattern p (docs/method.md section 7, thesis Table 1).
struct PatternLevels
{
  double mean_l, mean_m, mean_h;
  double std_l, std_m, std_h;
};
/// p = 1 (RGB-like) or 2 (point-cloud-like); std::invalid_argument otherwise.
PatternLevels patternLevels(int pattern);

/// A condition of the simulated modality: pattern, mu_s and sigma_s as four letters l/m/h.
struct Condition
{
  int pattern = 1;
  std::string means;  ///< mu_s, e.g. "llhh"
  std::string stds;   ///< sigma_s, e.g. "hhll"
  /// "p1 llhh/hhll"
  std::string label() const;
};
/// Throws std::invalid_argument unless pattern is 1 or 2 and means/stds are four letters of l, m, h.
void validateCondition(const Condition& condition);
/// Phase (0..3) of a frame: frame / 140, the last phase extended to any frame beyond 559.
std::size_t phaseOf(std::size_t frame);
/// mu and sigma of the simulated modality in a phase.
double phaseMean(const Condition& condition, std::size_t phase);
double phaseStd(const Condition& condition, std::size_t phase);

/// Standard normal draws z_0..z_{n-1} of SeededRandom(simulatedSeed(seed)).
std::vector<double> standardNormals(std::uint64_t seed, std::size_t frames = kExperimentFrames);
/// The simulated modality: frame t scores clamp(mu + sigma z_t, 0, 1) with mu, sigma of t's phase.
/// Every condition of one seed uses the same z (common random numbers: the comparison between
/// conditions, thresholds, windows and priors is paired).
std::vector<double> simulateModality(const Condition& condition, const std::vector<double>& z);

// ---- Modality 1 ---------------------------------------------------------------------------------

/// Not detected at a frame: NaN in a score vector.
constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

/// Modality 1 over the experiment: one score per frame (kMissing = not detected).
struct Modality1Trace
{
  std::vector<double> scores;
  std::size_t stable_from = 300;  ///< first frame of the stable, high part (ground truth)
  std::string source;             ///< "synthetic" or the CSV path
};

/// The synthetic modality 1, the shape of the thesis' RGB trace (Fig. 3, section 4.1.1):
/// nothing detected, then unstable, then stable and high from frame 300.
struct SyntheticModality1
{
  std::size_t undetected_until = 150;  ///< frames [0, 150): not detected
  std::size_t stable_from = 300;       ///< frames [300, 560): stable and high
  double unstable_detection = 0.9;     ///< frames [150, 300): detected with this probability,
  double unstable_low = 0.3;           ///<   score ~ U(unstable_low, unstable_high)
  double unstable_high = 0.9;
  double stable_mean = 0.9;            ///< frames [300, 560): score ~ N(stable_mean, stable_std),
  double stable_std = 0.02;            ///<   clamped to [0, 1]
  /// One line describing the parameters (printed in the report).
  std::string describe() const;
};
/// Draws the synthetic trace of experiment seed `seed` (SeededRandom(modality1Seed(seed)); per frame,
/// in order: one uniform for the detection and one for the score in the unstable part, one normal in
/// the stable part). std::invalid_argument when undetected_until > stable_from.
Modality1Trace syntheticModality1(const SyntheticModality1& shape, std::uint64_t seed,
                                  std::size_t frames = kExperimentFrames);

}  // namespace reliability_fusion
