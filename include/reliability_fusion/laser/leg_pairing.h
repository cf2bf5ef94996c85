// People from legs: every segment that may be a leg is a one-segment candidate (one leg seen,
// the other hidden, or both legs in one segment), every two such segments close enough are a
// two-leg candidate; each candidate gets a calibrated person score, and the best candidates that
// share no segment are the people of the scan. ROS-free.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "reliability_fusion/laser/segment_features.h"

namespace reliability_fusion
{

struct PairingParameters
{
  float leg_min = 0.05f;           ///< least leg probability of a segment to be part of a person
  float max_pair_distance = 0.8f;  ///< m between the centroids of two legs of one person
  /// Scores are kept in [score_floor, 1 - score_floor]: a calibrated probability, never certain.
  float score_floor = 0.01f;
  /// "grid" (legs in a grid, linear) or "all_pairs" (every pair of segments scored: the
  /// benchmark's baseline). The same result.
  std::string method = "grid";

  void validate() const;
};

/// A segment as the pairing sees it.
struct LegCandidate
{
  Eigen::Vector2f centroid = Eigen::Vector2f::Zero();
  float logit = -20.0f;  ///< leg logit (legLogit)
};

struct PersonCandidate
{
  Eigen::Vector2f position = Eigen::Vector2f::Zero();  ///< the midpoint of its legs, scan frame
  int leg_a = -1, leg_b = -1;                          ///< segment indices; leg_b = -1: one segment
  Eigen::Vector2f foot_a = Eigen::Vector2f::Zero();    ///< where its legs are (foot_b = foot_a for one segment)
  Eigen::Vector2f foot_b = Eigen::Vector2f::Zero();
  float separation = 0.0f;                             ///< m between the legs (0 for one segment)
  float score = 0.0f;                                  ///< calibrated person probability
  bool selected = false;                               ///< one of the scan's people
};

/// The calibrated person probability of a candidate (the model's pair or single weights).
float personScore(const LegCandidate& a, const LegCandidate* b, const LegModel& model, const PairingParameters& p);

/// Every candidate (legs in a grid of max_pair_distance cells: linear in the number of
/// segments), best first, with the people marked `selected`: greedily the best candidate whose
/// segments no better one uses.
std::vector<PersonCandidate> pairLegs(const std::vector<LegCandidate>& legs, const LegModel& model,
                                      const PairingParameters& p);

/// The same result by scoring every pair of segments (quadratic): the benchmark's baseline.
std::vector<PersonCandidate> pairLegsNaive(const std::vector<LegCandidate>& legs, const LegModel& model,
                                           const PairingParameters& p);

}  // namespace reliability_fusion
