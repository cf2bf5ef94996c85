// Parameters of the reliability-weighted fusion (method.md sections 1-4). ROS-free.
#pragma once

#include <cstddef>
#include <string>

namespace reliability_fusion
{

/// Largest window accepted (memory: 8 bytes per sample and modality).
constexpr std::size_t kMaxWindow = 1000000;

struct FusionParameters
{
  std::size_t window = 5;        ///< W: samples per modality window, in [2, 1e6]
  double prior_mean = 0.5;       ///< mu_p at start (and after a reset), in [0, 1]
  double prior_std = 0.05;       ///< sigma_p at start (and after a reset), in [1e-6, 10]
  double epsilon = 1e-6;         ///< added to every window variance, in [1e-12, 1]
  double process_noise = 0.0;    ///< q: added to the prior variance before each step, in [0, 1] (0 = thesis)
  double threshold = 0.75;       ///< theta of eq. 12, in [0, 1]
  double slow_threshold = 0.3;   ///< graded level "slow down", in [0, 1]
  double brake_threshold = 0.7;  ///< graded level "brake", in [slow_threshold, 1]

  /// Throws std::invalid_argument naming the first bad parameter and its allowed range.
  void validate() const;
};

/// "NAME = VALUE is out of range: NAME must be RANGE" (the format of every parameter error).
std::string parameterError(const std::string& name, const std::string& value, const std::string& range);
std::string parameterError(const std::string& name, double value, const std::string& range);

}  // namespace reliability_fusion
