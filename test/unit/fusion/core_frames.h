// Shared by the FusionCore tests (test_fusion_core.cpp, test_fusion_core_rules.cpp): the thesis
// parameters they start from, and a feeder that stamps scores and steps frame by frame.
#pragma once

#include <cstddef>

#include "reliability_fusion/fusion/fusion_core.h"

namespace core_frames
{

inline reliability_fusion::FusionParameters thesisParameters(std::size_t window = 2)
{
  reliability_fusion::FusionParameters p;  // prior 0.5 / 0.05, eps 1e-6, q 0, theta 0.75
  p.window = window;
  return p;
}
constexpr double kEps = 1e-6;

/// Feeds a core frame by frame: every score of a frame is stamped at the frame's time, the step
/// follows at the same time, and the next frame is 0.1 s later.
class Frames
{
public:
  explicit Frames(reliability_fusion::FusionCore& core) : core_(core) {}
  reliability_fusion::InputStatus add(std::size_t m, double score)
  {
    reliability_fusion::ScoreInput in;
    in.stamp = t_;
    in.score = score;
    return core_.addScore(m, in, t_);
  }
  reliability_fusion::FusionResult step()
  {
    const reliability_fusion::FusionResult r = core_.step(t_);
    t_ += 0.1;
    return r;
  }
  double time() const { return t_; }

private:
  reliability_fusion::FusionCore& core_;
  double t_ = 100.0;
};

}  // namespace core_frames
