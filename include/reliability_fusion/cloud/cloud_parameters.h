// Parameters of the point-cloud scorer (ROS-free): every one is also a private ROS parameter of
// CloudScorerNodelet (see README: the point-cloud scorer).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace reliability_fusion
{

struct CloudScorerParameters
{
  // region of interest (distances from the sensor, heights above the ground)
  float min_range = 0.3f;
  float max_range = 30.0f;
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
  /// The local ground under a fitted plane (streets are not planes): a grid of ground_cell metres
  /// whose ground may rise or fall by at most ground_max_step from one cell to the next. 0: the
  /// plane alone.
  float ground_cell = 1.0f;
  float ground_max_step = 0.2f;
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
  float width_max = 0.8f;                 ///< ... lies in [width_min, width_max] (a cyclist leaning forward)
  float head_ratio_max = 0.75f;           ///< head (top 0.2 m) extent / shoulder band (0.3-0.5 m below the top) extent: a person narrows
  float extent_max = 2.0f;                ///< horizontal extent of the whole cluster (a cyclist: 1.8 m)
  float soft = 0.3f;                      ///< metres over which a geometric feature falls to 0
  float density_reference = 2500.0f;      ///< points expected from a person at 1 m before the voxel grid (they fall
                                          ///< with range^2; 64-beam LiDAR); capped by what the voxel grid can keep
  float coverage_bin = 0.1f;              ///< vertical bins for the coverage feature (m)
  float support_points = 20.0f;           ///< fewer points than this lower the score in proportion (a sparse
                                          ///< cluster's shape cannot be trusted: far, or a low-reflectivity surface)
  /// likeness = product of feature^(weight / 2): weight 2 = the feature's own score, 1 = its square root
  float weight_top = 2.0f, weight_bottom = 2.0f, weight_width = 1.0f, weight_extent = 1.0f,
        weight_density = 1.0f, weight_coverage = 0.0f, weight_head = 1.0f, weight_support = 2.0f,
        weight_visible = 2.0f, weight_torso = 1.0f;
  float torso_min = 0.25f;   ///< m: narrower at the torso (45-75% of the top height) is a post, not a body
  float visible_min = 0.5f;  ///< m: a cluster seen over less height (top - bottom + line gap) is a sliver
  /// The safety field of view, the first thing to set: tracks start only on clusters whose azimuth
  /// (degrees, seen from the sensor, counter-clockwise from forward: the base frame's x with a
  /// transform, else the sensor's x, or z in an optical frame) lies in [fov_min_deg, fov_max_deg].
  /// Default: the robot's forward half.
  float fov_min_deg = -90.0f, fov_max_deg = 90.0f;
  /// The score is a calibrated confidence, never exactly 0 or 1: the logistic function of
  /// calibration_offset + calibration_slope * likeness (logit clamped to +-9), fitted on the
  /// labelled real scans (scripts/measure-real-cloud --fit): likeness 1 -> 0.92, 0.5 -> 0.37, 0 -> 0.03.
  float calibration_offset = -3.6f, calibration_slope = 6.0f;
  // tracking
  float start_score = 0.6f;         ///< least (calibrated) score that starts a track: more likely a person than not
  float gate = 0.8f;                ///< m: largest distance between prediction and cluster
  /// m: the gate for a track's second sighting, while its velocity is unknown (doubled if the next
  /// cloud missed it; at least `gate`): the relative motion of sensor and person in one cloud, e.g.
  /// a car driving at 10 m/s past a pedestrian moves it 1 m per cloud at 10 Hz. Beyond `gate` only
  /// a cluster scoring >= start_score is taken. From then on the constant-velocity prediction (which
  /// carries the sensor's own motion too) and `gate` take over.
  float start_gate = 2.0f;
  int lost_clouds = 5;              ///< clouds without a match before the track is dropped
  float match_score = 0.2f;         ///< least score of a cluster that continues the track
  /// A track is given up for a better person seen for this many clouds in a row: one in the field
  /// of view scoring >= start_score and nearer by switch_margin, or any while the tracked cluster
  /// scores below start_score, has left the field of view, or is not seen.
  int switch_clouds = 3;
  float switch_margin = 0.5f;       ///< m

  /// Throws std::invalid_argument naming the first bad parameter and its range.
  void validate() const;
};

/// Every parameter of CloudScorerParameters by its name (snake_case, the nodelet's ~name; the offline
/// tool takes --name with dashes): one list for the nodelet and the tool.
struct CloudParameterFields
{
  std::vector<std::pair<std::string, float*>> numbers;
  std::vector<std::pair<std::string, int*>> integers;
  std::vector<std::pair<std::string, std::string*>> words;  ///< ground_method, clustering
};
CloudParameterFields cloudParameterFields(CloudScorerParameters& p);

}  // namespace reliability_fusion
