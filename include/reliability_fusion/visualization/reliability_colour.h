// The colour map of the reliability markers. ROS-free.
//
//   GREEN  reliable detection: the fused score is at or above the threshold and its standard
//          deviation (sqrt of FusedScore.posterior_variance) is at most reliable_std (thesis
//          mode) or robot_reliable_std (robot mode, whose variances never go below the floor)
//   AMBER  uncertain: fresh data, but below the threshold or too uncertain
//   RED    unreliable or stale: no modality present (the prior alone)
// Per modality: GREEN present with a std (sqrt of its variance) <= the mode's threshold, AMBER noisier,
// RED not present. The alpha fades linearly from 1 to min_alpha as the data ages towards the
// fusion timeout.
#pragma once

#include <array>

namespace reliability_fusion
{

enum class Reliability
{
  Reliable,
  Uncertain,
  Unreliable
};

struct ColourMap
{
  double reliable_std = 0.05;        ///< thesis mode
  double robot_reliable_std = 0.1;   ///< robot mode (the variance floor's std is 0.07)
  std::array<float, 3> green{ 0.1f, 0.8f, 0.2f };
  std::array<float, 3> amber{ 1.0f, 0.65f, 0.0f };
  std::array<float, 3> red{ 0.9f, 0.1f, 0.1f };
  float min_alpha = 0.25f;
};

/// The fused person's reliability.
Reliability fusedReliability(double fused, double variance, double threshold, unsigned num_present, bool robot,
                             const ColourMap& map);
/// One modality's reliability (`variance` = its variance, NaN when not present).
Reliability modalityReliability(bool present, double variance, bool robot, const ColourMap& map);
/// RGBA of a reliability; age / timeout in [0, 1] fades the alpha (age < 0: no fading).
std::array<float, 4> colourOf(Reliability r, double age, double timeout, const ColourMap& map);

}  // namespace reliability_fusion
