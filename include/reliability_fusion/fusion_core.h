// Reliability-weighted fusion of person scores with a persistent prior
// (method.md sections 1-5, thesis eqs. 5-12). ROS-free: standard library only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "reliability_fusion/fusion_parameters.h"
#include "reliability_fusion/windowed_statistics.h"

namespace reliability_fusion
{

/// Graded response for a robot controller (thesis section 4.4).
enum class Level : std::uint8_t
{
  Clear = 0,  ///< I < slow_threshold
  Slow = 1,   ///< slow_threshold <= I < brake_threshold
  Brake = 2   ///< I >= brake_threshold
};

/// What happened to a score handed to FusionCore::addScore().
enum class ScoreStatus
{
  Accepted,  ///< in [0, 1], stored
  Clamped,   ///< outside [0, 1], clamped and stored
  Rejected   ///< NaN or infinite, not stored
};

/// One modality at one fusion step.
struct ModalityResult
{
  bool present = false;          ///< used in eq. 7 at this step (delivered and >= 2 samples)
  bool delivered = false;        ///< marked present by the caller (new data, fresh)
  double latest = std::numeric_limits<double>::quiet_NaN();  ///< newest sample (NaN: none yet)
  double mean = std::numeric_limits<double>::quiet_NaN();    ///< mu_m (NaN when not present)
  double variance = std::numeric_limits<double>::quiet_NaN();///< sigma2_m incl. epsilon (NaN when not present)
  double weight = 0.0;           ///< w_m = (1/sigma2_m) / denominator (0 when not present)
  std::size_t window_fill = 0;   ///< samples in the window
  std::size_t new_samples = 0;   ///< samples that entered the window since the previous step
};

/// The outcome of one fusion step T.
struct FusionResult
{
  std::uint64_t step = 0;        ///< steps since construction or the last reset (1 = first)
  double fused = 0.0;            ///< I(T), eq. 9
  double variance = 0.0;         ///< 1 / denominator = sigma2_p(T+1) before process noise, eq. 11
  double prior_mean = 0.0;       ///< mu_p(T) that entered this step
  double prior_variance = 0.0;   ///< sigma2_p(T) that entered this step (process noise included)
  double prior_weight = 1.0;     ///< (1/sigma2_p(T)) / denominator
  bool detected = false;         ///< R(T) = I(T) >= threshold, eq. 12
  Level level = Level::Clear;
  double average = std::numeric_limits<double>::quiet_NaN();  ///< mean of the delivered latest scores
  double maximum = std::numeric_limits<double>::quiet_NaN();  ///< max of the delivered latest scores
  std::size_t num_present = 0;   ///< modalities used in eq. 7
  std::vector<ModalityResult> modalities;  ///< in the order of FusionCore::names()
};

/// Clamps a score to [0, 1]; NaN and infinities are Rejected and leave `score` unchanged.
ScoreStatus sanitizeScore(double& score);

/// Level of a fused score for the given thresholds.
Level levelOf(double fused, double slow_threshold, double brake_threshold);

class FusionCore
{
public:
  /// @param names one or more distinct, non-empty modality names
  /// Throws std::invalid_argument on a bad parameter (see FusionParameters::validate) or names.
  FusionCore(const FusionParameters& parameters, const std::vector<std::string>& names);

  const std::vector<std::string>& names() const { return names_; }
  std::size_t size() const { return names_.size(); }
  /// Index of a modality, or size() when unknown.
  std::size_t indexOf(const std::string& name) const;

  /// Adds a score of modality `m` to its window: clamped to [0, 1]; NaN and infinities rejected.
  /// Each call counts as one new sample for the next step.
  ScoreStatus addScore(std::size_t m, double score);

  /// One fusion step. `delivered[m]` says modality m is present at this step (the caller's timing
  /// rule, method.md section 6); a delivered modality with fewer than 2 samples is missing.
  FusionResult step(const std::vector<bool>& delivered);
  /// One fusion step where a modality is delivered when it received a sample since the last step
  /// (the frame-synchronous setting of the thesis and of `replay`).
  FusionResult step();

  /// Forgets the windows and restarts the prior (time jumped backwards, operator request).
  void reset();
  /// Restarts the prior at (prior_mean, prior_std^2), keeping the windows.
  void resetPrior();

  /// Applies new parameters (validated first; on error nothing changes). A new window size keeps
  /// the newest samples; a new prior mean or std restarts the prior; a new epsilon applies to
  /// every window.
  void setParameters(const FusionParameters& parameters);
  const FusionParameters& parameters() const { return parameters_; }

  double priorMean() const { return prior_mean_; }
  double priorVariance() const { return prior_variance_; }
  const WindowedStatistics& window(std::size_t m) const { return windows_.at(m); }
  std::uint64_t rejectedCount(std::size_t m) const { return rejected_.at(m); }
  std::uint64_t clampedCount(std::size_t m) const { return clamped_.at(m); }
  std::uint64_t stepCount() const { return steps_; }
  /// Steps whose result was not finite (the prior was restarted and the step reported 1 = BRAKE).
  std::uint64_t numericalResets() const { return numerical_resets_; }
  /// Samples added to modality m since the previous step.
  std::size_t newSamples(std::size_t m) const { return new_samples_.at(m); }

private:
  FusionParameters parameters_;
  std::vector<std::string> names_;
  std::vector<WindowedStatistics> windows_;
  std::vector<std::size_t> new_samples_;
  std::vector<std::uint64_t> rejected_;
  std::vector<std::uint64_t> clamped_;
  double prior_mean_ = 0.5;
  double prior_variance_ = 0.0025;
  std::uint64_t steps_ = 0;
  std::uint64_t numerical_resets_ = 0;
};

}  // namespace reliability_fusion
