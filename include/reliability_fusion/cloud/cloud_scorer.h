// The point-cloud modality: region of interest, voxel grid, ground removal, clustering,
// splitting of side-by-side people, a geometric person-likeness score per cluster, and a
// single-person tracker. ROS-free; the steps are in src/cloud/ (one file each), PCL only inside
// pcl_backend.cpp (the API takes plain points).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reliability_fusion/cloud/cloud_parameters.h"
#include "reliability_fusion/cloud/cloud_tracker.h"
#include "reliability_fusion/cloud/person_features.h"
#include "reliability_fusion/cloud/visibility.h"

namespace reliability_fusion
{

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

  /// Scores one cloud. `points` are in the sensor's frame (non-finite points are skipped). With
  /// `sensor_to_base` (a transform into a frame whose z is up), heights are measured in that frame
  /// and ground_method "height_band" may be used; without it the ground plane found in the cloud
  /// (within ground_max_tilt_deg of up_axis) defines up.
  CloudScore process(const std::vector<Eigen::Vector3f>& points,
                     const std::optional<Eigen::Isometry3f>& sensor_to_base = std::nullopt);

  void reset() { tracker_.reset(); }
  const CloudScorerParameters& parameters() const { return parameters_; }

private:
  CloudScorerParameters parameters_;
  CloudTracker tracker_;
};

/// Step 1 of process(): the finite points within [min_range, max_range] of the sensor, moved into
/// the work frame by `to_work`; `valid_points` counts the finite input points.
std::vector<Eigen::Vector3f> regionOfInterest(const std::vector<Eigen::Vector3f>& input,
                                              const Eigen::Isometry3f& to_work, const CloudScorerParameters& p,
                                              int& valid_points);

/// Step 6b of process(): what the sensor could not see of each cluster (visibility.h), its person
/// likeness and its calibrated score. `scored[i]` holds the geometry of `clusters[i]`.
void scoreClusters(const std::vector<ClusterIndices>& clusters, const OffGroundPoints& objects, const ViewLimits& view,
                   const GroundFrame& ground, const CloudScorerParameters& p, std::vector<ClusterScore>& scored);

}  // namespace reliability_fusion
