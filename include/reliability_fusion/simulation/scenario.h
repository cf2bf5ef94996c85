// The robot-mode scenario suite (docs/method.md section 8, docs/evaluation.md): camera and cloud
// score streams, as real scorers send them, through a scene that changes — nobody, a person
// appears, leaves, every sensor dies, the sensors return seeing nobody, camera false alarms against
// a steady cloud, a noisy camera beside a steady cloud — and the verdict on a fused run of it.
// The core gtest, the rostest and `evaluate` all use it. ROS-free: standard library and Eigen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "reliability_fusion/fusion/levels.h"
#include "reliability_fusion/fusion/modality_channel.h"

namespace reliability_fusion
{

enum class SceneKind
{
  Nobody,          ///< both scorers look and see nobody (detected = false)
  Person,          ///< a person in view of both
  Gone,            ///< the person left: nobody again
  Blind,           ///< no message from any sensor (unplugged, driver crashed)
  Return,          ///< the sensors are back and see nobody
  FalseAlarms,     ///< nobody; the camera raises false alarms in a share of its frames
  NoisyAndSteady   ///< a person; the camera's scores are noisy, the cloud's steady
};

struct ScenarioPhase
{
  std::string name;
  SceneKind kind = SceneKind::Nobody;
  double start = 0.0;  ///< s
  double end = 0.0;    ///< s
};

/// One ModalityScore the scenario sends (modality 0 = camera, 1 = cloud).
struct ScenarioEvent
{
  std::size_t modality = 0;
  ScoreInput input;  ///< input.stamp = sensor time
};

/// The noise of the streams ("realistic": what the package's scorers do on real data, harsher).
struct ScenarioOptions
{
  std::uint64_t seed = 1;
  double camera_rate = 15.0;          ///< Hz
  double cloud_rate = 10.0;           ///< Hz
  double jitter = 0.002;              ///< s, std of each frame period
  double camera_detect = 0.95;        ///< share of frames the camera finds a present person (misses independent)
  double camera_mean = 0.85, camera_std = 0.07;
  double cloud_detect = 0.97;
  double cloud_mean = 0.80, cloud_std = 0.06;
  double false_alarm_share = 0.15;    ///< camera frames with a false alarm in the FalseAlarms phase
  double false_alarm_low = 0.6, false_alarm_high = 0.95;  ///< its score ~ U(low, high)
  double noisy_mean = 0.6, noisy_std = 0.25;    ///< the camera in NoisyAndSteady
  double steady_mean = 0.85, steady_std = 0.03; ///< the cloud in NoisyAndSteady
};

struct Scenario
{
  std::vector<std::string> modalities{ "camera", "cloud" };
  std::vector<ScenarioPhase> phases;
  std::vector<ScenarioEvent> events;  ///< sorted by stamp
  double duration = 0.0;              ///< s

  /// The phase at time t (the last one beyond the end); nullptr before the start.
  const ScenarioPhase* phaseAt(double t) const;
  const ScenarioPhase& phase(SceneKind kind) const;
};

/// The default suite: nobody 0-5 s, person 5-12, gone 12-18, blind 18-22, return 22-27, false alarms
/// 27-37, noisy and steady 37-45. Deterministic for a seed.
Scenario makeRobotScenario(const ScenarioOptions& options = ScenarioOptions());

/// What a fused run reported at one step (from a FusionResult or a FusedScore message).
struct ScenarioStep
{
  double stamp = 0.0;
  double fused = 0.0;
  Level level = Level::Slow;
  std::vector<double> weights;  ///< per modality, in the scenario's order
};

/// The targets of the robot mode (the robot-mode issue) and what a run achieved. Times are in
/// seconds from the phase's start; infinity when it never happened.
struct ScenarioVerdict
{
  double nobody_clear_share = 0.0;   ///< Nobody (after 1 s): CLEAR steps / steps
  double onset = 0.0;                ///< Person: first BRAKE
  double person_brake_share = 0.0;   ///< Person (after 1 s): BRAKE steps / steps
  double gone_clear = 0.0;           ///< Gone: CLEAR from then on to the phase's end
  double blind_not_clear = 0.0;      ///< Blind: not CLEAR from then on to the phase's end
  double return_clear = 0.0;         ///< Return: CLEAR from then on to the phase's end
  double false_brake_share = 0.0;    ///< FalseAlarms: BRAKE steps / steps
  double steady_weight_share = 0.0;  ///< NoisyAndSteady (after 3 s): steps where w_cloud > w_camera
  std::size_t steps = 0;

  /// The targets: nobody => CLEAR (every step after 1 s), BRAKE within 0.5 s, CLEAR within 1.5 s
  /// after the person left, not CLEAR within 1 s of going blind, CLEAR again within 1.5 s of the
  /// return, false BRAKE in under 10% of the steps, the steady modality's weight above the noisy
  /// one's at every step.
  bool meetsTargets() const;
  /// One line per target: "onset 0.267 s (target <= 0.5 s): ok".
  std::string describe() const;
};

ScenarioVerdict judgeScenario(const Scenario& scenario, const std::vector<ScenarioStep>& steps);

}  // namespace reliability_fusion
