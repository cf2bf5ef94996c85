// The thesis' experiment (docs/method.md section 7), reproduced on the fusion core: the simulated
// modality, modality 1 (synthetic or read from a score CSV), the per-frame ground truth, the
// method (q = 0 and with process noise) against the average and max baselines, the metrics, and
// the thesis' Table 2 as it can be read from thesis.txt. ROS-free: standard library only.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "reliability_fusion/fusion/fusion_parameters.h"
#include "reliability_fusion/simulation/seeded_random.h"

namespace reliability_fusion
{

constexpr std::size_t kExperimentFrames = 560;  ///< N of the thesis (Table 1)
constexpr std::size_t kPhaseFrames = 140;       ///< four phases of 140 frames
constexpr std::size_t kPhases = 4;
constexpr double kFrameRate = 15.0;            ///< frames per second: frame t is stamped t / 15 s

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
/// the stable part).
Modality1Trace syntheticModality1(const SyntheticModality1& shape, std::uint64_t seed,
                                  std::size_t frames = kExperimentFrames);

/// Reads a score CSV as written by `score_video`: a header naming at least the columns frame,
/// detected and score (any order; others such as x,y,width,height are ignored), then one row per
/// frame. detected is 0 or 1; a row with detected = 0 is a missing frame, as is a frame without a
/// row. Frames are numbered from 0; frames >= `frames` are ignored (counted in `ignored`).
/// Throws std::runtime_error "line N: ..." on a malformed row, a duplicate frame, or a detected
/// row whose score is not a finite number.
Modality1Trace readModality1Csv(std::istream& in, std::size_t stable_from, std::size_t frames = kExperimentFrames,
                                std::size_t* ignored = nullptr);

// ---- Ground truth and metrics -------------------------------------------------------------------

/// Per-frame ground truth (docs/method.md section 7): frame t is positive when the simulated modality
/// is in a phase with sigma = l and mu >= theta, or t >= stable_from (modality 1 stable and high).
std::vector<bool> groundTruth(const Condition& condition, double threshold, std::size_t stable_from,
                              std::size_t frames = kExperimentFrames);

/// R(T) of a score series: score >= theta; a missing score (NaN) decides 0.
std::vector<bool> decide(const std::vector<double>& scores, double threshold);

struct Confusion
{
  std::size_t tp = 0, fp = 0, tn = 0, fn = 0;
  std::size_t total() const { return tp + fp + tn + fn; }
};
/// Counts decisions against the truth (equal lengths, std::invalid_argument otherwise).
Confusion confusion(const std::vector<bool>& decisions, const std::vector<bool>& truth);

/// Eqs. 13-16. Every ratio with a zero denominator is 0 (the thesis' convention for precision,
/// applied to all four): precision 0 when nothing was detected, recall 0 when there is no positive
/// frame, specificity 0 when there is no negative frame, accuracy 0 for an empty run.
struct Metrics
{
  double accuracy = 0.0, precision = 0.0, recall = 0.0, specificity = 0.0;
};
Metrics metricsOf(const Confusion& c);

/// Mean and spread over seeds: `std` is the sample standard deviation (n - 1; 0 for one run);
/// the confusion counts are means.
struct Summary
{
  Metrics mean, std;
  double tp = 0.0, fp = 0.0, tn = 0.0, fn = 0.0;
  std::size_t runs = 0;
};
Summary summarize(const std::vector<Confusion>& runs);

// ---- One run: every method on identical inputs ----------------------------------------------------

/// Per-frame scores of all methods of one run.
struct RunTrace
{
  std::vector<std::vector<double>> fused;  ///< I(T) per process noise value (in the order given)
  std::vector<double> average;             ///< average baseline (NaN: no modality delivered)
  std::vector<double> maximum;             ///< max baseline (NaN: no modality delivered)
};
/// Runs one FusionCore per process noise value q (`base` gives window, prior, epsilon, threshold) on
/// modality 1 ("modality1", index 0) and the simulated modality ("simulated", index 1): at every
/// frame the present scores are added (a NaN score is not added), then step(). The baselines are
/// those of the first core's FusionResult. std::invalid_argument on unequal lengths or no q.
RunTrace runMethods(const FusionParameters& base, const std::vector<double>& process_noises,
                    const std::vector<double>& modality1, const std::vector<double>& simulated);

// ---- The thesis' Table 2 as read from thesis.txt ------------------------------------------------

/// A cell of the thesis' table: the value as read; `raw` is the text of thesis.txt when it is
/// garbled (empty otherwise).
struct ThesisCell
{
  double value = 0.0;
  std::string raw;
  bool garbled() const { return !raw.empty(); }
};

struct ThesisRow
{
  int number = 0;              ///< 1..20, top to bottom
  bool readable = false;       ///< every parameter known: the row is reproduced
  Condition condition;         ///< means empty when not readable
  double threshold = 0.75;
  double prior_mean = 0.5, prior_std = 0.05;
  std::size_t window = 5;
  std::string raw_means;       ///< the mu_s cell of thesis.txt ("" when empty)
  std::string raw_window;      ///< the W cell of thesis.txt
  std::string reading;         ///< how p, mu_s and W were read
  std::array<ThesisCell, 12> cells;  ///< Ours Acc Prec Rec Spec, Average (4), Max (4)
};
/// The 20 rows of the thesis' Table 2 (thesis.txt around line 350).
const std::vector<ThesisRow>& thesisTable2();

/// Whether four printed metrics (Acc, Prec, Rec, Spec, rounded) can come from one confusion matrix
/// of `frames` frames: searched over every number of positive frames P and integer TP, TN, with each
/// ratio (conventions of metricsOf) within `tolerance` of the printed value.
struct ConsistencyCheck
{
  bool consistent = false;           ///< some P works
  std::size_t min_positives = 0;     ///< the smallest and largest such P (valid when consistent)
  std::size_t max_positives = 0;
  bool consistent_with_truth = false;  ///< P = the positives of the specification's ground truth works
};
ConsistencyCheck checkConsistency(const std::array<double, 4>& printed, std::size_t frames,
                                  std::size_t truth_positives, double tolerance);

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
  std::string csv;                       ///< --csv FILE
  std::string traces;                    ///< --traces DIR
  bool help = false;
};

/// The results of one configuration.
struct ConfigurationResult
{
  Configuration configuration;
  std::size_t positives = 0;             ///< ground-truth positive frames (the same for every seed)
  std::vector<Summary> fused;            ///< per value of Evaluation::process_noises
  Summary average, maximum;
};

struct Evaluation
{
  EvaluationOptions options;
  std::vector<double> process_noises;    ///< 0, then q, then the sweep (duplicates removed)
  std::vector<ConfigurationResult> results;  ///< the grid, then Table 2 rows outside it
  std::size_t clamped_modality1 = 0;     ///< modality 1 scores outside [0, 1] (CSV), first seed
  std::size_t ignored_rows = 0;          ///< CSV rows at frames >= 560
  /// Index in `results`, or results.size().
  std::size_t find(const Configuration& c) const;
  /// Index in process_noises of a q (process_noises.size() when absent).
  std::size_t noiseIndex(double q) const;
};

/// The grid of issue 7: p in {1, 2} x every readable condition of Table 2 x theta {0.65, 0.75, 0.85}
/// x W {5, 10} x prior {(0.5, 0.05), (0.2, 0.05), (0.6, 0.05)}.
std::vector<Configuration> evaluationGrid();
/// The configuration of a readable Table 2 row.
Configuration configurationOf(const ThesisRow& row);

/// Runs every configuration (the grid and the Table 2 rows outside it, or only the latter) for every
/// seed; reads the CSV of modality 1 when the options name one (std::runtime_error when it cannot).
Evaluation evaluate(const EvaluationOptions& options);

/// Markdown on `out`: sections delimited by "<!-- begin NAME -->" / "<!-- end NAME -->" with NAME
/// configuration, thesis_reading, table2, table2_q, claims, sweep, grid.
void writeMarkdown(const Evaluation& evaluation, std::ostream& out);
/// One CSV with every result (long format, one row per configuration and method).
void writeCsv(const Evaluation& evaluation, std::ostream& out);
/// Writes one trace CSV per configuration (first seed) and index.csv to `directory`.
void writeTraces(const Evaluation& evaluation, const std::string& directory);

/// Parses `evaluate [options]`; std::invalid_argument with a one-line message on a bad option.
EvaluationOptions parseEvaluateArguments(const std::vector<std::string>& args);
std::string evaluateUsage();
/// The `evaluate` program: returns the exit status (0 ok, 2 bad usage or input).
int evaluateMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace reliability_fusion
