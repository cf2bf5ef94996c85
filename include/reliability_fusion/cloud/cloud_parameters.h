// Parameters of the point-cloud scorer (ROS-free): every one is also a private ROS parameter of
// CloudScorerNodelet (see README: the point-cloud scorer).
#pragma once

#include <string>

namespace reliability_fusion
{

struct CloudScorerParameters
{
  // region of interest (distances from the sensor, heights above the ground)
  float min_range = 0.3f;
  float max_range = 15.0f;
  float max_height = 2.5f;          ///< points higher above the ground are ignored
  float voxel_size = 0.1f;          ///< 0: no downsampling
  // ground
  std::string ground_method = "ransac";  ///< "ransac" (plane fit) or "height_band" (needs a transform to a z-up frame)
  float ground_band = 0.12f;        ///< points this close to the ground plane are ground
  float ground_z = 0.0f;            ///< height_band: ground height in the base frame
  int ground_sample = 3000;         ///< RANSAC on at most this many points
  float ground_tolerance = 0.05f;   ///< RANSAC inlier distance
  float ground_max_tilt_deg = 30.0f;///< the floor's normal is within this of the assumed up axis
  /// Without a transform, the sensor axis that is roughly up (REP 103): "z" for body and LiDAR
  /// frames, "-y" for optical frames (z forward, y down). The ground plane found near it then
  /// defines up exactly (a tilted mounting is fine) and the heights.
  std::string up_axis = "z";
  /// Without a transform and without a plane: the floor is taken at this percentile of the heights
  /// along up_axis (when the sensor is then 0.3-3 m above it). 0: off.
  float ground_fallback_percentile = 1.0f;
  // clustering
  /// "grid": connected components of the off-ground points projected on a ground-plane grid of
  /// cluster_tolerance cells (8-neighbourhood; O(points), people are vertical); "euclidean": PCL's
  /// kd-tree Euclidean clustering in 3-D (slower on large scenes).
  std::string clustering = "grid";
  float cluster_tolerance = 0.2f;
  int min_cluster_points = 8;
  /// A cluster wider than this is split at its head peaks (people walking shoulder to shoulder):
  /// peaks of the cluster's height profile along its principal axis at least split_peak_distance
  /// apart, with a dip of at least split_dip between them. 0: never split.
  float split_extent = 0.8f;
  float split_peak_distance = 0.35f;
  float split_dip = 0.12f;
  int max_cluster_points = 30000;
  // person likeness (each feature gives 1 inside its person range, falling linearly to 0 over `soft`)
  float top_min = 1.0f, top_max = 2.1f;   ///< top of the cluster above the ground
  float bottom_max = 0.4f;                ///< bottom of the cluster above the ground
  float width_min = 0.2f;                 ///< horizontal extent of the top 0.5 m (head and shoulders) ...
  float width_max = 0.6f;                 ///< ... lies in [width_min, width_max]
  float head_ratio_max = 0.75f;           ///< head (top 0.2 m) extent / shoulder band (0.3-0.5 m below the top) extent: a person narrows
  float extent_max = 1.5f;                ///< horizontal extent of the whole cluster (a cyclist, a trolley)
  float soft = 0.3f;                      ///< metres over which a geometric feature falls to 0
  float density_reference = 2500.0f;      ///< points expected from a person at 1 m before the voxel grid (they fall
                                          ///< with range^2; 64-beam LiDAR); capped by what the voxel grid can keep
  float coverage_bin = 0.1f;              ///< vertical bins for the coverage feature (m)
  float support_points = 40.0f;           ///< fewer points than this lower the score in proportion (a sparse
                                          ///< cluster's shape cannot be trusted: far, or a low-reflectivity surface)
  /// score = product of feature^(weight / 2): weight 2 = the feature's own score, 1 = its square root
  float weight_top = 2.0f, weight_bottom = 2.0f, weight_width = 1.0f, weight_extent = 1.0f,
        weight_density = 1.0f, weight_coverage = 0.0f, weight_head = 1.0f, weight_support = 2.0f;
  // safety field of view (azimuth of the cluster seen from the sensor, x forward, degrees)
  float fov_min_deg = -180.0f, fov_max_deg = 180.0f;
  // tracking
  float start_score = 0.5f;         ///< least score that starts a track
  float gate = 0.8f;                ///< m: largest distance between prediction and cluster
  int lost_clouds = 5;              ///< clouds without a match before the track is dropped
  float match_score = 0.2f;         ///< least score of a cluster that continues the track

  /// Throws std::invalid_argument naming the first bad parameter and its range.
  void validate() const;
};

}  // namespace reliability_fusion
