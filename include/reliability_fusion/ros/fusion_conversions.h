// Conversions between the fusion core's types and the package's messages (ModalityScore in,
// FusedScore out), in one place.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reliability_fusion/FusedScore.h"
#include "reliability_fusion/ModalityScore.h"
#include "reliability_fusion/fusion/fusion_core.h"

namespace reliability_fusion
{

/// The core's input from a message: its stamp (`stamp`, seconds), detected, score; the position
/// is set by the caller (after tf2).
ScoreInput toScoreInput(const ModalityScore& msg, double stamp);

/// Counters of one modality that only the ROS side sees, added to the core's in the message.
struct RosInputCounters
{
  std::uint64_t rejected_name = 0;  ///< messages whose `modality` field did not match the topic
};

/// The FusedScore of a step: every field of the result, the modality states in the core's order.
FusedScore::Ptr toMessage(const FusionResult& result, const FusionCore& core, const std::string& frame_id,
                          const std::vector<RosInputCounters>& ros_counters);

}  // namespace reliability_fusion
