// The graded response of the fused score for a robot's speed controller (docs/method.md
// section 4, thesis section 4.4) and the robot mode's uncertainty-aware rule (section 8).
// ROS-free: standard library only.
#pragma once

#include <cstdint>
#include <string>

namespace reliability_fusion
{

/// Graded response for a robot controller (FusedScore.level uses the same numbers).
enum class Level : std::uint8_t
{
  Clear = 0,  ///< nobody near: drive on
  Slow = 1,   ///< slow down
  Brake = 2   ///< brake
};

/// "clear", "slow" or "brake".
std::string toString(Level level);

/// Thesis mode: CLEAR below slow_threshold, SLOW below brake_threshold, BRAKE at or above it.
Level levelOf(double fused, double slow_threshold, double brake_threshold);

/// Robot mode (docs/method.md section 8.5):
/// - BRAKE when mean >= brake_threshold;
/// - CLEAR only when the estimate is confidently below the slow threshold,
///   mean + confidence * sqrt(variance) < slow_threshold, and at least one modality is fresh;
/// - when no modality is fresh (every sensor silent or stale) at least `blind_level`;
/// - SLOW otherwise.
Level robotLevelOf(double mean, double variance, bool any_fresh, double slow_threshold, double brake_threshold,
                   double confidence, Level blind_level);

}  // namespace reliability_fusion
