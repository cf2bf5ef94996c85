// Ground estimation of the point-cloud scorer: the plane that defines "up", the heights above the
// ground, and the ground-plane axes (forward, left) used by clustering, features and tracking.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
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
  /// on the ground plane: the base frame's x (with a transform: the robot's forward), else the
  /// sensor's forward axis (x; z in an optical frame)
  Eigen::Vector3f forward = Eigen::Vector3f::UnitX();
  Eigen::Vector3f left = Eigen::Vector3f::UnitY();     ///< up x forward
  /// The local ground (a street is not a plane): its height above the plane per cell of a grid of
  /// `cell` metres on the ground plane, centred on `origin` (the sensor), (2 half + 1)^2 cells
  /// indexed [left][forward]; empty: the plane alone.
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  float cell = 0.0f;
  int half = 0;
  std::vector<float> local;

  float planeHeight(const Eigen::Vector3f& q) const { return up.dot(q) + offset; }
  /// Index into `local` of the cell under q (clamped to the grid's border).
  int cellIndex(const Eigen::Vector3f& q) const
  {
    const Eigen::Vector3f rel = q - origin;
    const int side = 2 * half + 1;
    const int cx = std::clamp(static_cast<int>(std::floor(forward.dot(rel) / cell)) + half, 0, side - 1);
    const int cy = std::clamp(static_cast<int>(std::floor(left.dot(rel) / cell)) + half, 0, side - 1);
    return cy * side + cx;
  }
  float localGround(const Eigen::Vector3f& q) const
  {
    return local.empty() ? 0.0f : local[static_cast<std::size_t>(cellIndex(q))];
  }
  /// Height above the (local) ground.
  float height(const Eigen::Vector3f& q) const { return planeHeight(q) - localGround(q); }
};

/// Finds the ground in `cloud` (work frame; `origin` = the sensor there): with a transform and
/// ground_method "height_band" the plane z = ground_z; else a RANSAC plane near the up axis
/// (retried on up to three planes: the ground has the sensor above it and almost nothing below);
/// without a transform and without a plane, the ground_fallback_percentile of the heights.
GroundFrame findGround(const std::vector<Eigen::Vector3f>& cloud, const Eigen::Vector3f& origin, bool has_transform,
                       const CloudScorerParameters& p);

/// The RANSAC step alone: the first plausible ground plane among up to three planes near `axis`.
/// Sets found, up, offset of `ground` and returns true when one is found.
bool ransacGround(const std::vector<Eigen::Vector3f>& sample, const Eigen::Vector3f& origin,
                  const Eigen::Vector3f& axis, const CloudScorerParameters& p, GroundFrame& ground);

/// Fills ground.local (ground.cell = cell, half = ceil(max_range / cell) + 1): per cell the lowest
/// point's height above the plane, accepted when it lies within max_step (+ 0.1 m per metre of
/// unseen ground in between) of the lowest ground already found in the neighbouring cells nearer
/// the sensor, else that neighbour's ground (a cell with no ground in view, or only an object's
/// lower part: a person behind a car, a car's sills). Rings are visited outwards from the
/// sensor's cell, whose ground is the plane's within max_step.
void estimateLocalGround(const std::vector<Eigen::Vector3f>& cloud, float cell, float max_range, float max_step,
                         GroundFrame& ground);

/// The ground as a plane in the input frame: (n, d) with n.q + d = height, n unit and up.
Eigen::Vector4f groundInInputFrame(const GroundFrame& ground, const Eigen::Isometry3f& to_work);

/// The up axis of a cloud without a transform (`~up_axis: auto`): "-y" for an optical frame, else
/// "z" (REP 103). A frame is taken as optical when its name says so, or when nearly every point
/// (>= 98% of the finite ones, at least 100 of them) lies in front of the sensor along z, as a depth
/// camera sees the world (a LiDAR or a body-frame sensor sees the ground below it).
std::string inferUpAxis(const std::string& frame_id, const std::vector<Eigen::Vector3f>& points);

}  // namespace reliability_fusion
