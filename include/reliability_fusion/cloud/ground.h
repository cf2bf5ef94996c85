// Ground estimation of the point-cloud scorer: the plane that defines "up", the heights above the
// ground, and the ground-plane axes (forward, left) used by clustering, features and tracking.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reliability_fusion/cloud/cloud_parameters.h"

namespace reliability_fusion
{

/// The ground in the work frame (the input frame, or the base frame given by a transform).
struct GroundFrame
{
  bool found = false;
  bool fallback = false;                           ///< the floor came from the lowest points
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();   ///< unit normal of the ground, pointing up
  float offset = 0.0f;                             ///< height above the ground = up.q + offset
  Eigen::Vector3f forward = Eigen::Vector3f::UnitX();  ///< the sensor's forward axis on the ground plane
  Eigen::Vector3f left = Eigen::Vector3f::UnitY();     ///< up x forward

  float height(const Eigen::Vector3f& q) const { return up.dot(q) + offset; }
};

/// Finds the ground in `cloud` (work frame; `origin` = the sensor there): with a transform and
/// ground_method "height_band" the plane z = ground_z; else a RANSAC plane near the up axis
/// (retried on up to three planes: the ground has the sensor above it and almost nothing below);
/// without a transform and without a plane, the ground_fallback_percentile of the heights.
GroundFrame findGround(const std::vector<Eigen::Vector3f>& cloud, const Eigen::Vector3f& origin,
                       const Eigen::Isometry3f& to_work, bool has_transform, const CloudScorerParameters& p);

/// The RANSAC step alone: the first plausible ground plane among up to three planes near `axis`.
/// Sets found, up, offset of `ground` and returns true when one is found.
bool ransacGround(const std::vector<Eigen::Vector3f>& sample, const Eigen::Vector3f& origin,
                  const Eigen::Vector3f& axis, const CloudScorerParameters& p, GroundFrame& ground);

/// The ground as a plane in the input frame: (n, d) with n.q + d = height, n unit and up.
Eigen::Vector4f groundInInputFrame(const GroundFrame& ground, const Eigen::Isometry3f& to_work);

}  // namespace reliability_fusion
