// Person features of the point-cloud scorer: the geometry of one cluster (heights above the
// ground, widths, head-to-shoulder ratio, point counts) and the person likeness computed from it.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reliability_fusion/cloud/cloud_parameters.h"
#include "reliability_fusion/cloud/clustering.h"
#include "reliability_fusion/cloud/ground.h"

namespace reliability_fusion
{

/// The geometry and score of one candidate cluster.
struct ClusterScore
{
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  ///< in the input cloud's frame
  float top = 0, bottom = 0, width = 0, extent = 0;     ///< heights above the ground, metres
  float head_ratio = -1;                                ///< -1: too few points to tell
  float torso = -1;        ///< horizontal extent at 45-75% of the top height; -1: fewer than 3 points there
  float line_gap = 0;      ///< median vertical gap between its scan lines: how far the real top and
                           ///< bottom may lie beyond the measured ones
  float hidden_below = 0;  ///< the space under the cluster is hidden from the sensor up to this height
  bool top_cut = false;    ///< the top reaches the sensor's highest beam: the real top may be higher
  float range = 0;                                      ///< horizontal distance from the sensor
  float azimuth_deg = 0;
  int points = 0;
  float expected_points = 0;
  float coverage = 0;
  float likeness = 0;  ///< the geometric person likeness (personLikeness)
  float score = 0;     ///< the calibrated confidence that the cluster is a person
  bool in_fov = true;
  std::vector<Eigen::Vector3f> cloud;  ///< its (downsampled) points, in the input frame
};

/// 1 inside [lo, hi], falling linearly to 0 over `soft` outside.
float band(float v, float lo, float hi, float soft);

/// Largest extent of 2-D points along their principal axes (0 for fewer than two points).
float principalExtent(const std::vector<Eigen::Vector2f>& uv);

/// The geometric features of one cluster of `objects` (work frame; hidden_below, top_cut, likeness
/// and score are left for the caller); `origin` is the sensor in the work frame, `to_input` maps
/// the work frame back to the input frame.
ClusterScore clusterFeatures(const ClusterIndices& idx, const OffGroundPoints& objects, const GroundFrame& ground,
                             const Eigen::Vector3f& origin, const Eigen::Isometry3f& to_input,
                             const CloudScorerParameters& p);

/// Person likeness of a cluster from its features (exposed for tests and tuning).
float personLikeness(const ClusterScore& c, const CloudScorerParameters& p);

/// The calibrated confidence that a cluster of this likeness is a person: the logistic function of
/// calibration_offset + calibration_slope * likeness, its logit clamped to [-9, 9] so that it is
/// never exactly 0 or 1.
float calibratedScore(float likeness, const CloudScorerParameters& p);

}  // namespace reliability_fusion
