// The point-cloud scorer's PCL steps behind plain-point functions: the only translation unit of
// the scorer that includes PCL (src/cloud/pcl_backend.cpp; PCL builds are slow), so the rest of
// src/cloud/ compiles with Eigen and the standard library alone.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace reliability_fusion
{

/// Indices of one cluster's points.
using ClusterIndices = std::vector<int>;

/// PCL's voxel grid: one point (the centroid) per occupied cube of side `leaf`.
std::vector<Eigen::Vector3f> voxelGridFilter(const std::vector<Eigen::Vector3f>& points, float leaf);

/// A plane n.q + d = 0 fitted by RANSAC (PCL, fixed seed) with its normal within `max_tilt_rad`
/// of `axis`; inliers are within `tolerance`. `found` is false when no model could be fitted.
struct PlaneFit
{
  bool found = false;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  ///< not normalised (as PCL returns it)
  float d = 0.0f;
  std::vector<int> inliers;
};
PlaneFit fitPlaneNearAxis(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& axis,
                          float max_tilt_rad, float tolerance, int max_iterations);

/// PCL's kd-tree Euclidean clustering in 3-D: clusters of [min_size, max_size] points, largest first.
std::vector<ClusterIndices> euclideanClusters(const std::vector<Eigen::Vector3f>& points, float tolerance,
                                              int min_size, int max_size);

}  // namespace reliability_fusion
