// Segmentation of a 2-D scan by jump distance: consecutive returns closer than a threshold
// belong to one segment (a leg, a chair leg, a piece of wall). ROS-free.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "reliability_fusion/laser/planar_scan.h"

namespace reliability_fusion
{

struct SegmentationParameters
{
  float min_range = 0.3f;       ///< returns nearer than this (or than the scan's range_min) are ignored: the robot itself
  float max_range = 10.0f;      ///< ... and farther than this
  /// Two consecutive returns further apart than max(jump_distance, jump_beams * r * angle_increment)
  /// start a new segment (the second term keeps far, sparsely sampled surfaces in one piece).
  float jump_distance = 0.13f;
  float jump_beams = 3.0f;
  int max_gap_beams = 1;        ///< beams without a usable return bridged inside a segment
  int min_points = 3;           ///< smaller segments are dropped (noise, mixed pixels)

  /// Throws std::invalid_argument naming the first bad parameter and its range.
  void validate() const;
};

struct Segment
{
  int first_beam = 0, last_beam = 0;      ///< inclusive
  std::vector<Eigen::Vector2f> points;    ///< in the scan's frame (x forward, y left)
  std::vector<float> ranges;              ///< of the points
  /// Range of the nearest usable return outside the segment on each side, within
  /// max_gap_beams + 1 beams; +inf when there is none (free space or no return).
  float range_before = 0.0f, range_after = 0.0f;
  Eigen::Vector2f centroid() const;
};

std::vector<Segment> segmentScan(const PlanarScan& scan, const SegmentationParameters& p);

}  // namespace reliability_fusion
