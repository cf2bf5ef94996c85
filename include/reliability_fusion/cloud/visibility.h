// What the sensor could not see of a cluster: its lower part hidden by something nearer (a person
// behind a car) or below the sensor's lowest beam, and its top above the highest beam. A cluster
// whose bottom or top is explained so is judged on what is visible ("half-seen" people).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "reliability_fusion/cloud/clustering.h"
#include "reliability_fusion/cloud/ground.h"

namespace reliability_fusion
{

/// The sensor's height above the ground and the elevation limits of its view, taken from the
/// cloud: the 0.2% percentile of the points' elevation angles, the 99.8% of those standing more
/// than 0.3 m above the ground.
struct ViewLimits
{
  float sensor_height = 0.0f;
  float min_elevation = -1.5f;  ///< radians from the ground plane
  float max_elevation = 1.5f;
  /// max_elevation is the sensor's highest beam (it sees something in at least half the 10-degree
  /// azimuth sectors that hold points), not just the top of the tallest thing in an open scene
  bool top_edge = false;
};
ViewLimits viewLimits(const std::vector<Eigen::Vector3f>& cloud, const GroundFrame& ground);

/// Height above the ground of a ray at elevation `elevation` that has travelled `range` metres
/// horizontally from the sensor.
inline float rayHeight(const ViewLimits& v, float elevation, float range)
{
  return v.sensor_height + range * std::tan(elevation);
}

/// Horizontal range (x) and azimuth (y, degrees from forward) of every off-ground point.
std::vector<Eigen::Vector2f> polarCoordinates(const OffGroundPoints& objects, const GroundFrame& ground);

/// Up to which height above the ground the space under the cluster is hidden from the sensor, at the
/// cluster's nearest horizontal range: by the lowest beam, or by the shadow of off-ground points
/// nearer than the cluster (by more than 0.3 m) within its azimuth span. 0: nothing hidden.
float hiddenBelow(const ClusterIndices& idx, const OffGroundPoints& objects,
                  const std::vector<Eigen::Vector2f>& polar, const ViewLimits& view);

/// True when the cluster's top reaches (within 0.15 m) the highest beam at its range (and that is
/// the view's edge: top_edge): its real top may be higher.
bool topCut(float top, float range, const ViewLimits& view);

}  // namespace reliability_fusion
