// The point-cloud modality (issue 5): region of interest, voxel grid, ground removal, Euclidean
// clustering, a geometric person-likeness score per cluster, and a single-person tracker.
// ROS-free; PCL is used only inside cloud_scorer.cpp (the API takes plain points).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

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

/// The geometry and score of one candidate cluster.
struct ClusterScore
{
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  ///< in the input cloud's frame
  float top = 0, bottom = 0, width = 0, extent = 0;     ///< heights above the ground, metres
  float head_ratio = -1;                                ///< -1: too few points to tell
  float range = 0;                                      ///< horizontal distance from the sensor
  float azimuth_deg = 0;
  int points = 0;
  float expected_points = 0;
  float coverage = 0;
  float score = 0;
  bool in_fov = true;
  std::vector<Eigen::Vector3f> cloud;  ///< its (downsampled) points, in the input frame
};

struct CloudScore
{
  bool detected = false;
  float score = 0;
  std::uint32_t track_id = 0;
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  ///< tracked person's centroid, input frame
  int points = 0;                                      ///< points of the tracked cluster
  int tracked = -1;                                    ///< index into clusters
  bool ground_found = false;
  bool ground_fallback = false;                        ///< the floor came from the lowest points
  Eigen::Vector4f ground = Eigen::Vector4f::Zero();    ///< n.x + d = height (n unit, up), input frame
  std::vector<ClusterScore> clusters;
  int valid_points = 0;                                ///< finite input points
};

class CloudScorer
{
public:
  explicit CloudScorer(const CloudScorerParameters& parameters);
  ~CloudScorer();

  /// Scores one cloud. `points` are in the sensor's frame (non-finite points are skipped). With
  /// `sensor_to_base` (a transform into a frame whose z is up), heights are measured in that frame
  /// and ground_method "height_band" may be used; without it the ground plane found in the cloud
  /// (within ground_max_tilt_deg of up_axis) defines up.
  CloudScore process(const std::vector<Eigen::Vector3f>& points,
                     const std::optional<Eigen::Isometry3f>& sensor_to_base = std::nullopt);

  void reset();
  const CloudScorerParameters& parameters() const { return parameters_; }

private:
  struct Impl;
  CloudScorerParameters parameters_;
  std::unique_ptr<Impl> impl_;
};

/// Person likeness of a cluster from its features (exposed for tests and tuning).
float personLikeness(const ClusterScore& c, const CloudScorerParameters& p);

}  // namespace reliability_fusion
