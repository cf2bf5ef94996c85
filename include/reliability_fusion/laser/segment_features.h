// Geometric features of one scan segment, as the classic leg detectors use them (width,
// linearity, circularity, point count scaled by range), and the leg model: a logistic regression
// of a segment's features (is it a leg?) and of a pair of segments (is it a person?), fitted on
// labelled scans by scripts/calibrate-laser. ROS-free.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "reliability_fusion/laser/scan_segmentation.h"

namespace reliability_fusion
{

struct SegmentFeatures
{
  int points = 0;
  float range = 0.0f;          ///< distance of the centroid from the sensor, m
  float width = 0.0f;          ///< first to last point, m
  float linearity = 0.0f;      ///< RMS distance of the points to their least-squares line, m
  float circularity = 0.0f;    ///< RMS distance of the points to their least-squares circle, m
  float radius = 0.0f;         ///< of that circle (at most 2 m)
  float scaled_points = 0.0f;  ///< points * range * angle_increment: the width the beams cover, m (range-free)
  float bulge = 0.0f;          ///< mean distance of the points in front of the first-last chord, towards the sensor, m
  float occlusion_min = 0.0f;  ///< how far the returns beside the segment lie behind it: the nearer side, m in [-1, 1]
  float occlusion_max = 0.0f;  ///< ... the farther side
  float spread = 0.0f;         ///< RMS distance of the points to their centroid, m
};

SegmentFeatures computeFeatures(const Segment& segment, float angle_increment);

/// Number of terms of the leg model (legFeatureVector).
constexpr std::size_t kLegTerms = 14;
/// The terms the leg weights multiply: 1, log width and its square, log scaled_points and its
/// square, linearity / width, circularity / width, log radius and its square, bulge / width,
/// occlusion_min, occlusion_max, spread / width, log range. Widths are clamped to [0.01, 3] m.
std::array<float, kLegTerms> legFeatureVector(const SegmentFeatures& f);

struct LegModel
{
  /// logit of "this segment is a leg (or two legs together)" = leg_weights . legFeatureVector
  std::vector<float> leg_weights;
  /// logit of a person on two legs a, b: bias, (La + Lb) / 2, |La - Lb|, separation (m), separation^2
  std::vector<float> pair_weights;
  /// logit of a person on one segment: bias, L
  std::vector<float> single_weights;
  /// logit of a tracked person (the score reported): bias, S, M, S * M with S the track's
  /// smoothed candidate logit and M the distance it moved over the motion window (m, at most 2,
  /// the laser's own motion removed)
  std::vector<float> track_weights;

  /// Throws std::invalid_argument naming the first bad list (wrong length, non-finite weight).
  void validate() const;
};

/// The calibrated model shipped with the package (leg_model_defaults.h, written by
/// scripts/calibrate-laser from the leg_tracker recordings).
LegModel defaultLegModel();

/// A model from the YAML file scripts/calibrate-laser writes (the keys leg_weights, pair_weights,
/// single_weights, track_weights, each a [list] of numbers; other keys and # comments are ignored). Throws
/// std::runtime_error naming the file when it cannot be read or a list is missing or malformed.
LegModel readLegModel(const std::string& path);

/// The leg logit of a segment, clamped to [-20, 20].
float legLogit(const SegmentFeatures& f, const LegModel& model);

}  // namespace reliability_fusion
