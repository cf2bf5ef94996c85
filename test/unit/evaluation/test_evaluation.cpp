// The evaluation of issue 7 (evaluation.h): random numbers, the simulated modality, modality 1, the
// ground truth, the metrics on hand-made cases, one run by hand, the reading of Table 2, the baselines
// where Table 2 does not depend on the RGB trace, and determinism of the whole output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "reliability_fusion/evaluation/evaluation.h"

using namespace reliability_fusion;

namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<bool> bits(const std::string& s)
{
  std::vector<bool> v;
  for (char c : s)
  {
    v.push_back(c == '1');
  }
  return v;
}

std::filesystem::path tempDir(const std::string& stem)
{
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rf_test_evaluation_" + stem + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& path)
{
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::size_t count(const std::vector<bool>& v)
{
  std::size_t n = 0;
  for (bool b : v)
  {
    n += b;
  }
  return n;
}
}  // namespace

// ---- Random numbers ---------------------------------------------------------------------------------

TEST(SeededRandom, UniformIsTheTop53BitsOfMt19937_64)
{
  // The standard fixes the 10000th output of a default-seeded (5489) mt19937_64: 9981545732273789042.
  SeededRandom r(5489);
  for (int i = 0; i < 9999; ++i)
  {
    r.uniform();
  }
  EXPECT_EQ(r.uniform(), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

TEST(SeededRandom, NormalIsBasicBoxMullerWithTheSecondValueKept)
{
  SeededRandom r(42);
  std::mt19937_64 e(42);
  for (int pair = 0; pair < 3; ++pair)
  {
    const double u1 = 1.0 - static_cast<double>(e() >> 11) * 0x1.0p-53;
    const double u2 = static_cast<double>(e() >> 11) * 0x1.0p-53;
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * 3.14159265358979323846 * u2;
    EXPECT_DOUBLE_EQ(r.normal(), radius * std::cos(angle));
    EXPECT_DOUBLE_EQ(r.normal(), radius * std::sin(angle));
  }
}

TEST(SeededRandom, NormalHasUnitMomentsAndTheNormalShape)
{
  SeededRandom r(7);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  int within1 = 0;
  for (int i = 0; i < n; ++i)
  {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
    within1 += std::fabs(z) < 1.0;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0, 0.02);
  EXPECT_NEAR(static_cast<double>(within1) / n, 0.682689, 0.005);  // P(|Z| < 1)
}

TEST(SeededRandom, SeedsOfTheTwoStreams)
{
  EXPECT_EQ(simulatedSeed(3), 3u);
  EXPECT_EQ(modality1Seed(0), 0x9E3779B97F4A7C15ULL);
  EXPECT_EQ(standardNormals(5, 10), standardNormals(5, 10));
  EXPECT_NE(standardNormals(5, 10), standardNormals(6, 10));
}

// ---- The simulated modality ----------------------------------------------------------------------

TEST(SimulatedModality, PhaseLevelsAndClamping)
{
  const Condition c{ 1, "lmhh", "lmhh" };
  std::vector<double> z(560, 0.0);
  std::vector<double> s = simulateModality(c, z);
  EXPECT_DOUBLE_EQ(s[0], 0.15);
  EXPECT_DOUBLE_EQ(s[139], 0.15);
  EXPECT_DOUBLE_EQ(s[140], 0.75);
  EXPECT_DOUBLE_EQ(s[280], 0.90);
  EXPECT_DOUBLE_EQ(s[559], 0.90);

  z.assign(560, 1.0);  // mu + sigma
  s = simulateModality(Condition{ 2, "lmhh", "lmhh" }, z);
  EXPECT_DOUBLE_EQ(s[0], 0.25 + 0.03);
  EXPECT_DOUBLE_EQ(s[140], 0.50 + 0.05);
  EXPECT_DOUBLE_EQ(s[300], 0.80 + 0.15);

  z.assign(560, 100.0);
  for (double v : simulateModality(c, z))
  {
    EXPECT_EQ(v, 1.0);
  }
  z.assign(560, -100.0);
  for (double v : simulateModality(c, z))
  {
    EXPECT_EQ(v, 0.0);
  }
}

TEST(SimulatedModality, PhaseOfFrame)
{
  EXPECT_EQ(phaseOf(0), 0u);
  EXPECT_EQ(phaseOf(139), 0u);
  EXPECT_EQ(phaseOf(140), 1u);
  EXPECT_EQ(phaseOf(420), 3u);
  EXPECT_EQ(phaseOf(559), 3u);
}

TEST(SimulatedModality, RejectsMalformedConditions)
{
  EXPECT_THROW(validateCondition(Condition{ 3, "llhh", "hhll" }), std::invalid_argument);
  EXPECT_THROW(validateCondition(Condition{ 1, "llh", "hhll" }), std::invalid_argument);
  EXPECT_THROW(validateCondition(Condition{ 1, "llhh", "hhlx" }), std::invalid_argument);
  EXPECT_NO_THROW(validateCondition(Condition{ 2, "llhh", "hhll" }));
}

TEST(SimulatedModality, DrawsFollowThePhaseDistribution)
{
  // Phase 2 of p = 2, mu m, sigma h: N(0.50, 0.15), rarely clamped (3.3 sigma).
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed)
  {
    const std::vector<double> s = simulateModality(Condition{ 2, "lmll", "lhll" }, standardNormals(seed));
    for (std::size_t t = 140; t < 280; ++t)
    {
      sum += s[t];
      sum2 += s[t] * s[t];
      ++n;
    }
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.50, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.15, 0.01);
}

// ---- Modality 1 ------------------------------------------------------------------------------------

TEST(Modality1, SyntheticShape)
{
  const SyntheticModality1 shape;
  std::size_t unstable = 0, detected = 0;
  double stable_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
  {
    const Modality1Trace m = syntheticModality1(shape, seed);
    ASSERT_EQ(m.scores.size(), 560u);
    EXPECT_EQ(m.stable_from, 300u);
    for (std::size_t t = 0; t < 150; ++t)
    {
      EXPECT_TRUE(std::isnan(m.scores[t]));
    }
    for (std::size_t t = 150; t < 300; ++t)
    {
      ++unstable;
      if (!std::isnan(m.scores[t]))
      {
        ++detected;
        EXPECT_GE(m.scores[t], 0.3);
        EXPECT_LT(m.scores[t], 0.9);
      }
    }
    for (std::size_t t = 300; t < 560; ++t)
    {
      ASSERT_FALSE(std::isnan(m.scores[t]));
      EXPECT_GE(m.scores[t], 0.0);
      EXPECT_LE(m.scores[t], 1.0);
      stable_sum += m.scores[t];
    }
  }
  EXPECT_NEAR(static_cast<double>(detected) / unstable, 0.9, 0.02);
  EXPECT_NEAR(stable_sum / (20 * 260), 0.9, 0.005);
  EXPECT_EQ(syntheticModality1(shape, 4).scores[200], syntheticModality1(shape, 4).scores[200]);
}

TEST(Modality1, ReadsScoreCsv)
{
  std::istringstream in("# from score_video\n"
                        "frame,detected,score,x,y,width,height\n"
                        "0,0,,,,,\n"
                        "1,1,0.8,10,20,30,40\n"
                        "3,1,0.95,10,20,30,40\n"
                        "4,0,0.7,10,20,30,40\n"
                        "600,1,0.5,10,20,30,40\n");
  std::size_t ignored = 0;
  const Modality1Trace m = readModality1Csv(in, 2, 560, &ignored);
  ASSERT_EQ(m.scores.size(), 560u);
  EXPECT_EQ(m.stable_from, 2u);
  EXPECT_TRUE(std::isnan(m.scores[0]));
  EXPECT_DOUBLE_EQ(m.scores[1], 0.8);
  EXPECT_TRUE(std::isnan(m.scores[2]));  // no row
  EXPECT_DOUBLE_EQ(m.scores[3], 0.95);
  EXPECT_TRUE(std::isnan(m.scores[4]));  // detected = 0: missing whatever the score
  EXPECT_TRUE(std::isnan(m.scores[559]));
  EXPECT_EQ(ignored, 1u);

  std::istringstream reordered("score,frame,detected\n0.6,5,1\n");
  EXPECT_DOUBLE_EQ(readModality1Csv(reordered, 0).scores[5], 0.6);
}

TEST(Modality1, RejectsMalformedCsv)
{
  auto message = [](const std::string& text) {
    std::istringstream in(text);
    try
    {
      readModality1Csv(in, 300);
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("frame,detected,score\n0,2,0.5\n"), "line 2: detected '2' must be 0 or 1");
  EXPECT_EQ(message("frame,detected,score\n0,1,0.5\n0,1,0.6\n"), "line 3: frame 0 appears twice");
  EXPECT_EQ(message("frame,detected,score\n0,1,nan\n"), "line 2: score 'nan' of a detected frame is not a finite number");
  EXPECT_EQ(message("frame,detected,score\n-1,1,0.5\n"), "line 2: frame '-1' is not a non-negative integer");
  EXPECT_EQ(message("frame,detected,score\n1,1\n"), "line 2: expected 3 columns like the header, found 2");
  EXPECT_EQ(message("frame,score\n"),
            "line 1: the header has no column 'detected' (expected frame,detected,score,x,y,width,height)");
  EXPECT_EQ(message(""), "line 1: no header (expected frame,detected,score,x,y,width,height)");
}

// ---- Ground truth ------------------------------------------------------------------------------------

TEST(GroundTruth, ReliableSimulatedPhasesOrTheStablePart)
{
  // p = 1, llhh/hhll, theta 0.75: phases 3 and 4 have sigma l and mu h = 0.90 >= 0.75.
  std::vector<bool> t = groundTruth(Condition{ 1, "llhh", "hhll" }, 0.75, 300);
  EXPECT_FALSE(t[0]);
  EXPECT_FALSE(t[279]);
  EXPECT_TRUE(t[280]);
  EXPECT_TRUE(t[559]);
  EXPECT_EQ(count(t), 280u);

  // mu h = 0.90 >= 0.85 for p = 1 but 0.80 < 0.85 for p = 2.
  EXPECT_EQ(count(groundTruth(Condition{ 1, "mhhh", "mlll" }, 0.85, 300)), 420u);
  EXPECT_EQ(count(groundTruth(Condition{ 2, "mhhh", "mlll" }, 0.85, 300)), 260u);

  // mu m = 0.75 for p = 1: reliable at theta 0.75 (mu >= theta), not at 0.85; sigma m never reliable.
  EXPECT_EQ(count(groundTruth(Condition{ 1, "mmmm", "mmml" }, 0.75, 560)), 140u);
  EXPECT_EQ(count(groundTruth(Condition{ 1, "mmmm", "mmml" }, 0.85, 560)), 0u);
  EXPECT_EQ(count(groundTruth(Condition{ 1, "hhhh", "mmmm" }, 0.65, 560)), 0u);

  // Only modality 1: p = 1, llll/hhhh.
  t = groundTruth(Condition{ 1, "llll", "hhhh" }, 0.75, 300);
  EXPECT_EQ(count(t), 260u);
  EXPECT_FALSE(t[299]);
  EXPECT_TRUE(t[300]);
}

// ---- Metrics ----------------------------------------------------------------------------------------

TEST(Metrics, DecisionIsScoreAtLeastThresholdAndMissingIsNo)
{
  EXPECT_EQ(decide({ 0.74, 0.75, 0.9, kNaN }, 0.75), bits("0110"));
}

TEST(Metrics, HandMadeConfusionMatrix)
{
  const Confusion c = confusion(bits("1111000000"), bits("1110110000"));
  EXPECT_EQ(c.tp, 3u);
  EXPECT_EQ(c.fp, 1u);
  EXPECT_EQ(c.fn, 2u);
  EXPECT_EQ(c.tn, 4u);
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
}

// ---- One run by hand ------------------------------------------------------------------------------

TEST(RunMethods, ThreeFramesByHand)
{
  FusionParameters p;  // prior 0.5 / 0.05, epsilon 1e-6
  p.window = 2;
  const double eps = 1e-6;
  const RunTrace r = runMethods(p, { 0.0, 1e-3 }, { kNaN, 0.8, 0.9 }, { 0.2, 0.2, 0.4 });
  ASSERT_EQ(r.fused.size(), 2u);
  // Frame 0: one sample of the simulated modality only: missing; I = prior mean.
  EXPECT_DOUBLE_EQ(r.fused[0][0], 0.5);
  EXPECT_DOUBLE_EQ(r.average[0], 0.2);
  EXPECT_DOUBLE_EQ(r.maximum[0], 0.2);
  // Frame 1: simulated {0.2, 0.2}: variance eps; modality 1 has one sample (missing in eq. 7,
  // delivered for the baselines).
  const double pp = 1.0 / 0.0025, ps1 = 1.0 / eps;
  const double i1 = (0.2 * ps1 + 0.5 * pp) / (ps1 + pp);
  EXPECT_NEAR(r.fused[0][1], i1, 1e-12);
  EXPECT_DOUBLE_EQ(r.average[1], 0.5);
  EXPECT_DOUBLE_EQ(r.maximum[1], 0.8);
  // Frame 2: modality 1 {0.8, 0.9}: mean 0.85, variance 0.005 + eps; simulated {0.2, 0.4}: 0.3, 0.02 + eps;
  // prior (i1, 1 / (ps1 + pp)).
  const double pm = 1.0 / (0.005 + eps), ps2 = 1.0 / (0.02 + eps), pp2 = ps1 + pp;
  const double i2 = (0.85 * pm + 0.3 * ps2 + i1 * pp2) / (pm + ps2 + pp2);
  EXPECT_NEAR(r.fused[0][2], i2, 1e-12);
  EXPECT_DOUBLE_EQ(r.average[2], 0.65);
  EXPECT_DOUBLE_EQ(r.maximum[2], 0.9);
  // With process noise q the prior variance grows by q before each step: frame 0 leaves it at
  // 0.0025 + q (no modality present), frame 1 enters with 0.0025 + 2 q.
  const double q = 1e-3;
  const double pq = 1.0 / (0.0025 + 2.0 * q);
  const double j1 = (0.2 * ps1 + 0.5 * pq) / (ps1 + pq);
  EXPECT_DOUBLE_EQ(r.fused[1][0], 0.5);
  EXPECT_NEAR(r.fused[1][1], j1, 1e-12);
  const double pq2 = 1.0 / (1.0 / (ps1 + pq) + q);
  EXPECT_NEAR(r.fused[1][2], (0.85 * pm + 0.3 * ps2 + j1 * pq2) / (pm + ps2 + pq2), 1e-12);
  EXPECT_THROW(runMethods(p, {}, { 0.1 }, { 0.1 }), std::invalid_argument);
  EXPECT_THROW(runMethods(p, { 0.0 }, { 0.1 }, { 0.1, 0.2 }), std::invalid_argument);
}

// ---- Table 2 ---------------------------------------------------------------------------------------

TEST(ThesisTable2, RowsAsRead)
{
  const std::vector<ThesisRow>& rows = thesisTable2();
  ASSERT_EQ(rows.size(), 20u);
  std::size_t readable = 0;
  for (const ThesisRow& r : rows)
  {
    readable += r.readable;
  }
  EXPECT_EQ(readable, 16u);
  for (int n : { 3, 4, 6, 11 })
  {
    EXPECT_FALSE(rows[n - 1].readable) << n;
  }
  const ThesisRow& headline = rows[6];
  EXPECT_EQ(headline.condition.label(), "p1 llll/hhhh");
  EXPECT_EQ(headline.window, 5u);
  EXPECT_EQ(headline.raw_window, "\u0CAC");
  EXPECT_DOUBLE_EQ(headline.cells[5].value, 0.00);   // average precision
  EXPECT_DOUBLE_EQ(headline.cells[11].value, 0.89);  // max specificity
  EXPECT_TRUE(rows[1].cells[0].garbled());
  EXPECT_EQ(rows[1].cells[0].raw, "06.0");
  EXPECT_DOUBLE_EQ(rows[1].cells[0].value, 0.90);
  EXPECT_EQ(evaluationGrid().size(), 2u * 8u * 3u * 2u * 3u);
}

TEST(ThesisTable2, ConsistencyCheckOnHandMadeMatrices)
{
  // TP 3, FP 1, FN 2, TN 4 printed as 0.70, 0.75, 0.60, 0.80: only P = 5 of 10 frames fits.
  ConsistencyCheck c = checkConsistency({ 0.70, 0.75, 0.60, 0.80 }, 10, 5, 0.0075);
  EXPECT_TRUE(c.consistent);
  EXPECT_TRUE(c.consistent_with_truth);
  EXPECT_EQ(c.min_positives, 5u);
  EXPECT_EQ(c.max_positives, 5u);
  EXPECT_FALSE(checkConsistency({ 0.70, 0.75, 0.60, 0.80 }, 10, 4, 0.0075).consistent_with_truth);
  // Row 1 of Table 2, Ours (0.93, 0.94, 0.87, 0.95) with the specification's 260 positives of 560:
  // recall 0.87 gives TP ~ 226, specificity 0.95 gives TN ~ 285, so accuracy ~ 0.91, not 0.93.
  c = checkConsistency({ 0.93, 0.94, 0.87, 0.95 }, 560, 260, 0.0075);
  EXPECT_FALSE(c.consistent_with_truth);
  // Row 7, Average (0.54, 0.00, 0.00, 1.00): nothing detected, 260 positives: 300 / 560 = 0.536.
  EXPECT_TRUE(checkConsistency({ 0.54, 0.00, 0.00, 1.00 }, 560, 260, 0.0075).consistent_with_truth);
}

// ---- The baselines where Table 2 does not depend on the RGB trace ---------------------------------

TEST(Baselines, HeadlineCellP1LlllHhhh)
{
  // p = 1, llll/hhhh, theta 0.75: the simulated modality (N(0.15, 0.13)) is never reliable, so the
  // positives are modality 1's stable part (260 of 560). The average reaches 0.75 only when
  // modality 1 + simulated >= 1.5: Table 2 prints Acc 0.54, Prec 0.00, Rec 0.00, Spec 1.00.
  const Condition c{ 1, "llll", "hhhh" };
  FusionParameters p;  // W 5, prior (0.5, 0.05), theta 0.75
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
  {
    const Modality1Trace m1 = syntheticModality1(SyntheticModality1(), seed);
    const std::vector<double> sim = simulateModality(c, standardNormals(seed));
    const std::vector<bool> truth = groundTruth(c, 0.75, m1.stable_from);
    const RunTrace run = runMethods(p, { 0.0 }, m1.scores, sim);
    const Confusion avg = confusion(decide(run.average, 0.75), truth);
    const Metrics a = metricsOf(avg);
    EXPECT_EQ(avg.fp, 0u) << seed;
    EXPECT_DOUBLE_EQ(a.specificity, 1.0) << seed;
    if (avg.tp == 0)
    {
      // The average never reached theta: the thesis' cell exactly (precision 0 by convention).
      EXPECT_DOUBLE_EQ(a.precision, 0.0) << seed;
      EXPECT_DOUBLE_EQ(a.recall, 0.0) << seed;
      EXPECT_DOUBLE_EQ(a.accuracy, 300.0 / 560.0) << seed;
    }
    else
    {
      // A rare crossing needs a 3.5-sigma simulated draw next to modality 1's stable ~0.9.
      for (std::size_t t = 0; t < 560; ++t)
      {
        if (run.average[t] >= 0.75)
        {
          EXPECT_GE(t, 300u);
          EXPECT_GE(sim[t], 0.5);
        }
      }
      EXPECT_DOUBLE_EQ(a.precision, 1.0) << seed;
    }
    // Max: recall 1 (modality 1 stable and high); its false positives are modality 1's unstable
    // frames >= 0.75 (the simulated modality stays below 0.75).
    const Confusion mx = confusion(decide(run.maximum, 0.75), truth);
    std::size_t high_unstable = 0;
    for (std::size_t t = 0; t < 300; ++t)
    {
      high_unstable += m1.scores[t] >= 0.75;
    }
    EXPECT_DOUBLE_EQ(metricsOf(mx).recall, 1.0) << seed;
    EXPECT_EQ(mx.fp, high_unstable) << seed;
    // The method (thesis mode) raises no false alarm here: Spec 1.00, Prec 1.00 as in Table 2.
    const Metrics o = metricsOf(confusion(decide(run.fused[0], 0.75), truth));
    EXPECT_DOUBLE_EQ(o.specificity, 1.0) << seed;
    EXPECT_DOUBLE_EQ(o.precision, 1.0) << seed;
  }
}

// ---- The tool ----------------------------------------------------------------------------------------

TEST(Evaluate, SameSeedGivesByteIdenticalOutput)
{
  EvaluationOptions o;
  o.grid = false;
  o.seeds = 2;
  o.sweep = { 0.0, 1e-5 };
  auto render = [](const EvaluationOptions& options) {
    const Evaluation ev = evaluate(options);
    std::ostringstream md, csv;
    writeMarkdown(ev, md);
    writeCsv(ev, csv);
    return md.str() + csv.str();
  };
  const std::string first = render(o);
  EXPECT_EQ(first, render(o));
  o.first_seed = 3;
  EXPECT_NE(first, render(o));
}

TEST(Evaluate, ParsesOptions)
{
  EvaluationOptions o = parseEvaluateArguments({ "--seeds", "3", "--first-seed=7", "--process-noise", "2e-6",
                                                  "--sweep", "0,1e-5", "--table2-only" });
  EXPECT_EQ(o.seeds, 3u);
  EXPECT_EQ(o.first_seed, 7u);
  EXPECT_DOUBLE_EQ(o.process_noise, 2e-6);
  EXPECT_EQ(o.sweep, (std::vector<double>{ 0.0, 1e-5 }));
  EXPECT_FALSE(o.grid);
  EXPECT_TRUE(parseEvaluateArguments({ "--sweep", "none" }).sweep.empty());
  o = parseEvaluateArguments({ "--modality1", "x.csv", "--modality1-stable-from", "250" });
  EXPECT_EQ(o.stable_from, 250u);
  EXPECT_THROW(parseEvaluateArguments({ "--modality1", "x.csv" }), std::invalid_argument);
  EXPECT_THROW(parseEvaluateArguments({ "--modality1-stable-from", "250" }), std::invalid_argument);
  EXPECT_THROW(parseEvaluateArguments({ "--seeds", "0" }), std::invalid_argument);
  EXPECT_THROW(parseEvaluateArguments({ "--process-noise", "-1" }), std::invalid_argument);
  EXPECT_THROW(parseEvaluateArguments({ "--bogus" }), std::invalid_argument);
  EXPECT_THROW(parseEvaluateArguments({ "--seeds" }), std::invalid_argument);
}

TEST(Evaluate, RealTraceAndTraceFiles)
{
  const auto dir = tempDir("real");
  {
    std::ofstream f(dir / "scores.csv");
    f << "frame,detected,score,x,y,width,height\n";
    for (int t = 0; t < 560; ++t)
    {
      f << t << ',' << (t >= 100 ? 1 : 0) << ',' << (t >= 250 ? 0.92 : 0.5 + 0.001 * (t % 100)) << ",1,2,3,4\n";
    }
  }
  std::ostringstream out, err;
  const int status = evaluateMain({ "--modality1", (dir / "scores.csv").string(), "--modality1-stable-from", "250",
                                    "--seeds", "1", "--table2-only", "--sweep", "none", "--traces",
                                    (dir / "traces").string() },
                                  out, err);
  ASSERT_EQ(status, 0) << err.str();
  EXPECT_NE(out.str().find("real trace"), std::string::npos);
  EXPECT_NE(out.str().find("frames >= 250"), std::string::npos);
  const std::string index = slurp(dir / "traces" / "index.csv");
  EXPECT_EQ(std::count(index.begin(), index.end(), '\n'), 17);  // header + 16 readable rows
  std::ifstream trace(dir / "traces" / "p1_llll_hhhh_theta0.75_W5_prior0.50-0.05.csv");
  std::string line;
  std::getline(trace, line);
  EXPECT_EQ(line, "frame,modality1,simulated,truth,fused,fused_q,average,max");
  std::getline(trace, line);
  EXPECT_EQ(line.rfind("0,,", 0), 0u);  // frame 0: modality 1 missing
  int rows = 1;
  while (std::getline(trace, line))
  {
    ++rows;
    if (rows == 251)
    {
      EXPECT_EQ(line.rfind("250,0.920000,", 0), 0u);
      EXPECT_NE(line.find(",1,"), std::string::npos);  // truth: stable part
    }
  }
  EXPECT_EQ(rows, 560);
  std::filesystem::remove_all(dir);

  std::ostringstream out2, err2;
  EXPECT_EQ(evaluateMain({ "--modality1", "/nonexistent.csv", "--modality1-stable-from", "1" }, out2, err2), 2);
  EXPECT_EQ(err2.str(), "evaluate: cannot open '/nonexistent.csv'\n");
}
