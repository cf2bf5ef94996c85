// Parameters of the reliability-weighted fusion, both modes (docs/method.md sections 1-4, 6, 8).
// ROS-free: standard library only.
#pragma once

#include <cstddef>
#include <string>

#include "reliability_fusion/common/parameter_error.h"
#include "reliability_fusion/fusion/levels.h"

namespace reliability_fusion
{

/// Largest window accepted (memory: 8 bytes per stored sample and modality).
constexpr std::size_t kMaxWindow = 1000000;

/// Which estimator turns the windows into the fused score.
enum class FusionMode
{
  Thesis,  ///< eqs. 7-11 exactly: a static state whose prior only gains precision (section 2-3, 6)
  Robot    ///< the same weighting on a state that changes: a 1-D Kalman filter (section 8)
};

/// How a score message with detected == false enters the fusion.
enum class NoDetection
{
  Auto,     ///< Missing in thesis mode, Zero in robot mode
  Missing,  ///< the modality is alive but delivers no score (the thesis)
  Zero      ///< the message is a score of 0: evidence that nobody is there
};

std::string toString(FusionMode mode);
std::string toString(NoDetection policy);
/// Parses "thesis" / "robot"; false on anything else.
bool parseFusionMode(const std::string& text, FusionMode& mode);
/// Parses "auto" / "missing" / "zero"; false on anything else.
bool parseNoDetection(const std::string& text, NoDetection& policy);
/// Parses "slow" / "brake" (the only allowed blind levels); false on anything else.
bool parseBlindLevel(const std::string& text, Level& level);

struct FusionParameters
{
  FusionMode mode = FusionMode::Thesis;
  std::size_t window = 5;          ///< W: samples per modality window, in [2, 1e6]
  double prior_mean = 0.5;         ///< mu_p at start (and after a reset), in [0, 1]
  double prior_std = 0.05;         ///< sigma_p at start (and after a reset), in [1e-6, 10]
  double epsilon = 1e-6;           ///< added to every window variance, in [1e-12, 1]
  double threshold = 0.75;         ///< theta of eq. 12, in [0, 1]
  double slow_threshold = 0.3;     ///< graded level "slow down", in [0, 1]
  double brake_threshold = 0.7;    ///< graded level "brake", in [slow_threshold, 1]
  double timeout = 0.5;            ///< s: a modality whose newest score is older is stale, in (0, 3600]
  NoDetection no_detection = NoDetection::Auto;

  // Thesis mode only.
  double process_noise = 0.0;      ///< q: added to the prior variance before each step, in [0, 1] (0 = thesis)

  // Robot mode only.
  double process_noise_rate = 0.5;    ///< score variance per second added to the estimate, in [1e-4, 100]
  double jump_gate = 2.5;             ///< a score this many innovation stds away is a change of the scene, in [0, 10] (0: off)
  double variance_floor = 0.005;      ///< lower bound of a modality's measurement variance, in [1e-4, 0.25]
  double clear_confidence = 2.0;      ///< z: CLEAR needs mean + z * std < slow_threshold, in [0, 10]
  Level blind_level = Level::Slow;    ///< the level while every modality is stale: Slow or Brake

  /// The thesis' defaults (window 5, prior 0.5 / 0.05): `replay` and `evaluate`.
  static FusionParameters thesisDefaults();
  /// The recommended robot defaults (window 12, prior 0.5 / 0.5): the nodelets and launch files.
  static FusionParameters robotDefaults();
  /// The defaults of a mode.
  static FusionParameters defaults(FusionMode mode);

  /// A detected == false message counts as a score of 0 (resolves NoDetection::Auto).
  bool notDetectedIsZero() const;

  /// Throws std::invalid_argument naming the first bad parameter and its allowed range.
  void validate() const;
};

}  // namespace reliability_fusion
