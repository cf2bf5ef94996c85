// The robot scenario suite (simulation/scenario.h) run for every method of the evaluation and judged
// with judgeScenario (docs/method.md section 8): the robot mode with its defaults, the thesis mode
// (q = 0, with process noise q per step, and as tuned by hand: not detected = 0 and q = 1e-4) and the
// average and max baselines, all but the robot mode with the thesis' graded levels (section 4, thesis
// section 4.4). ROS-free: standard library and Eigen.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "reliability_fusion/simulation/scenario.h"

namespace reliability_fusion
{

/// The methods judged on the scenario suite, in the order of the arrays below.
enum class ScenarioMethod : std::size_t
{
  Robot = 0,        ///< FusionParameters::robotDefaults()
  Thesis,           ///< FusionParameters::thesisDefaults() (q = 0, not detected = missing)
  ThesisWithNoise,  ///< the same with process noise q per step
  ThesisHandFix,    ///< the thesis mode as tuned by hand in the robot-mode issue: not detected = 0, q = 1e-4
  Average,          ///< the mean of the fresh modalities' newest scores (not detected = 0)
  Maximum           ///< their maximum
};
constexpr std::size_t kScenarioMethods = 6;
/// q of ScenarioMethod::ThesisHandFix, per step (the value the robot-mode issue tried by hand).
constexpr double kHandFixProcessNoise = 1e-4;

/// "robot", "thesis", "thesis_q", "thesis_fix", "average", "max" (CSV columns and keys).
std::string scenarioMethodKey(std::size_t method);
/// "robot mode", "thesis mode (q = 0)", "thesis mode (q = Q)", "thesis mode, not detected = 0,
/// q = 0.0001", "average", "max" (Q: the run's process noise).
std::string scenarioMethodLabel(std::size_t method, double process_noise);

/// The steps of every method over one scenario.
struct ScenarioRun
{
  std::array<std::vector<ScenarioStep>, kScenarioMethods> steps;
};

/// Runs the methods over a scenario: steps at `rate` Hz from 1 / rate s to the end; each score
/// reaches the fusion `latency` s after its stamp (as from real scorers). The baselines are the
/// robot core's (FusionResult::average and ::maximum: each fresh modality's newest score, not
/// detected = 0) with the graded levels of levelOf; without any fresh score their value is NaN and
/// their level CLEAR (eq. 12 decides 0 for a missing score). Baselines have no weights.
ScenarioRun runScenario(const Scenario& scenario, double process_noise, double rate = 15.0, double latency = 0.03);

/// One noise variant of the suite over seeds.
struct ScenarioVariant
{
  std::string name;          ///< "default noise", "harsher noise"
  std::string description;   ///< what differs from the defaults
  ScenarioOptions options;   ///< seed: the first seed
  std::array<std::vector<ScenarioVerdict>, kScenarioMethods> verdicts;  ///< per method, per seed
};

struct ScenarioEvaluation
{
  double process_noise = 0.0;
  std::size_t seeds = 0;
  std::uint64_t first_seed = 1;
  std::vector<ScenarioVariant> variants;
};

/// The variants: the suite's defaults, and harsher misses (camera_detect 0.92, cloud_detect 0.95).
std::vector<ScenarioVariant> scenarioVariants();

/// Every variant for seeds first_seed .. first_seed + seeds - 1 (no variant when seeds = 0).
ScenarioEvaluation evaluateScenarios(std::size_t seeds, std::uint64_t first_seed, double process_noise);

}  // namespace reliability_fusion
