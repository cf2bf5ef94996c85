// The metrics of the thesis' experiment (evaluation/metrics.h): the ground truth of docs/method.md
// section 7, eq. 12 on a series, the confusion matrix and eqs. 13-16 on hand-made cases, the summary.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "reliability_fusion/evaluation/metrics.h"

using namespace reliability_fusion;

namespace
{
std::vector<bool> bits(const std::string& s)
{
  std::vector<bool> v;
  for (char c : s)
  {
    v.push_back(c == '1');
  }
  return v;
}
}  // namespace

TEST(GroundTruth, ReliableSimulatedPhasesOrTheStablePart)
{
  // p = 1, llhh/hhll, theta 0.75: phases 3 and 4 have sigma l and mu h = 0.90 >= 0.75.
  std::vector<bool> t = groundTruth(Condition{ 1, "llhh", "hhll" }, 0.75, 300);
  EXPECT_FALSE(t[0]);
  EXPECT_FALSE(t[279]);
  EXPECT_TRUE(t[280]);
  EXPECT_TRUE(t[559]);
  EXPECT_EQ(countTrue(t), 280u);

  // mu h = 0.90 >= 0.85 for p = 1 but 0.80 < 0.85 for p = 2.
  EXPECT_EQ(countTrue(groundTruth(Condition{ 1, "mhhh", "mlll" }, 0.85, 300)), 420u);
  EXPECT_EQ(countTrue(groundTruth(Condition{ 2, "mhhh", "mlll" }, 0.85, 300)), 260u);

  // mu m = 0.75 for p = 1: reliable at theta 0.75 (mu >= theta), not at 0.85; sigma m never reliable.
  EXPECT_EQ(countTrue(groundTruth(Condition{ 1, "mmmm", "mmml" }, 0.75, 560)), 140u);
  EXPECT_EQ(countTrue(groundTruth(Condition{ 1, "mmmm", "mmml" }, 0.85, 560)), 0u);
  EXPECT_EQ(countTrue(groundTruth(Condition{ 1, "hhhh", "mmmm" }, 0.65, 560)), 0u);

  // Only modality 1: p = 1, llll/hhhh.
  t = groundTruth(Condition{ 1, "llll", "hhhh" }, 0.75, 300);
  EXPECT_EQ(countTrue(t), 260u);
  EXPECT_FALSE(t[299]);
  EXPECT_TRUE(t[300]);
  EXPECT_THROW(groundTruth(Condition{ 1, "llll", "hhh" }, 0.75, 300), std::invalid_argument);
}

TEST(Metrics, DecisionIsScoreAtLeastThresholdAndMissingIsNo)
{
  EXPECT_EQ(decide({ 0.74, 0.75, 0.9, std::numeric_limits<double>::quiet_NaN() }, 0.75), bits("0110"));
}

TEST(Metrics, HandMadeConfusionMatrix)
{
  const Confusion c = confusion(bits("1111000000"), bits("1110110000"));
  EXPECT_EQ(c.tp, 3u);
  EXPECT_EQ(c.fp, 1u);
  EXPECT_EQ(c.fn, 2u);
  EXPECT_EQ(c.tn, 4u);
  EXPECT_EQ(c.total(), 10u);
  const Metrics m = metricsOf(c);
  EXPECT_DOUBLE_EQ(m.accuracy, 0.7);
  EXPECT_DOUBLE_EQ(m.precision, 0.75);
  EXPECT_DOUBLE_EQ(m.recall, 0.6);
  EXPECT_DOUBLE_EQ(m.specificity, 0.8);
  EXPECT_THROW(confusion(bits("10"), bits("1")), std::invalid_argument);
}

TEST(Metrics, ZeroDenominatorsGiveZero)
{
  // Nothing detected: precision 0 (the thesis' convention), recall 0, specificity 1.
  Metrics m = metricsOf(confusion(bits("0000"), bits("1100")));
  EXPECT_DOUBLE_EQ(m.precision, 0.0);
  EXPECT_DOUBLE_EQ(m.recall, 0.0);
  EXPECT_DOUBLE_EQ(m.specificity, 1.0);
  EXPECT_DOUBLE_EQ(m.accuracy, 0.5);
  // No positive frame: recall 0. No negative frame: specificity 0.
  EXPECT_DOUBLE_EQ(metricsOf(confusion(bits("10"), bits("00"))).recall, 0.0);
  EXPECT_DOUBLE_EQ(metricsOf(confusion(bits("10"), bits("11"))).specificity, 0.0);
  EXPECT_DOUBLE_EQ(metricsOf(Confusion{}).accuracy, 0.0);
  EXPECT_DOUBLE_EQ(ratioOrZero(3, 4), 0.75);
  EXPECT_DOUBLE_EQ(ratioOrZero(3, 0), 0.0);
}

TEST(Metrics, SummaryIsMeanAndSampleStd)
{
  const Confusion a = confusion(bits("1111000000"), bits("1110110000"));  // 0.7, 0.75, 0.6, 0.8
  Confusion b;
  b.tp = 5;
  b.tn = 5;  // all 1.0
  const Summary s = summarize({ a, b });
  EXPECT_EQ(s.runs, 2u);
  EXPECT_DOUBLE_EQ(s.mean.accuracy, 0.85);
  EXPECT_DOUBLE_EQ(s.mean.precision, 0.875);
  EXPECT_DOUBLE_EQ(s.mean.recall, 0.8);
  EXPECT_DOUBLE_EQ(s.mean.specificity, 0.9);
  EXPECT_NEAR(s.std.accuracy, 0.3 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(s.std.precision, 0.25 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(s.std.recall, 0.4 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(s.std.specificity, 0.2 / std::sqrt(2.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.tp, 4.0);
  EXPECT_DOUBLE_EQ(s.fp, 0.5);
  EXPECT_DOUBLE_EQ(s.fn, 1.0);
  EXPECT_DOUBLE_EQ(s.tn, 4.5);
  EXPECT_DOUBLE_EQ(summarize({ a }).std.accuracy, 0.0);
  EXPECT_EQ(summarize({}).runs, 0u);
}
