// Clustering of the point-cloud scorer: the off-ground points, grouped into candidate objects.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "reliability_fusion/cloud/cloud_parameters.h"
#include "reliability_fusion/cloud/ground.h"
#include "reliability_fusion/cloud/pcl_backend.h"

namespace reliability_fusion
{

/// Points between ground_band and max_height above the ground (work frame) and their heights.
struct OffGroundPoints
{
  std::vector<Eigen::Vector3f> points;
  std::vector<float> heights;
};
OffGroundPoints offGroundPoints(const std::vector<Eigen::Vector3f>& cloud, const GroundFrame& ground,
                                const CloudScorerParameters& p);

/// Connected components (8-neighbourhood) of the points projected on a ground-plane grid of `cell`
/// metres around `origin` (cells beyond max_range are clamped to the border); O(points). Only
/// components of [min_points, max_points] points are returned, in the order they are found.
std::vector<ClusterIndices> gridClusters(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& origin,
                                         const GroundFrame& ground, float cell, float max_range, int min_points,
                                         int max_points);

/// The clusters of `objects` by p.clustering ("grid" or "euclidean").
std::vector<ClusterIndices> clusterPoints(const OffGroundPoints& objects, const Eigen::Vector3f& origin,
                                          const GroundFrame& ground, const CloudScorerParameters& p);

}  // namespace reliability_fusion
