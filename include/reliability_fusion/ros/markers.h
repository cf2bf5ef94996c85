// FusedScore -> rviz markers: the conversion behind ReliabilityMarkersNodelet.
#pragma once

#include <visualization_msgs/MarkerArray.h>

#include "reliability_fusion/FusedScore.h"
#include "reliability_fusion/visualization/reliability_colour.h"

namespace reliability_fusion
{

struct MarkerStyle
{
  double timeout = 0.5;    ///< s: data older than this is stale (red), and the alpha has faded to its minimum
  double lifetime = 0.5;   ///< s: every marker expires unless renewed
  double body_height = 1.75, body_radius = 0.25, head_radius = 0.12, modality_radius = 0.15;
  ColourMap map;
};

/// The markers of one FusedScore: namespace "person" (0 body, 1 head, 2 label) at the fused position,
/// coloured by fusedReliability(); namespace "modalities" (one sphere per modality at its position,
/// coloured by modalityReliability(); left out while the modality has no new score at this step but
/// its data is fresh, so that it keeps its last colour). `gone`: the person has had no position for longer than the
/// timeout: DELETE actions instead of leaving the markers to expire.
visualization_msgs::MarkerArray toMarkers(const FusedScore& f, const MarkerStyle& style, bool gone);

}  // namespace reliability_fusion
