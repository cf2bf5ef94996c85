// One modality's inputs to the fusion: score hygiene, the stamp rules, the window, the scores not
// yet fused and the newest position (docs/method.md sections 1 and 6). ROS-free: std + Eigen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reliability_fusion/fusion/windowed_statistics.h"

namespace reliability_fusion
{

/// One scorer verdict, as the ModalityScore message carries it.
struct ScoreInput
{
  double stamp = 0.0;        ///< sensor time (s)
  bool detected = true;      ///< false: the scorer looked and saw nobody
  double score = 0.0;        ///< in [0, 1] (clamped), NaN and infinities rejected
  bool has_position = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< in the fused output's frame
};

/// What happened to a score given to FusionCore::addScore().
enum class InputStatus
{
  Accepted,            ///< in [0, 1], queued for the next step
  Clamped,             ///< outside [0, 1]: clamped and queued
  NotDetected,         ///< detected == false: queued as 0 (no_detection zero) or only keeps the modality fresh
  RejectedNonFinite,   ///< NaN or infinite score: not stored
  RejectedFuture,      ///< stamped further in the future than the tolerance: not stored
  RejectedOutOfOrder,  ///< older than the modality's newest score: not stored
  UnknownModality      ///< index out of range
};

/// True for the statuses that stored nothing.
bool isRejected(InputStatus status);

/// Clamps a score to [0, 1]; false (score unchanged) for NaN and infinities. `clamped` says
/// whether it was outside [0, 1].
bool sanitizeScore(double& score, bool& clamped);

/// Counters since construction (never reset, so that diagnostics show the whole history).
struct ModalityCounters
{
  std::uint64_t accepted = 0;
  std::uint64_t rejected_nonfinite = 0;
  std::uint64_t rejected_future = 0;
  std::uint64_t out_of_order = 0;
  std::uint64_t clamped = 0;
  std::uint64_t not_detected = 0;
  std::uint64_t bad_positions = 0;  ///< non-finite positions (the score itself is kept)
};

/// A score waiting for the next fusion step.
struct PendingScore
{
  double stamp = 0.0;
  double score = 0.0;
};

class ModalityChannel
{
public:
  ModalityChannel(std::string name, std::size_t window, double epsilon);

  const std::string& name() const { return name_; }

  /// Applies the hygiene and stamp rules and queues the score. `future_tolerance`: how far after
  /// `now` a stamp may be; `not_detected_is_zero`: a detected == false message queues a 0.
  InputStatus add(const ScoreInput& input, double now, double future_tolerance, bool not_detected_is_zero);

  /// A score (or a not-detected message) no older than `timeout` seconds at `now`.
  bool fresh(double now, double timeout) const;
  /// Seconds since the newest stamp; -1 before the first message.
  double age(double now) const;
  bool hasNewest() const { return has_newest_; }
  double newestStamp() const { return newest_stamp_; }

  /// The queued scores, oldest first, until clearPending().
  const std::vector<PendingScore>& pending() const { return pending_; }
  std::size_t pendingCount() const { return pending_.size(); }
  /// Empties the queue (keeping its memory).
  void clearPending() { pending_.clear(); }

  WindowedStatistics& window() { return window_; }
  const WindowedStatistics& window() const { return window_; }

  /// The position of the newest message (none when it was not detected or had no finite position).
  bool hasPosition() const { return has_position_; }
  const Eigen::Vector3d& position() const { return position_; }

  const ModalityCounters& counters() const { return counters_; }

  /// Forgets the window, the queue, the newest stamp and the position (counters stay).
  void reset();
  /// Changes the window size (keeps the newest samples) or epsilon.
  void setWindow(std::size_t window, double epsilon);

private:
  std::string name_;
  WindowedStatistics window_;
  std::vector<PendingScore> pending_;
  bool has_newest_ = false;
  double newest_stamp_ = 0.0;
  bool has_position_ = false;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  ModalityCounters counters_;
};

}  // namespace reliability_fusion
