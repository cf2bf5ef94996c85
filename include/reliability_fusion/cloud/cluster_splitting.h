// Splitting of the point-cloud scorer: a cluster wider than split_extent (people walking shoulder
// to shoulder) is cut at the peaks of its height profile along its principal axis (their heads).
#pragma once

#include <vector>

#include "reliability_fusion/cloud/cloud_parameters.h"
#include "reliability_fusion/cloud/clustering.h"
#include "reliability_fusion/cloud/ground.h"

namespace reliability_fusion
{

/// Head peaks of a height profile (the highest point per bin): local maxima at least top_min high
/// and no lower than any bin within split_peak_distance (head_reach > 0: within head_reach, if
/// less), at least split_peak_distance apart, with a dip of at least split_dip below the lower of
/// two neighbouring peaks. Returns bin indices.
std::vector<int> headPeaks(const std::vector<float>& profile, float bin, const CloudScorerParameters& p,
                           float head_reach = 0.0f);

/// Every cluster wider than p.split_extent (and at most 2.2 m: wider is a hedge or a wall, not a
/// group) along its principal axis with two or more head peaks is replaced by one part per peak
/// (each point goes to the nearest peak; parts below min_cluster_points are dropped). Each part
/// still wider than split_extent is split again along its own axis, its heads sought within a
/// head's width (0.2 m): four people shoulder to shoulder split in two pairs, then in four.
/// p.split_extent 0: the clusters are returned unchanged.
std::vector<ClusterIndices> splitAtHeadPeaks(std::vector<ClusterIndices> clusters, const OffGroundPoints& objects,
                                             const GroundFrame& ground, const CloudScorerParameters& p);

}  // namespace reliability_fusion
