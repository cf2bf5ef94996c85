// The colour map of the reliability markers (issue 6). ROS-free.
//
//   GREEN  reliable detection: the fused score is at or above the threshold and its standard
//          deviation (sqrt of FusedScore.variance) is at most reliable_std
//   AMBER  uncertain: fresh data, but below the threshold or too uncertain
//   RED    unreliable or stale: no modality present (the prior alone)
// Per modality: GREEN present with a window std <= reliable_std, AMBER present but noisier,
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
  double reliable_std = 0.05;
  std::array<float, 3> green{ 0.1f, 0.8f, 0.2f };
  std::array<float, 3> amber{ 1.0f, 0.65f, 0.0f };
  std::array<float, 3> red{ 0.9f, 0.1f, 0.1f };
  float min_alpha = 0.25f;
};

/// The fused person's reliability.
Reliability fusedReliability(double fused, double variance, double threshold, unsigned num_present,
                             const ColourMap& map);
/// One modality's reliability (`variance` = its window variance, NaN when not present).
Reliability modalityReliability(bool present, double variance, const ColourMap& map);
/// RGBA of a reliability; age / timeout in [0, 1] fades the alpha (age < 0: no fading).
std::array<float, 4> colourOf(Reliability r, double age, double timeout, const ColourMap& map);

}  // namespace reliability_fusion
