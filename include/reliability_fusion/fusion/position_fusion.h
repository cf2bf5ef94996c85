// Reliability-weighted person position (the fused position of FusedScore). ROS-free: Eigen only.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace reliability_fusion
{

/// One modality's reported person position and its fusion weight at this step.
struct WeightedPosition
{
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double weight = 0.0;
};

/// The weight-averaged position of the entries with a positive, finite weight and a finite
/// position; the weights are renormalised over those entries. Empty when there is none.
std::optional<Eigen::Vector3d> fusePositions(const std::vector<WeightedPosition>& positions);

}  // namespace reliability_fusion
