// Reliability-weighted fusion of person scores (docs/method.md): the ROS-free core that owns the
// whole data path. Scores go in with their stamps and positions (addScore), one step(now) comes out
// with the fused score, the weights, the level, the baselines and the fused position. The same class
// runs in the nodelet, in `replay` and in `evaluate`. ROS-free: standard library and Eigen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "reliability_fusion/fusion/estimators.h"
#include "reliability_fusion/fusion/fusion_parameters.h"
#include "reliability_fusion/fusion/levels.h"
#include "reliability_fusion/fusion/modality_channel.h"

namespace reliability_fusion
{

/// One modality at one fusion step.
struct ModalityResult
{
  bool present = false;    ///< used at this step (thesis: new scores, fresh, >= 2 samples; robot: fresh)
  bool delivered = false;  ///< thesis: new scores since the previous step and fresh; robot: = present
  bool stale = true;       ///< no score within the timeout
  double latest = std::numeric_limits<double>::quiet_NaN();    ///< newest sample in the window
  double mean = std::numeric_limits<double>::quiet_NaN();      ///< window mean mu_m (NaN when not present)
  double variance = std::numeric_limits<double>::quiet_NaN();  ///< thesis: sigma2_m; robot: R_m (NaN when not present)
  double weight = 0.0;     ///< its share of the precision at this step (0 when not present)
  double age = -1.0;       ///< seconds since its newest message (-1 before the first)
  std::size_t window_fill = 0;  ///< samples in the window
  std::size_t new_samples = 0;  ///< scores that entered the window at this step
  bool has_position = false;    ///< the position of its newest score, when fresh
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// The outcome of one fusion step.
struct FusionResult
{
  FusionMode mode = FusionMode::Thesis;
  std::uint64_t step = 0;        ///< steps since construction or the last reset (1 = first)
  double stamp = 0.0;            ///< the `now` of the step
  double fused = 0.0;            ///< thesis: I(T) (eq. 9); robot: the filter's mean at `now`
  double variance = 0.0;         ///< thesis: 1 / denominator (eq. 11); robot: the variance at `now`
  double posterior_variance = 0.0;  ///< robot: the variance right after the newest score; thesis: = variance
  double prior_mean = 0.0;       ///< the estimate that entered this step (thesis: mu_p(T))
  double prior_variance = 0.0;   ///< its variance (thesis: sigma2_p(T), q included; robot: predicted to now)
  double prior_weight = 1.0;     ///< its share of the precision
  double upper_bound = std::numeric_limits<double>::quiet_NaN();  ///< robot: mean + z std (the CLEAR test)
  bool detected = false;         ///< eq. 12: fused >= threshold
  Level level = Level::Clear;
  bool blind = true;             ///< every modality stale
  bool time_jump = false;        ///< the clock went backwards before this step: everything was reset
  double average = std::numeric_limits<double>::quiet_NaN();  ///< mean of the latest scores used
  double maximum = std::numeric_limits<double>::quiet_NaN();  ///< max of the latest scores used
  std::size_t num_present = 0;
  bool has_position = false;     ///< reliability-weighted mean of the present modalities' positions
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::vector<ModalityResult> modalities;  ///< in the order of FusionCore::names()
};

class FusionCore
{
public:
  /// @param names one or more distinct, non-empty modality names
  /// Throws std::invalid_argument on a bad parameter (FusionParameters::validate) or names.
  FusionCore(const FusionParameters& parameters, const std::vector<std::string>& names);

  const std::vector<std::string>& names() const { return names_; }
  std::size_t size() const { return names_.size(); }
  /// Index of a modality, or size() when unknown.
  std::size_t indexOf(const std::string& name) const;

  /// Hands one score of modality `m` to the fusion at time `now` (the clock of step()). The score
  /// enters the estimate at the next step, once. A `now` earlier than the previous one is a clock
  /// jump: everything is reset first (timeJumps() counts it).
  InputStatus addScore(std::size_t m, const ScoreInput& input, double now);

  /// One fusion step at time `now` (seconds, the same clock as the stamps).
  FusionResult step(double now);

  /// Forgets the windows, the queued scores and the stamps, and restarts the estimate.
  void reset();

  /// Applies new parameters (validated first; on error nothing changes). A new window size keeps
  /// the newest samples; a new mode, prior mean or prior std restarts the estimate.
  void setParameters(const FusionParameters& parameters);
  const FusionParameters& parameters() const { return parameters_; }

  const ModalityChannel& channel(std::size_t m) const { return channels_.at(m); }
  const WindowedStatistics& window(std::size_t m) const { return channels_.at(m).window(); }
  /// The estimate the next step starts from (thesis: the prior mu_p, sigma2_p).
  Estimate estimate() const;
  std::uint64_t stepCount() const { return steps_; }
  std::uint64_t timeJumps() const { return time_jumps_; }
  /// Steps whose result was not finite (the estimate was restarted and the step reported BRAKE).
  std::uint64_t numericalResets() const { return numerical_resets_; }

private:
  Estimate initialEstimate() const;
  bool checkClock(double now);
  void stepThesis(double now, FusionResult& result);
  void stepRobot(double now, FusionResult& result);
  void fillModalities(double now, FusionResult& result) const;
  void finish(FusionResult& result) const;

  FusionParameters parameters_;
  std::vector<std::string> names_;
  std::vector<ModalityChannel> channels_;
  std::vector<std::tuple<double, std::size_t, double>> queued_;  ///< robot step: scores in stamp order
  ThesisEstimator thesis_;
  RobotEstimator robot_;
  bool has_clock_ = false;
  double clock_ = 0.0;
  bool pending_time_jump_ = false;
  std::uint64_t steps_ = 0;
  std::uint64_t time_jumps_ = 0;
  std::uint64_t numerical_resets_ = 0;
};

}  // namespace reliability_fusion
