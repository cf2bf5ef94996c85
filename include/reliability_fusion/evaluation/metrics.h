// The metrics of the thesis' experiment (docs/method.md section 7): the per-frame ground truth, the
// decision of eq. 12 on a score series, the confusion matrix, Accuracy / Precision / Recall /
// Specificity (thesis eqs. 13-16) and their summary over seeds. ROS-free: standard library only.
#pragma once

#include <cstddef>
#include <vector>

#include "reliability_fusion/simulation/simulated_modality.h"

namespace reliability_fusion
{

/// Per-frame ground truth (docs/method.md section 7): frame t is positive when the simulated modality
/// is in a phase with sigma = l and mu >= theta, or t >= stable_from (modality 1 stable and high).
std::vector<bool> groundTruth(const Condition& condition, double threshold, std::size_t stable_from,
                              std::size_t frames = kExperimentFrames);

/// R(T) of a score series (eq. 12): score >= theta; a missing score (NaN) decides 0.
std::vector<bool> decide(const std::vector<double>& scores, double threshold);

/// The number of true entries.
std::size_t countTrue(const std::vector<bool>& values);

struct Confusion
{
  std::size_t tp = 0, fp = 0, tn = 0, fn = 0;
  std::size_t total() const { return tp + fp + tn + fn; }
};
/// Counts decisions against the truth (equal lengths, std::invalid_argument otherwise).
Confusion confusion(const std::vector<bool>& decisions, const std::vector<bool>& truth);

/// numerator / denominator, 0 when the denominator is 0 (the convention of metricsOf).
double ratioOrZero(std::size_t numerator, std::size_t denominator);

/// Eqs. 13-16. Every ratio with a zero denominator is 0 (the thesis' convention for precision,
/// applied to all four): precision 0 when nothing was detected, recall 0 when there is no positive
/// frame, specificity 0 when there is no negative frame, accuracy 0 for an empty run.
struct Metrics
{
  double accuracy = 0.0, precision = 0.0, recall = 0.0, specificity = 0.0;
};
Metrics metricsOf(const Confusion& c);

/// Mean and spread over seeds: `std` is the sample standard deviation (n - 1; 0 for one run);
/// the confusion counts are means.
struct Summary
{
  Metrics mean, std;
  double tp = 0.0, fp = 0.0, tn = 0.0, fn = 0.0;
  std::size_t runs = 0;
};
Summary summarize(const std::vector<Confusion>& runs);

}  // namespace reliability_fusion
