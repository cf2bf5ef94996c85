// The thesis' experiment (docs/method.md section 7) on the fusion core: every method on identical
// inputs — the method in thesis mode (q = 0, the thesis' eqs. 7-11), with process noise q, the robot
// mode (docs/method.md section 8), the average and the max baselines (section 5) — for every
// configuration of the grid and of the thesis' Table 2, over seeds; and the robot scenario suite
// judged for the same methods. ROS-free: standard library and Eigen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "reliability_fusion/evaluation/metrics.h"
#include "reliability_fusion/evaluation/scenario_runs.h"
#include "reliability_fusion/evaluation/thesis_table.h"
#include "reliability_fusion/fusion/fusion_parameters.h"
#include "reliability_fusion/simulation/simulated_modality.h"

namespace reliability_fusion
{

constexpr double kFrameRate = 15.0;  ///< frames per second: frame t is stamped t / 15 s

// ---- One run: every method on identical inputs ----------------------------------------------------

/// Per-frame scores of all methods of one run.
struct RunTrace
{
  std::vector<std::vector<double>> fused;  ///< thesis mode, I(T) per process noise value (in the order given)
  std::vector<double> robot;               ///< robot mode: the estimate at the frame
  std::vector<double> average;             ///< average baseline (NaN: no modality delivered)
  std::vector<double> maximum;             ///< max baseline (NaN: no modality delivered)
};

/// The robot mode on a configuration of the experiment: FusionParameters::robotDefaults() with the
/// window, the prior, epsilon and theta of `thesis` (the robot-only parameters keep their defaults).
FusionParameters robotParametersFor(const FusionParameters& thesis);

/// Runs one FusionCore in thesis mode per process noise value q (`base` gives window, prior, epsilon,
/// threshold) and one in robot mode (robotParametersFor(base)) on modality 1 ("modality1", index 0)
/// and the simulated modality ("simulated", index 1), frame t at t / kFrameRate s: at every frame the
/// scores are added, then step(). A NaN score is not added in thesis mode (the thesis: missing) and is
/// a "not detected" message in robot mode (a score of 0, docs/method.md section 8). The baselines
/// are those of the first thesis core. std::invalid_argument on unequal lengths or no q.
RunTrace runMethods(const FusionParameters& base, const std::vector<double>& process_noises,
                    const std::vector<double>& modality1, const std::vector<double>& simulated);

// ---- The whole evaluation -------------------------------------------------------------------------

/// A configuration of the experiment (everything but the seed and the method).
struct Configuration
{
  Condition condition;
  double threshold = 0.75;
  std::size_t window = 5;
  double prior_mean = 0.5, prior_std = 0.05;
  bool operator==(const Configuration& o) const;
  /// File stem of its trace: "p1_llhh_hhll_theta0.75_W5_prior0.50-0.05".
  std::string stem() const;
};

struct EvaluationOptions
{
  std::string modality1 = "synthetic";   ///< "synthetic" or a score CSV path
  std::size_t stable_from = 300;         ///< with a CSV: --modality1-stable-from
  bool stable_from_given = false;
  SyntheticModality1 synthetic;
  bool synthetic_given = false;          ///< --synthetic-stable-std given
  std::size_t seeds = 20;                ///< seeds first_seed .. first_seed + seeds - 1
  std::uint64_t first_seed = 1;
  double process_noise = 1e-6;           ///< q of the method with process noise
  std::vector<double> sweep = { 0.0, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3 };
  double epsilon = 1e-6;
  bool grid = true;                      ///< false: only the rows of Table 2
  std::size_t scenario_seeds = 20;       ///< seeds of the robot scenario suite (0: not run)
  std::string data_dir;                  ///< the thesis' data files ("": defaultDataDirectory())
  std::string csv;                       ///< --csv FILE
  std::string scenario_csv;              ///< --scenario-csv FILE
  std::string traces;                    ///< --traces DIR
  bool help = false;
};

/// The results of one configuration.
struct ConfigurationResult
{
  Configuration configuration;
  std::size_t positives = 0;             ///< ground-truth positive frames (the same for every seed)
  std::vector<Summary> fused;            ///< thesis mode, per value of Evaluation::process_noises
  Summary robot;                         ///< robot mode
  Summary average, maximum;
};

struct Evaluation
{
  EvaluationOptions options;
  ThesisData thesis;                     ///< the thesis' Table 2 and claims, as read
  std::vector<double> process_noises;    ///< 0, then q, then the sweep (duplicates removed)
  std::vector<ConfigurationResult> results;  ///< the grid, then Table 2 rows outside it
  std::size_t clamped_modality1 = 0;     ///< modality 1 scores outside [0, 1] (CSV), first seed
  std::size_t ignored_rows = 0;          ///< CSV rows at frames >= 560
  ScenarioEvaluation scenarios;          ///< the robot scenario suite
  /// Index in `results`, or results.size().
  std::size_t find(const Configuration& c) const;
  /// Index in process_noises of a q (process_noises.size() when absent).
  std::size_t noiseIndex(double q) const;
};

/// The grid: p in {1, 2} x every readable condition of Table 2 x theta {0.65, 0.75, 0.85}
/// x W {5, 10} x prior {(0.5, 0.05), (0.2, 0.05), (0.6, 0.05)}.
std::vector<Configuration> evaluationGrid(const ThesisTable& table);
/// The configuration of a readable Table 2 row.
Configuration configurationOf(const ThesisRow& row);
/// The thesis-mode parameters of a configuration (FusionParameters::thesisDefaults() otherwise).
FusionParameters parametersOf(const Configuration& c, double epsilon);
/// Modality 1 of a seed: the synthetic trace, or the CSV the options name (the same for every seed).
Modality1Trace modality1Of(const EvaluationOptions& options, std::uint64_t seed, std::size_t* ignored = nullptr);

/// Reads the thesis' data (options.data_dir), runs every configuration (the grid and the Table 2 rows
/// outside it, or only the latter) for every seed and the scenario suite; std::runtime_error when an
/// input cannot be read.
Evaluation evaluate(const EvaluationOptions& options);

}  // namespace reliability_fusion
