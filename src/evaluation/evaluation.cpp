#include "reliability_fusion/evaluation/evaluation.h"

#include "reliability_fusion/io/csv.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "reliability_fusion/fusion/fusion_core.h"

namespace reliability_fusion
{

std::uint64_t simulatedSeed(std::uint64_t seed)
{
  return seed;
}

std::uint64_t modality1Seed(std::uint64_t seed)
{
  return seed ^ 0x9E3779B97F4A7C15ULL;
}

// ---- The simulated modality -----------------------------------------------------------------

PatternLevels patternLevels(int pattern)
{
  if (pattern == 1)
  {
    return { 0.15, 0.75, 0.90, 0.015, 0.030, 0.13 };
  }
  if (pattern == 2)
  {
    return { 0.25, 0.50, 0.80, 0.030, 0.050, 0.15 };
  }
  throw std::invalid_argument("pattern = " + std::to_string(pattern) + " is out of range: pattern must be 1 or 2");
}

std::string Condition::label() const
{
  return "p" + std::to_string(pattern) + " " + means + "/" + stds;
}

void validateCondition(const Condition& condition)
{
  patternLevels(condition.pattern);
  for (const std::string* letters : { &condition.means, &condition.stds })
  {
    if (letters->size() != kPhases || letters->find_first_not_of("lmh") != std::string::npos)
    {
      throw std::invalid_argument("condition '" + *letters + "' is malformed: mu_s and sigma_s must be four letters of l, m, h");
    }
  }
}

std::size_t phaseOf(std::size_t frame)
{
  return std::min(frame / kPhaseFrames, kPhases - 1);
}

namespace
{
double level(char letter, double l, double m, double h)
{
  return letter == 'l' ? l : letter == 'm' ? m : h;
}
}  // namespace

double phaseMean(const Condition& condition, std::size_t phase)
{
  const PatternLevels p = patternLevels(condition.pattern);
  return level(condition.means.at(phase), p.mean_l, p.mean_m, p.mean_h);
}

double phaseStd(const Condition& condition, std::size_t phase)
{
  const PatternLevels p = patternLevels(condition.pattern);
  return level(condition.stds.at(phase), p.std_l, p.std_m, p.std_h);
}

std::vector<double> standardNormals(std::uint64_t seed, std::size_t frames)
{
  SeededRandom random(simulatedSeed(seed));
  std::vector<double> z(frames);
  for (double& v : z)
  {
    v = random.normal();
  }
  return z;
}

std::vector<double> simulateModality(const Condition& condition, const std::vector<double>& z)
{
  validateCondition(condition);
  std::array<double, kPhases> mu{}, sigma{};
  for (std::size_t k = 0; k < kPhases; ++k)
  {
    mu[k] = phaseMean(condition, k);
    sigma[k] = phaseStd(condition, k);
  }
  std::vector<double> scores(z.size());
  for (std::size_t t = 0; t < z.size(); ++t)
  {
    const std::size_t k = phaseOf(t);
    scores[t] = std::min(1.0, std::max(0.0, mu[k] + sigma[k] * z[t]));
  }
  return scores;
}

// ---- Modality 1 -------------------------------------------------------------------------------

namespace
{
std::string number(double v, int decimals)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

/// Shortest of %g for parameters such as 1e-06 or 0.75.
std::string shortNumber(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}
}  // namespace

std::string SyntheticModality1::describe() const
{
  return "frames 0-" + std::to_string(undetected_until - 1) + " not detected; frames " +
         std::to_string(undetected_until) + "-" + std::to_string(stable_from - 1) + " unstable: detected with probability " +
         shortNumber(unstable_detection) + ", score ~ U(" + shortNumber(unstable_low) + ", " +
         shortNumber(unstable_high) + "); frames " + std::to_string(stable_from) +
         "-559 stable and high: score ~ N(" + shortNumber(stable_mean) + ", " + shortNumber(stable_std) +
         ") clamped to [0, 1]";
}

Modality1Trace syntheticModality1(const SyntheticModality1& shape, std::uint64_t seed, std::size_t frames)
{
  if (!(shape.undetected_until <= shape.stable_from))
  {
    throw std::invalid_argument("synthetic modality 1: undetected_until must not exceed stable_from");
  }
  SeededRandom random(modality1Seed(seed));
  Modality1Trace trace;
  trace.source = "synthetic";
  trace.stable_from = shape.stable_from;
  trace.scores.assign(frames, kMissing);
  for (std::size_t t = 0; t < frames; ++t)
  {
    if (t < shape.undetected_until)
    {
      continue;
    }
    if (t < shape.stable_from)
    {
      const double detect = random.uniform();
      const double u = random.uniform();
      if (detect < shape.unstable_detection)
      {
        trace.scores[t] = shape.unstable_low + (shape.unstable_high - shape.unstable_low) * u;
      }
      continue;
    }
    const double x = shape.stable_mean + shape.stable_std * random.normal();
    trace.scores[t] = std::min(1.0, std::max(0.0, x));
  }
  return trace;
}

namespace
{
bool parseSize(const std::string& text, std::size_t& value)
{
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
  {
    return false;
  }
  value = static_cast<std::size_t>(std::strtoull(text.c_str(), nullptr, 10));
  return true;
}
}  // namespace

Modality1Trace readModality1Csv(std::istream& in, std::size_t stable_from, std::size_t frames, std::size_t* ignored)
{
  Modality1Trace trace;
  trace.stable_from = stable_from;
  trace.scores.assign(frames, kMissing);
  std::vector<bool> seen(frames, false);
  std::size_t ignored_rows = 0;
  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line))
  {
    ++line_number;
    const std::string t = trim(line);
    if (!t.empty() && t[0] != '#')
    {
      header = splitCsv(t);
    }
  }
  if (header.empty())
  {
    throw std::runtime_error("line " + std::to_string(line_number + 1) +
                             ": no header (expected frame,detected,score,x,y,width,height)");
  }
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
    {
      throw std::runtime_error("line " + std::to_string(line_number) + ": the header has no column '" + name +
                               "' (expected frame,detected,score,x,y,width,height)");
    }
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t c_frame = column("frame");
  const std::size_t c_detected = column("detected");
  const std::size_t c_score = column("score");
  while (std::getline(in, line))
  {
    ++line_number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#')
    {
      continue;
    }
    const std::vector<std::string> cells = splitCsv(t);
    const std::string where = "line " + std::to_string(line_number) + ": ";
    if (cells.size() != header.size())
    {
      throw std::runtime_error(where + "expected " + std::to_string(header.size()) + " columns like the header, found " +
                               std::to_string(cells.size()));
    }
    std::size_t frame = 0;
    if (!parseSize(cells[c_frame], frame))
    {
      throw std::runtime_error(where + "frame '" + cells[c_frame] + "' is not a non-negative integer");
    }
    const std::string& detected = cells[c_detected];
    if (detected != "0" && detected != "1")
    {
      throw std::runtime_error(where + "detected '" + detected + "' must be 0 or 1");
    }
    double score = 0.0;
    if (detected == "1" && (!parseDouble(cells[c_score], score) || !std::isfinite(score)))
    {
      throw std::runtime_error(where + "score '" + cells[c_score] + "' of a detected frame is not a finite number");
    }
    if (frame >= frames)
    {
      ++ignored_rows;
      continue;
    }
    if (seen[frame])
    {
      throw std::runtime_error(where + "frame " + std::to_string(frame) + " appears twice");
    }
    seen[frame] = true;
    if (detected == "1")
    {
      trace.scores[frame] = score;
    }
  }
  if (ignored)
  {
    *ignored = ignored_rows;
  }
  return trace;
}

// ---- Ground truth and metrics -----------------------------------------------------------------

std::vector<bool> groundTruth(const Condition& condition, double threshold, std::size_t stable_from, std::size_t frames)
{
  validateCondition(condition);
  std::array<bool, kPhases> reliable{};
  for (std::size_t k = 0; k < kPhases; ++k)
  {
    reliable[k] = condition.stds[k] == 'l' && phaseMean(condition, k) >= threshold;
  }
  std::vector<bool> truth(frames);
  for (std::size_t t = 0; t < frames; ++t)
  {
    truth[t] = reliable[phaseOf(t)] || t >= stable_from;
  }
  return truth;
}

std::vector<bool> decide(const std::vector<double>& scores, double threshold)
{
  std::vector<bool> d(scores.size());
  for (std::size_t t = 0; t < scores.size(); ++t)
  {
    d[t] = scores[t] >= threshold;  // false for NaN
  }
  return d;
}

Confusion confusion(const std::vector<bool>& decisions, const std::vector<bool>& truth)
{
  if (decisions.size() != truth.size())
  {
    throw std::invalid_argument("confusion(): decisions and truth differ in length");
  }
  Confusion c;
  for (std::size_t t = 0; t < truth.size(); ++t)
  {
    if (truth[t])
    {
      ++(decisions[t] ? c.tp : c.fn);
    }
    else
    {
      ++(decisions[t] ? c.fp : c.tn);
    }
  }
  return c;
}

namespace
{
double ratio(std::size_t numerator, std::size_t denominator)
{
  return denominator ? static_cast<double>(numerator) / static_cast<double>(denominator) : 0.0;
}
}  // namespace

Metrics metricsOf(const Confusion& c)
{
  Metrics m;
  m.accuracy = ratio(c.tp + c.tn, c.total());
  m.precision = ratio(c.tp, c.tp + c.fp);
  m.recall = ratio(c.tp, c.tp + c.fn);
  m.specificity = ratio(c.tn, c.tn + c.fp);
  return m;
}

Summary summarize(const std::vector<Confusion>& runs)
{
  Summary s;
  s.runs = runs.size();
  if (runs.empty())
  {
    return s;
  }
  std::vector<Metrics> ms;
  ms.reserve(runs.size());
  for (const Confusion& c : runs)
  {
    ms.push_back(metricsOf(c));
    s.tp += static_cast<double>(c.tp);
    s.fp += static_cast<double>(c.fp);
    s.tn += static_cast<double>(c.tn);
    s.fn += static_cast<double>(c.fn);
  }
  const double n = static_cast<double>(runs.size());
  s.tp /= n;
  s.fp /= n;
  s.tn /= n;
  s.fn /= n;
  double Metrics::*fields[] = { &Metrics::accuracy, &Metrics::precision, &Metrics::recall, &Metrics::specificity };
  for (double Metrics::*f : fields)
  {
    double sum = 0.0;
    for (const Metrics& m : ms)
    {
      sum += m.*f;
    }
    const double mean = sum / n;
    double ss = 0.0;
    for (const Metrics& m : ms)
    {
      ss += (m.*f - mean) * (m.*f - mean);
    }
    s.mean.*f = mean;
    s.std.*f = runs.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
  }
  return s;
}

// ---- One run ----------------------------------------------------------------------------------

RunTrace runMethods(const FusionParameters& base, const std::vector<double>& process_noises,
                    const std::vector<double>& modality1, const std::vector<double>& simulated)
{
  if (process_noises.empty())
  {
    throw std::invalid_argument("runMethods(): at least one process noise value expected");
  }
  if (modality1.size() != simulated.size())
  {
    throw std::invalid_argument("runMethods(): modality 1 and the simulated modality differ in length");
  }
  const std::vector<std::string> names = { "modality1", "simulated" };
  std::vector<FusionCore> cores;
  cores.reserve(process_noises.size());
  for (double q : process_noises)
  {
    FusionParameters p = base;
    p.process_noise = q;
    cores.emplace_back(p, names);
  }
  const std::size_t n = simulated.size();
  RunTrace trace;
  trace.fused.assign(process_noises.size(), std::vector<double>(n));
  trace.average.resize(n);
  trace.maximum.resize(n);
  for (std::size_t t = 0; t < n; ++t)
  {
    const double stamp = static_cast<double>(t) / kFrameRate;
    for (std::size_t k = 0; k < cores.size(); ++k)
    {
      FusionCore& core = cores[k];
      const double scores[2] = { modality1[t], simulated[t] };
      for (std::size_t m = 0; m < 2; ++m)
      {
        if (!std::isnan(scores[m]))
        {
          ScoreInput input;
          input.stamp = stamp;
          input.score = scores[m];
          core.addScore(m, input, stamp);
        }
      }
      const FusionResult r = core.step(stamp);
      trace.fused[k][t] = r.fused;
      if (k == 0)
      {
        trace.average[t] = r.average;
        trace.maximum[t] = r.maximum;
      }
    }
  }
  return trace;
}

// ---- The thesis' Table 2 ------------------------------------------------------------------------

namespace
{
ThesisCell C(double v)
{
  return ThesisCell{ v, "" };
}
/// A garbled cell: `raw` as in thesis.txt, `v` as read.
ThesisCell G(double v, const char* raw)
{
  return ThesisCell{ v, raw };
}

ThesisRow row(int number, int pattern, const char* means, const char* stds, double theta, double prior_mean,
              std::size_t window, const char* raw_means, const char* raw_window, const char* reading,
              std::array<ThesisCell, 12> cells)
{
  ThesisRow r;
  r.number = number;
  r.condition.pattern = pattern;
  r.condition.means = means;
  r.condition.stds = stds;
  r.readable = pattern != 0 && r.condition.means.size() == kPhases;
  r.threshold = theta;
  r.prior_mean = prior_mean;
  r.prior_std = 0.05;
  r.window = window;
  r.raw_means = raw_means;
  r.raw_window = raw_window;
  r.reading = reading;
  r.cells = cells;
  return r;
}

// The W cells of rows 2-14 are glyphs of another script (an OCR of a garbled "5"): read as 5.
constexpr const char* kW5a = "\u0CAC";              // ಬ
constexpr const char* kW5b = "\u0CB9";              // ಹ
constexpr const char* kW5c = "\u0C92";              // ಒ
constexpr const char* kW5d = "\u0CB8\u0CCD";        // ಸ್
}  // namespace

const std::vector<ThesisRow>& thesisTable2()
{
  static const std::vector<ThesisRow> rows = {
    row(1, 1, "mhhh", "mmmm", 0.75, 0.5, 5, "=", "5",
        "mu_s cell garbled ('='); p = 1 and mu_s = mhhh from the text (section 4.2.1: (p=1, mhhh, mlll) vs "
        "(p=1, mhhh, mmmm)) and from row 15 (mhhh/mmmm, W = 10) whose baselines are identical",
        { C(0.93), C(0.94), C(0.87), C(0.95), C(0.92), C(0.86), C(1.00), C(0.86), C(0.49), C(0.47), C(1.00), C(0.04) }),
    row(2, 1, "mhhh", "mlll", 0.75, 0.5, 5, "", kW5a,
        "mu_s empty; p = 1, mu_s = mhhh from the text (recall 0.94, specificity 0.82 as quoted there) and row 16",
        { G(0.90, "06.0"), C(0.94), C(0.94), C(0.82), C(0.78), C(1.00), C(0.72), C(0.99), C(0.75), C(0.76), C(1.00),
          C(0.04) }),
    row(3, 0, "", "hmml", 0.75, 0.5, 5, "", kW5a,
        "mu_s empty and not given anywhere else: not reproduced",
        { G(0.96, "96.0"), C(1.00), C(0.91), C(1.00), G(0.96, "96.0"), C(0.93), C(0.99), C(0.92), C(0.75), C(0.67),
          C(1.00), C(0.50) }),
    row(4, 0, "", "hmll", 0.75, 0.5, 5, "", kW5b, "mu_s empty and not given anywhere else: not reproduced",
        { C(0.79), C(1.00), C(0.71), C(1.00), C(0.80), C(1.00), C(0.72), C(1.00), C(0.97), C(0.98), C(1.00), C(0.95) }),
    row(5, 1, "llhh", "hhll", 0.75, 0.5, 5, "", kW5c,
        "mu_s empty; mu_s = llhh from row 17 (llhh/hhll, W = 10, baselines equal within 0.01); p = 1 as the "
        "other rows of the block 1-7 (rows 1, 2, 7 are p = 1 in the text)",
        { C(0.91), C(1.00), C(0.82), C(1.00), C(0.95), C(0.94), C(0.99), C(0.94), C(0.94), C(0.90), C(1.00), C(0.89) }),
    row(6, 0, "", "hhhl", 0.75, 0.5, 5, "", kW5a, "mu_s empty and not given anywhere else: not reproduced",
        { C(0.93), C(1.00), C(0.85), C(1.00), C(0.89), C(1.00), C(0.76), C(1.00), C(0.94), C(0.89), C(1.00), C(0.89) }),
    row(7, 1, "llll", "hhhh", 0.75, 0.5, 5, "", kW5a,
        "mu_s empty; (p = 1, llll, hhhh, theta = 0.75) is the text's headline example with these numbers",
        { C(0.92), C(1.00), C(0.83), C(1.00), C(0.54), C(0.00), C(0.00), C(1.00), C(0.94), C(0.89), C(1.00), C(0.89) }),
    row(8, 2, "mhhh", "hhhh", 0.75, 0.5, 5, "mhhh", kW5d,
        "mu_s printed; p not printed: p = 2 assumed for the block 8-11 (row 10 is p = 2 in the text; the "
        "max baseline's specificity 0.50 is closer to p = 2 than to p = 1)",
        { C(0.93), C(1.00), C(0.85), C(1.00), C(0.93), C(0.88), C(0.97), C(0.89), C(0.82), C(0.63), C(1.00), C(0.50) }),
    row(9, 2, "lmhh", "hmmm", 0.75, 0.5, 5, "lmhh h", kW5b,
        "mu_s cell 'lmhh h' read lmhh (a stray letter of the sigma_s cell); p = 2 from the text's (p=2, lmhh, ...) "
        "at theta = 0.75 with recall 0.85 (the text writes sigma_s = hmll, the table hmmm: the table is used)",
        { C(0.93), C(1.00), C(0.85), C(1.00), C(0.93), C(0.88), C(1.00), C(0.89), C(0.91), C(0.83), C(1.00), C(0.82) }),
    row(10, 2, "llmm", "mmmm", 0.75, 0.5, 5, "llmm m", kW5a,
        "mu_s cell 'llmm m' read llmm; p = 2 from the text ((p=2, llmm, mmmm), recall 0.81 at theta = 0.75)",
        { C(0.91), C(1.00), C(0.81), C(1.00), C(0.54), C(1.00), C(0.03), C(1.00), C(0.94), C(0.89), C(1.00), C(0.89) }),
    row(11, 0, "", "hhhl", 0.75, 0.5, 5, "", kW5a, "mu_s empty and not given anywhere else: not reproduced",
        { C(0.93), C(1.00), C(0.85), C(1.00), C(0.88), C(1.00), C(0.73), C(1.00), C(0.94), C(0.89), C(1.00), C(0.89) }),
    row(12, 2, "lmhh", "hmll", 0.85, 0.2, 5, "lmhh", kW5a,
        "p = 2 from the text ((p=2, lmhh, hmll) at theta = 0.85: recall 0.73, precision 1.00)",
        { C(0.87), C(1.00), C(0.73), C(1.00), C(0.94), C(0.98), C(0.90), C(0.98), G(0.96, "96.0"), C(0.94), C(1.00),
          C(0.94) }),
    row(13, 1, "mhhh", "mlll", 0.65, 0.6, 5, "mhhh", kW5a,
        "mu_s printed; p not printed: p = 1 assumed (the average baseline equals row 2's, p = 1 mhhh/mlll, "
        "within 0.01)",
        { C(0.86), C(1.00), C(0.81), C(1.00), C(0.78), C(1.00), C(0.73), C(0.99), C(0.87), C(0.86), C(1.00), C(0.51) }),
    row(14, 2, "llmm", "mmmm", 0.65, 0.6, 5, "$\\lim_{n \\to \\infty} \\frac{1}{n}$", kW5a,
        "mu_s cell garbled into a formula; p = 2, mu_s = llmm from the text ((p=2, llmm, mmmm) at theta = 0.65: "
        "recall 0.85)",
        { C(0.93), C(1.00), C(0.85), C(1.00), G(0.97, "76.0"), C(0.93), C(1.00), C(0.94), C(0.93), C(0.87), C(1.00),
          C(0.87) }),
    row(15, 1, "mhhh", "mmmm", 0.75, 0.5, 10, "m hhh $\\mid m$", "10",
        "mu_s cell 'm hhh | m' read mhhh; p = 1 (baselines identical to row 1)",
        { C(0.82), C(0.94), C(0.58), C(0.97), C(0.92), C(0.86), C(1.00), C(0.86), C(0.49), C(0.47), C(1.00), C(0.04) }),
    row(16, 1, "mhhh", "mlll", 0.75, 0.5, 10, "mhhh", "10", "p = 1 (baselines equal to row 2's within 0.01)",
        { C(0.48), C(0.91), C(0.48), C(0.86), C(0.79), C(1.00), C(0.72), C(0.99), C(0.75), G(0.76, "92.0"), C(1.00),
          C(0.04) }),
    row(17, 1, "llhh", "hhll", 0.75, 0.5, 10, "llhh", "10", "p = 1 (as row 5: baselines equal within 0.01)",
        { C(0.84), C(1.00), G(0.68, "89.0"), C(1.00), C(0.94), C(0.94), C(0.99), C(0.94), C(0.94), G(0.90, "06.0"),
          C(1.00), C(0.89) }),
    row(18, 2, "lmhh", "hmmm", 0.75, 0.5, 10, "lmhh h", "10", "as row 9 (baselines equal within 0.01)",
        { C(0.80), C(1.00), C(0.58), C(1.00), C(0.94), C(0.88), C(1.00), C(0.89), C(0.91), C(0.83), C(1.00), C(0.82) }),
    row(19, 2, "llmm", "mmmm", 0.75, 0.5, 10, "$\\lim_{m \\to \\infty} m$", "10",
        "mu_s cell garbled into a formula; llmm, p = 2 as row 10 (identical baselines)",
        { G(0.80, "08.0"), C(1.00), C(0.58), C(1.00), C(0.54), C(1.00), C(0.03), C(1.00), C(0.94), C(0.89), C(1.00),
          C(0.89) }),
    row(20, 1, "llll", "hhhh", 0.75, 0.5, 10, "", "10", "mu_s empty; llll, p = 1 as row 7 (identical baselines)",
        { C(0.80), C(1.00), C(0.58), C(1.00), C(0.54), C(0.00), C(0.00), C(1.00), C(0.94), C(0.89), C(1.00), C(0.89) }),
  };
  return rows;
}

ConsistencyCheck checkConsistency(const std::array<double, 4>& printed, std::size_t frames,
                                  std::size_t truth_positives, double tolerance)
{
  ConsistencyCheck check;
  auto close = [&](std::size_t num, std::size_t den, double value) {
    return std::fabs(ratio(num, den) - value) <= tolerance;
  };
  for (std::size_t positives = 0; positives <= frames; ++positives)
  {
    const std::size_t negatives = frames - positives;
    bool found = false;
    for (std::size_t tp = 0; tp <= positives && !found; ++tp)
    {
      if (!close(tp, positives, printed[2]))
      {
        continue;
      }
      for (std::size_t tn = 0; tn <= negatives && !found; ++tn)
      {
        const std::size_t fp = negatives - tn;
        found = close(tn, negatives, printed[3]) && close(tp + tn, frames, printed[0]) && close(tp, tp + fp, printed[1]);
      }
    }
    if (found)
    {
      if (!check.consistent)
      {
        check.min_positives = positives;
      }
      check.consistent = true;
      check.max_positives = positives;
      if (positives == truth_positives)
      {
        check.consistent_with_truth = true;
      }
    }
  }
  return check;
}

// ---- The whole evaluation -------------------------------------------------------------------------

bool Configuration::operator==(const Configuration& o) const
{
  return condition.pattern == o.condition.pattern && condition.means == o.condition.means &&
         condition.stds == o.condition.stds && threshold == o.threshold && window == o.window &&
         prior_mean == o.prior_mean && prior_std == o.prior_std;
}

std::string Configuration::stem() const
{
  return "p" + std::to_string(condition.pattern) + "_" + condition.means + "_" + condition.stds + "_theta" +
         number(threshold, 2) + "_W" + std::to_string(window) + "_prior" + number(prior_mean, 2) + "-" +
         number(prior_std, 2);
}

std::size_t Evaluation::find(const Configuration& c) const
{
  for (std::size_t i = 0; i < results.size(); ++i)
  {
    if (results[i].configuration == c)
    {
      return i;
    }
  }
  return results.size();
}

std::size_t Evaluation::noiseIndex(double q) const
{
  return static_cast<std::size_t>(std::find(process_noises.begin(), process_noises.end(), q) - process_noises.begin());
}

Configuration configurationOf(const ThesisRow& row)
{
  Configuration c;
  c.condition = row.condition;
  c.threshold = row.threshold;
  c.window = row.window;
  c.prior_mean = row.prior_mean;
  c.prior_std = row.prior_std;
  return c;
}

namespace
{
/// The distinct conditions (mu_s, sigma_s) of the readable rows, in table order.
std::vector<std::pair<std::string, std::string>> tableConditions()
{
  std::vector<std::pair<std::string, std::string>> out;
  for (const ThesisRow& r : thesisTable2())
  {
    if (!r.readable)
    {
      continue;
    }
    const auto c = std::make_pair(r.condition.means, r.condition.stds);
    if (std::find(out.begin(), out.end(), c) == out.end())
    {
      out.push_back(c);
    }
  }
  return out;
}
}  // namespace

std::vector<Configuration> evaluationGrid()
{
  std::vector<Configuration> grid;
  const double thresholds[] = { 0.65, 0.75, 0.85 };
  const std::size_t windows[] = { 5, 10 };
  const double priors[] = { 0.5, 0.2, 0.6 };
  for (int pattern : { 1, 2 })
  {
    for (const auto& mc : tableConditions())
    {
      for (double theta : thresholds)
      {
        for (std::size_t w : windows)
        {
          for (double prior : priors)
          {
            Configuration c;
            c.condition = Condition{ pattern, mc.first, mc.second };
            c.threshold = theta;
            c.window = w;
            c.prior_mean = prior;
            c.prior_std = 0.05;
            grid.push_back(c);
          }
        }
      }
    }
  }
  return grid;
}

namespace
{
Modality1Trace loadModality1(const EvaluationOptions& options, std::uint64_t seed, std::size_t* ignored)
{
  if (options.modality1 == "synthetic")
  {
    return syntheticModality1(options.synthetic, seed);
  }
  std::ifstream file(options.modality1);
  if (!file)
  {
    throw std::runtime_error("cannot open '" + options.modality1 + "'");
  }
  try
  {
    Modality1Trace t = readModality1Csv(file, options.stable_from, kExperimentFrames, ignored);
    t.source = options.modality1;
    return t;
  }
  catch (const std::runtime_error& e)
  {
    throw std::runtime_error(options.modality1 + ": " + e.what());
  }
}

FusionParameters parametersOf(const Configuration& c, double epsilon)
{
  FusionParameters p;
  p.window = c.window;
  p.prior_mean = c.prior_mean;
  p.prior_std = c.prior_std;
  p.threshold = c.threshold;
  p.epsilon = epsilon;
  return p;
}

std::size_t countTrue(const std::vector<bool>& v)
{
  return static_cast<std::size_t>(std::count(v.begin(), v.end(), true));
}
}  // namespace

Evaluation evaluate(const EvaluationOptions& options)
{
  Evaluation ev;
  ev.options = options;
  std::vector<double> qs = { 0.0, options.process_noise };
  qs.insert(qs.end(), options.sweep.begin(), options.sweep.end());
  for (double q : qs)
  {
    if (std::find(ev.process_noises.begin(), ev.process_noises.end(), q) == ev.process_noises.end())
    {
      ev.process_noises.push_back(q);
    }
  }
  std::vector<Configuration> configs;
  if (options.grid)
  {
    configs = evaluationGrid();
  }
  for (const ThesisRow& r : thesisTable2())
  {
    if (r.readable && std::find(configs.begin(), configs.end(), configurationOf(r)) == configs.end())
    {
      configs.push_back(configurationOf(r));
    }
  }
  const bool from_csv = options.modality1 != "synthetic";
  Modality1Trace csv_trace;
  if (from_csv)
  {
    csv_trace = loadModality1(options, 0, &ev.ignored_rows);
  }
  // confusions[config][method]: methods are the process noise values, then average, then max.
  const std::size_t methods = ev.process_noises.size() + 2;
  std::vector<std::vector<std::vector<Confusion>>> confusions(
      configs.size(), std::vector<std::vector<Confusion>>(methods));
  std::vector<std::size_t> positives(configs.size(), 0);
  for (std::size_t s = 0; s < options.seeds; ++s)
  {
    const std::uint64_t seed = options.first_seed + s;
    const Modality1Trace m1 = from_csv ? csv_trace : loadModality1(options, seed, nullptr);
    if (s == 0)
    {
      for (double x : m1.scores)
      {
        ev.clamped_modality1 += !std::isnan(x) && (x < 0.0 || x > 1.0);
      }
    }
    const std::vector<double> z = standardNormals(seed);
    std::map<std::string, std::vector<double>> simulated;  // by condition label
    for (std::size_t c = 0; c < configs.size(); ++c)
    {
      const Configuration& config = configs[c];
      const std::string label = config.condition.label();
      auto it = simulated.find(label);
      if (it == simulated.end())
      {
        it = simulated.emplace(label, simulateModality(config.condition, z)).first;
      }
      const std::vector<bool> truth = groundTruth(config.condition, config.threshold, m1.stable_from);
      positives[c] = countTrue(truth);
      const RunTrace run = runMethods(parametersOf(config, options.epsilon), ev.process_noises, m1.scores, it->second);
      for (std::size_t k = 0; k < ev.process_noises.size(); ++k)
      {
        confusions[c][k].push_back(confusion(decide(run.fused[k], config.threshold), truth));
      }
      confusions[c][methods - 2].push_back(confusion(decide(run.average, config.threshold), truth));
      confusions[c][methods - 1].push_back(confusion(decide(run.maximum, config.threshold), truth));
    }
  }
  ev.results.resize(configs.size());
  for (std::size_t c = 0; c < configs.size(); ++c)
  {
    ConfigurationResult& r = ev.results[c];
    r.configuration = configs[c];
    r.positives = positives[c];
    for (std::size_t k = 0; k < ev.process_noises.size(); ++k)
    {
      r.fused.push_back(summarize(confusions[c][k]));
    }
    r.average = summarize(confusions[c][methods - 2]);
    r.maximum = summarize(confusions[c][methods - 1]);
  }
  return ev;
}

// ---- Output -------------------------------------------------------------------------------------

namespace
{
const char* const kMetricNames[4] = { "Acc", "Prec", "Rec", "Spec" };
const char* const kMethodNames[3] = { "Ours", "Average", "Max" };

std::array<double, 4> asArray(const Metrics& m)
{
  return { m.accuracy, m.precision, m.recall, m.specificity };
}

std::string meanStd(const Summary& s, std::size_t metric)
{
  return number(asArray(s.mean)[metric], 2) + "±" + number(asArray(s.std)[metric], 2);
}

std::string priorText(double mean, double std)
{
  return number(mean, 1) + ", " + number(std, 2);
}

std::string seedsText(const EvaluationOptions& o)
{
  return std::to_string(o.seeds) + " (" + std::to_string(o.first_seed) + "-" +
         std::to_string(o.first_seed + o.seeds - 1) + ")";
}

/// Summaries of the three thesis methods (Ours = q = 0) of a result.
std::array<const Summary*, 3> thesisMethods(const ConfigurationResult& r)
{
  return { &r.fused[0], &r.average, &r.maximum };
}

void begin(std::ostream& out, const char* name)
{
  out << "<!-- begin " << name << " -->\n";
}

void end(std::ostream& out, const char* name)
{
  out << "<!-- end " << name << " -->\n\n";
}

std::size_t truthPositives(const ThesisRow& r, std::size_t stable_from)
{
  return countTrue(groundTruth(r.condition, r.threshold, stable_from));
}

void writeConfiguration(const Evaluation& ev, std::ostream& out)
{
  const EvaluationOptions& o = ev.options;
  const bool csv = o.modality1 != "synthetic";
  begin(out, "configuration");
  out << "| Setting | Value |\n|---|---|\n";
  out << "| Modality 1 | "
      << (csv ? "real trace `" + o.modality1 + "` (rows with detected = 0 and frames without a row are missing" +
                    (ev.ignored_rows ? "; " + std::to_string(ev.ignored_rows) + " rows at frames >= 560 ignored" : "") +
                    (ev.clamped_modality1 ? "; " + std::to_string(ev.clamped_modality1) + " scores clamped to [0, 1]" : "") +
                    ")"
              : "synthetic, drawn per seed: " + o.synthetic.describe())
      << " |\n";
  out << "| Stable part of modality 1 (ground truth) | frames >= "
      << (csv ? o.stable_from : o.synthetic.stable_from) << (csv ? " (--modality1-stable-from)" : "") << " |\n";
  out << "| Simulated modality | 4 phases of 140 frames, score clamp(mu + sigma z, 0, 1); p = 1: mu (l, m, h) = "
         "(0.15, 0.75, 0.90), sigma = (0.015, 0.030, 0.13); p = 2: mu = (0.25, 0.50, 0.80), sigma = (0.030, 0.050, "
         "0.15); z from std::mt19937_64(seed) by Box-Muller, the same z for every condition of a seed |\n";
  out << "| Seeds | " << seedsText(o) << "; modality 1 (synthetic) uses mt19937_64(seed XOR 0x9E3779B97F4A7C15) |\n";
  out << "| Fusion | FusionCore, epsilon = " << shortNumber(o.epsilon)
      << "; Ours = thesis mode (q = 0); Ours (q) = process noise q = " << shortNumber(o.process_noise) << " |\n";
  out << "| Sweep of q | ";
  for (std::size_t i = 0; i < o.sweep.size(); ++i)
  {
    out << (i ? ", " : "") << shortNumber(o.sweep[i]);
  }
  out << " |\n";
  out << "| Configurations | " << ev.results.size() << (o.grid ? " (the grid and any Table 2 row outside it)" : " (Table 2 rows only)")
      << " |\n";
  out << "| Ground truth | frame t positive when the simulated modality's phase has sigma = l and mu >= theta, or t is "
         "in modality 1's stable part |\n";
  out << "| Decision | score >= theta; a missing baseline (no modality delivered) decides 0 |\n";
  out << "| Metrics | eqs. 13-16; a ratio with a zero denominator is 0 (precision 0 when nothing is detected, the "
         "thesis' convention; recall 0 without positive frames; specificity 0 without negative frames) |\n";
  out << "| Spread | a ± b: mean and sample standard deviation (n - 1) over the seeds |\n";
  end(out, "configuration");
}

std::string consistencyText(const ThesisRow& r, std::size_t method, std::size_t truth_positives, bool readable)
{
  std::array<double, 4> printed{};
  for (std::size_t i = 0; i < 4; ++i)
  {
    printed[i] = r.cells[method * 4 + i].value;
  }
  const ConsistencyCheck c = checkConsistency(printed, kExperimentFrames, truth_positives, 0.0075);
  if (!c.consistent)
  {
    return "no matrix";
  }
  if (readable && c.consistent_with_truth)
  {
    return "yes";
  }
  const std::string range = c.min_positives == c.max_positives
                                ? std::to_string(c.min_positives)
                                : std::to_string(c.min_positives) + "-" + std::to_string(c.max_positives);
  return "P = " + range;
}

void writeThesisReading(std::ostream& out)
{
  const std::size_t stable_from = 300;  // the thesis' RGB trace
  begin(out, "thesis_reading");
  out << "| # | p | mu_s: thesis.txt -> read | sigma_s | theta | mu_p, sigma_p | W: thesis.txt -> read | Garbled cells: "
         "thesis.txt -> read | Reading | P (spec) | Ours | Average | Max |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ThesisRow& r : thesisTable2())
  {
    std::string garbled;
    for (std::size_t i = 0; i < 12; ++i)
    {
      if (r.cells[i].garbled())
      {
        garbled += std::string(garbled.empty() ? "" : "; ") + kMethodNames[i / 4] + " " + kMetricNames[i % 4] + " `" +
                   r.cells[i].raw + "` -> " + number(r.cells[i].value, 2);
      }
    }
    const std::size_t positives = r.readable ? truthPositives(r, stable_from) : 0;
    out << "| " << r.number << " | " << (r.readable ? std::to_string(r.condition.pattern) : "?") << " | "
        << (r.raw_means.empty() ? std::string("(empty)") : "`" + r.raw_means + "`") << " -> "
        << (r.readable ? r.condition.means : "?") << " | "
        << r.condition.stds << " | " << number(r.threshold, 2) << " | " << priorText(r.prior_mean, r.prior_std) << " | `"
        << r.raw_window << "` -> " << r.window << " | " << (garbled.empty() ? "-" : garbled) << " | " << r.reading << " | "
        << (r.readable ? std::to_string(positives) : "?");
    for (std::size_t m = 0; m < 3; ++m)
    {
      out << " | " << consistencyText(r, m, positives, r.readable);
    }
    out << " |\n";
  }
  out << "\nP (spec): positive frames of the specification's ground truth for the row (560 frames, modality 1 stable "
         "from frame 300). Ours / Average / Max: whether the row's four printed metrics can come from one confusion "
         "matrix of 560 frames (integer counts, every ratio within 0.0075 of the printed value): `yes` = with P (spec) "
         "positives; `P = a-b` = only with that many positive frames; `no matrix` = with none.\n";
  end(out, "thesis_reading");
}

void writeTable2(const Evaluation& ev, std::ostream& out)
{
  begin(out, "table2");
  out << "| # | p | mu_s | sigma_s | theta | mu_p, sigma_p | W | | Ours Acc | Prec | Rec | Spec | Average Acc | Prec | Rec "
         "| Spec | Max Acc | Prec | Rec | Spec |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ThesisRow& r : thesisTable2())
  {
    out << "| " << r.number << " | " << (r.readable ? std::to_string(r.condition.pattern) : "?") << " | "
        << (r.readable ? r.condition.means : "?") << " | " << r.condition.stds << " | " << number(r.threshold, 2) << " | "
        << priorText(r.prior_mean, r.prior_std) << " | " << r.window << " | thesis";
    for (const ThesisCell& c : r.cells)
    {
      out << " | " << number(c.value, 2) << (c.garbled() ? "*" : "");
    }
    out << " |\n| | | | | | | | reproduced";
    const std::size_t i = r.readable ? ev.find(configurationOf(r)) : ev.results.size();
    if (i == ev.results.size())
    {
      out << " | not reproduced: mu_s unreadable | | | | | | | | | | | |\n";
      continue;
    }
    const auto methods = thesisMethods(ev.results[i]);
    for (std::size_t k = 0; k < 12; ++k)
    {
      const std::string cell = meanStd(*methods[k / 4], k % 4);
      const bool far = std::fabs(asArray(methods[k / 4]->mean)[k % 4] - r.cells[k].value) > 0.10;
      out << " | " << (far ? "**" + cell + "**" : cell);
    }
    out << " |\n";
  }
  out << "\nthesis: the values of thesis.txt (* = a garbled cell, read as explained in the reading table). "
         "reproduced: mean ± sample std over the seeds; **bold** = more than 0.10 from the thesis' value. "
         "Ours = the method in thesis mode (q = 0).\n";
  end(out, "table2");
}

void writeTable2Q(const Evaluation& ev, std::ostream& out)
{
  const std::size_t kq = ev.noiseIndex(ev.options.process_noise);
  begin(out, "table2_q");
  out << "| # | p | mu_s | sigma_s | theta | mu_p, sigma_p | W | Ours (q = 0) Acc | Prec | Rec | Spec | Ours (q = "
      << shortNumber(ev.options.process_noise) << ") Acc | Prec | Rec | Spec |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ThesisRow& r : thesisTable2())
  {
    const std::size_t i = r.readable ? ev.find(configurationOf(r)) : ev.results.size();
    if (i == ev.results.size())
    {
      continue;
    }
    const ConfigurationResult& res = ev.results[i];
    out << "| " << r.number << " | " << r.condition.pattern << " | " << r.condition.means << " | " << r.condition.stds
        << " | " << number(r.threshold, 2) << " | " << priorText(r.prior_mean, r.prior_std) << " | " << r.window;
    for (std::size_t m = 0; m < 4; ++m)
    {
      out << " | " << meanStd(res.fused[0], m);
    }
    for (std::size_t m = 0; m < 4; ++m)
    {
      out << " | " << meanStd(res.fused[kq], m);
    }
    out << " |\n";
  }
  end(out, "table2_q");
}

// Claims of the thesis (docs/method.md section 7, thesis section 4.2.1), checked on the results.
struct ClaimContext
{
  const Evaluation& ev;
  const ConfigurationResult* get(int p, const char* means, const char* stds, double theta, std::size_t w,
                                 double prior) const
  {
    Configuration c;
    c.condition = Condition{ p, means, stds };
    c.threshold = theta;
    c.window = w;
    c.prior_mean = prior;
    c.prior_std = 0.05;
    const std::size_t i = ev.find(c);
    return i == ev.results.size() ? nullptr : &ev.results[i];
  }
};

std::string m2(double v)
{
  return number(v, 2);
}

void writeClaims(const Evaluation& ev, std::ostream& out)
{
  const ClaimContext ctx{ ev };
  const std::size_t kq = ev.noiseIndex(ev.options.process_noise);
  const std::size_t ks[2] = { 0, kq };
  const std::string qtext = "q = " + shortNumber(ev.options.process_noise);
  const double tie = 0.005;
  begin(out, "claims");
  out << "| Claim (thesis) | Thesis | Reproduced, Ours (q = 0) | Reproduced, Ours (" << qtext
      << ") | Verdict (q = 0) | Verdict (" << qtext << ") |\n";
  out << "|---|---|---|---|---|---|\n";
  auto verdict = [](bool holds, bool numbers) {
    return std::string(holds ? (numbers ? "holds, numbers reproduced" : "holds in direction") : "does not hold");
  };
  // One claim: text and verdict for q = 0 and for q.
  auto line = [&](const std::string& claim, const std::string& thesis, const std::array<std::string, 2>& text,
                  const std::array<std::string, 2>& verdicts) {
    out << "| " << claim << " | " << thesis << " | " << text[0] << " | " << text[1] << " | " << verdicts[0] << " | "
        << verdicts[1] << " |\n";
  };

  // 1, 2: the headline cell.
  if (const ConfigurationResult* h = ctx.get(1, "llll", "hhhh", 0.75, 5, 0.5))
  {
    std::array<std::string, 2> text, verdicts;
    const double a = h->average.mean.precision;
    for (std::size_t i = 0; i < 2; ++i)
    {
      const double o = h->fused[ks[i]].mean.precision;
      text[i] = "average " + m2(a) + " -> ours " + m2(o);
      verdicts[i] = verdict(o > a + tie, std::fabs(a) <= 0.05 && std::fabs(o - 1.0) <= 0.05);
    }
    line("Precision against average, p = 1, llll/hhhh, theta 0.75, W 5, prior (0.5, 0.05)", "average 0.00 -> ours 1.00",
         text, verdicts);
    const double x = h->maximum.mean.specificity;
    for (std::size_t i = 0; i < 2; ++i)
    {
      const double s = h->fused[ks[i]].mean.specificity;
      text[i] = "max " + m2(x) + " -> ours " + m2(s);
      verdicts[i] = verdict(s > x + tie, std::fabs(x - 0.89) <= 0.05 && std::fabs(s - 1.0) <= 0.05);
    }
    line("Specificity against max, same cell", "max 0.89 -> ours 1.00", text, verdicts);
  }

  // 3, 4: over every evaluated configuration.
  {
    std::array<std::size_t, 2> prec{}, spec{}, both{};
    std::array<double, 2> dacc_avg{}, dacc_max{};
    std::size_t n = 0, stable = 0;
    for (const ConfigurationResult& r : ev.results)
    {
      const bool high = r.configuration.condition.stds.find('h') != std::string::npos;
      n += high;
      stable += !high;
      for (std::size_t i = 0; i < 2; ++i)
      {
        const Summary& o = r.fused[ks[i]];
        if (high)
        {
          const bool p = o.mean.precision >= std::max(r.average.mean.precision, r.maximum.mean.precision) - tie;
          const bool s = o.mean.specificity >= std::max(r.average.mean.specificity, r.maximum.mean.specificity) - tie;
          prec[i] += p;
          spec[i] += s;
          both[i] += p && s;
        }
        else
        {
          dacc_avg[i] += std::fabs(o.mean.accuracy - r.average.mean.accuracy);
          dacc_max[i] += std::fabs(o.mean.accuracy - r.maximum.mean.accuracy);
        }
      }
    }
    if (n)
    {
      std::array<std::string, 2> text, verdicts;
      for (std::size_t i = 0; i < 2; ++i)
      {
        text[i] = "precision " + std::to_string(prec[i]) + ", specificity " + std::to_string(spec[i]) + ", both " +
                  std::to_string(both[i]) + " of " + std::to_string(n) + " configurations";
        verdicts[i] = both[i] == n ? "holds" : 4 * both[i] >= 3 * n ? "holds mostly" : "does not hold";
      }
      line("Higher precision and specificity than average and max in high-variance conditions (sigma_s with an h), "
           "every evaluated configuration, ties within 0.005",
           "\"consistently\"", text, verdicts);
    }
    if (stable)
    {
      std::array<std::string, 2> text, verdicts;
      for (std::size_t i = 0; i < 2; ++i)
      {
        const double a = dacc_avg[i] / static_cast<double>(stable), m = dacc_max[i] / static_cast<double>(stable);
        text[i] = "mean abs. accuracy difference to average " + m2(a) + ", to max " + m2(m) + " (" +
                  std::to_string(stable) + " configurations)";
        verdicts[i] = std::max(a, m) <= 0.05 ? "holds" : "does not hold";
      }
      line("Similar accuracy of the three methods in stable conditions (sigma_s without h)", "\"similar\"", text,
           verdicts);
    }
  }

  // 5-7: the comparisons of section 4.2.1 (W = 5, prior (0.5, 0.05) for both sides).
  struct Pair
  {
    const char* claim;
    const char* thesis;
    int p;
    const char* means_a;
    const char* stds_a;
    double theta_a;
    const char* means_b;
    const char* stds_b;
    double theta_b;
    int kind;  // 0: recall falls, precision kept; 1: recall rises, specificity kept; 2: recall falls, specificity rises
  };
  const Pair pairs[] = {
    { "Raising theta 0.75 -> 0.85 keeps precision, lowers recall (p = 2, lmhh/hmll)",
      "precision 1.00 -> 1.00, recall 0.85 -> 0.73", 2, "lmhh", "hmll", 0.75, "lmhh", "hmll", 0.85, 0 },
    { "Lowering theta 0.75 -> 0.65 raises recall, keeps specificity (p = 2, llmm/mmmm)",
      "recall 0.81 -> 0.85, specificity 1.00 -> 1.00", 2, "llmm", "mmmm", 0.75, "llmm", "mmmm", 0.65, 1 },
    { "More variance mlll -> mmmm lowers recall, raises specificity (p = 1, mhhh, theta 0.75)",
      "recall 0.94 -> 0.80 (table: 0.87), specificity 0.82 -> 0.95", 1, "mhhh", "mlll", 0.75, "mhhh", "mmmm", 0.75, 2 },
  };
  for (const Pair& pr : pairs)
  {
    const ConfigurationResult* a = ctx.get(pr.p, pr.means_a, pr.stds_a, pr.theta_a, 5, 0.5);
    const ConfigurationResult* b = ctx.get(pr.p, pr.means_b, pr.stds_b, pr.theta_b, 5, 0.5);
    if (!a || !b)
    {
      continue;
    }
    std::array<std::string, 2> text, verdicts;
    for (std::size_t i = 0; i < 2; ++i)
    {
      const Metrics& x = a->fused[ks[i]].mean;
      const Metrics& y = b->fused[ks[i]].mean;
      bool holds = false;
      text[i] = "recall " + m2(x.recall) + " -> " + m2(y.recall);
      if (pr.kind == 0)
      {
        text[i] = "precision " + m2(x.precision) + " -> " + m2(y.precision) + ", " + text[i];
        holds = y.recall < x.recall - tie && y.precision >= x.precision - tie;
      }
      else
      {
        text[i] += ", specificity " + m2(x.specificity) + " -> " + m2(y.specificity);
        holds = pr.kind == 1 ? y.recall > x.recall + tie && y.specificity >= x.specificity - 0.01
                             : y.recall < x.recall - tie && y.specificity > x.specificity + tie;
      }
      verdicts[i] = verdict(holds, false);
    }
    line(std::string(pr.claim) + ", W 5, prior (0.5, 0.05)", pr.thesis, text, verdicts);
  }

  // 8: the window, on the Table 2 rows that exist with W = 5 and W = 10.
  {
    std::array<double, 2> r5{}, r10{};
    std::array<std::size_t, 2> fewer{};
    double t5 = 0.0, t10 = 0.0;
    std::size_t n = 0;
    for (const ThesisRow& r : thesisTable2())
    {
      if (!r.readable || r.window != 10)
      {
        continue;
      }
      for (const ThesisRow& s : thesisTable2())
      {
        if (!s.readable || s.window != 5 || s.condition.label() != r.condition.label() || s.threshold != r.threshold ||
            s.prior_mean != r.prior_mean)
        {
          continue;
        }
        const std::size_t i5 = ev.find(configurationOf(s)), i10 = ev.find(configurationOf(r));
        if (i5 == ev.results.size() || i10 == ev.results.size())
        {
          continue;
        }
        ++n;
        t5 += s.cells[2].value;
        t10 += r.cells[2].value;
        for (std::size_t i = 0; i < 2; ++i)
        {
          const double a = ev.results[i5].fused[ks[i]].mean.recall, b = ev.results[i10].fused[ks[i]].mean.recall;
          r5[i] += a;
          r10[i] += b;
          fewer[i] += b < a - tie;
        }
      }
    }
    if (n)
    {
      const double d = static_cast<double>(n);
      std::array<std::string, 2> text, verdicts;
      for (std::size_t i = 0; i < 2; ++i)
      {
        text[i] = "mean recall " + m2(r5[i] / d) + " -> " + m2(r10[i] / d) + " (lower in " + std::to_string(fewer[i]) +
                  " of " + std::to_string(n) + ")";
        verdicts[i] = fewer[i] == n ? "holds in direction" : fewer[i] ? "holds partly" : "does not hold";
      }
      line("A longer window W = 10 lowers recall (the " + std::to_string(n) + " row pairs of Table 2 with W = 5 and 10)",
           "mean recall " + m2(t5 / d) + " -> " + m2(t10 / d), text, verdicts);
    }
  }
  end(out, "claims");
}

void writeSweep(const Evaluation& ev, std::ostream& out)
{
  begin(out, "sweep");
  out << "| Method | Acc | Prec | Rec | Spec | sigma_s with h: Prec and Spec >= both baselines | Headline cell (p 1, "
         "llll/hhhh, theta 0.75, W 5, prior 0.5): Acc | Prec | Rec | Spec |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|\n";
  Configuration head;
  head.condition = Condition{ 1, "llll", "hhhh" };
  const std::size_t hi = ev.find(head);
  auto row = [&](const std::string& name, bool compare, auto summaryOf) {
    Metrics sum;
    std::size_t n = 0, hv = 0, better = 0;
    for (const ConfigurationResult& r : ev.results)
    {
      const Summary& s = summaryOf(r);
      sum.accuracy += s.mean.accuracy;
      sum.precision += s.mean.precision;
      sum.recall += s.mean.recall;
      sum.specificity += s.mean.specificity;
      ++n;
      if (r.configuration.condition.stds.find('h') != std::string::npos)
      {
        ++hv;
        better += s.mean.precision >= std::max(r.average.mean.precision, r.maximum.mean.precision) - 0.005 &&
                  s.mean.specificity >= std::max(r.average.mean.specificity, r.maximum.mean.specificity) - 0.005;
      }
    }
    const double d = static_cast<double>(std::max<std::size_t>(n, 1));
    out << "| " << name << " | " << m2(sum.accuracy / d) << " | " << m2(sum.precision / d) << " | " << m2(sum.recall / d)
        << " | " << m2(sum.specificity / d) << " | "
        << (compare ? std::to_string(better) + " of " + std::to_string(hv) : std::string("-"));
    if (hi < ev.results.size())
    {
      for (std::size_t m = 0; m < 4; ++m)
      {
        out << " | " << meanStd(summaryOf(ev.results[hi]), m);
      }
    }
    else
    {
      out << " | | | |";
    }
    out << " |\n";
  };
  std::vector<double> shown = ev.options.sweep;
  if (std::find(shown.begin(), shown.end(), ev.options.process_noise) == shown.end())
  {
    shown.push_back(ev.options.process_noise);
  }
  std::sort(shown.begin(), shown.end());
  for (double q : shown)
  {
    const std::size_t k = ev.noiseIndex(q);
    row("Ours, q = " + shortNumber(q), true, [k](const ConfigurationResult& r) -> const Summary& { return r.fused[k]; });
  }
  row("Average", false, [](const ConfigurationResult& r) -> const Summary& { return r.average; });
  row("Max", false, [](const ConfigurationResult& r) -> const Summary& { return r.maximum; });
  out << "\nAcc..Spec: mean over the " << ev.results.size()
      << " evaluated configurations of the per-configuration mean over the seeds (the baselines do not depend on q).\n";
  end(out, "sweep");
}

void writeGrid(const Evaluation& ev, std::ostream& out)
{
  const std::size_t kq = ev.noiseIndex(ev.options.process_noise);
  begin(out, "grid");
  out << "| p | mu_s | sigma_s | theta | mu_p, sigma_p | W | P | Ours Acc | Prec | Rec | Spec | Ours (q = "
      << shortNumber(ev.options.process_noise)
      << ") Acc | Prec | Rec | Spec | Average Acc | Prec | Rec | Spec | Max Acc | Prec | Rec | Spec |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ConfigurationResult& r : ev.results)
  {
    const Configuration& c = r.configuration;
    out << "| " << c.condition.pattern << " | " << c.condition.means << " | " << c.condition.stds << " | "
        << number(c.threshold, 2) << " | " << priorText(c.prior_mean, c.prior_std) << " | " << c.window << " | "
        << r.positives;
    for (const Summary* s : { &r.fused[0], &r.fused[kq], &r.average, &r.maximum })
    {
      for (std::size_t m = 0; m < 4; ++m)
      {
        out << " | " << meanStd(*s, m);
      }
    }
    out << " |\n";
  }
  out << "\nP: ground-truth positive frames of 560.\n";
  end(out, "grid");
}
}  // namespace

void writeMarkdown(const Evaluation& ev, std::ostream& out)
{
  writeConfiguration(ev, out);
  writeThesisReading(out);
  writeTable2(ev, out);
  writeTable2Q(ev, out);
  writeClaims(ev, out);
  writeSweep(ev, out);
  writeGrid(ev, out);
}

namespace
{
void csvSummary(std::ostream& out, const Summary& s)
{
  const auto m = asArray(s.mean);
  const auto d = asArray(s.std);
  out << s.runs;
  for (std::size_t i = 0; i < 4; ++i)
  {
    out << ',' << number(m[i], 4) << ',' << number(d[i], 4);
  }
  out << ',' << number(s.tp, 2) << ',' << number(s.fp, 2) << ',' << number(s.tn, 2) << ',' << number(s.fn, 2);
}

void csvConfig(std::ostream& out, const Configuration& c)
{
  out << c.condition.pattern << ',' << c.condition.means << ',' << c.condition.stds << ',' << number(c.threshold, 2) << ','
      << number(c.prior_mean, 2) << ',' << number(c.prior_std, 2) << ',' << c.window;
}
}  // namespace

void writeCsv(const Evaluation& ev, std::ostream& out)
{
  out << "section,row,pattern,mu_s,sigma_s,theta,prior_mean,prior_std,window,positives,method,process_noise,seeds,"
         "acc_mean,acc_std,prec_mean,prec_std,rec_mean,rec_std,spec_mean,spec_std,tp_mean,fp_mean,tn_mean,fn_mean,"
         "thesis_acc,thesis_prec,thesis_rec,thesis_spec\n";
  const std::vector<Configuration> grid = ev.options.grid ? evaluationGrid() : std::vector<Configuration>();
  auto line = [&](const char* section, int row, const ConfigurationResult& r, const char* method, const std::string& q,
                  const Summary& s, const ThesisCell* thesis) {
    out << section << ',' << (row ? std::to_string(row) : "") << ',';
    csvConfig(out, r.configuration);
    out << ',' << r.positives << ',' << method << ',' << q << ',';
    csvSummary(out, s);
    for (std::size_t i = 0; i < 4; ++i)
    {
      out << ',' << (thesis ? number(thesis[i].value, 2) : "");
    }
    out << '\n';
  };
  for (const ConfigurationResult& r : ev.results)
  {
    if (std::find(grid.begin(), grid.end(), r.configuration) == grid.end())
    {
      continue;
    }
    for (std::size_t k = 0; k < ev.process_noises.size(); ++k)
    {
      line("grid", 0, r, "fused", shortNumber(ev.process_noises[k]), r.fused[k], nullptr);
    }
    line("grid", 0, r, "average", "", r.average, nullptr);
    line("grid", 0, r, "max", "", r.maximum, nullptr);
  }
  const std::size_t kq = ev.noiseIndex(ev.options.process_noise);
  for (const ThesisRow& t : thesisTable2())
  {
    const std::size_t i = t.readable ? ev.find(configurationOf(t)) : ev.results.size();
    if (i == ev.results.size())
    {
      continue;
    }
    const ConfigurationResult& r = ev.results[i];
    line("table2", t.number, r, "fused", "0", r.fused[0], &t.cells[0]);
    line("table2", t.number, r, "fused", shortNumber(ev.options.process_noise), r.fused[kq], nullptr);
    line("table2", t.number, r, "average", "", r.average, &t.cells[4]);
    line("table2", t.number, r, "max", "", r.maximum, &t.cells[8]);
  }
}

void writeTraces(const Evaluation& ev, const std::string& directory)
{
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec)
  {
    throw std::runtime_error("cannot create '" + directory + "': " + ec.message());
  }
  const EvaluationOptions& o = ev.options;
  std::size_t ignored = 0;
  const Modality1Trace m1 = loadModality1(o, o.first_seed, &ignored);
  const std::vector<double> z = standardNormals(o.first_seed);
  const std::vector<double> qs = { 0.0, o.process_noise };
  auto open = [&](const std::string& name, std::ofstream& f) {
    const std::string path = (std::filesystem::path(directory) / name).string();
    f.open(path);
    if (!f)
    {
      throw std::runtime_error("cannot write '" + path + "'");
    }
  };
  std::ofstream index;
  open("index.csv", index);
  index << "file,pattern,mu_s,sigma_s,theta,prior_mean,prior_std,window,process_noise,seed,stable_from\n";
  auto cell = [](double v) { return std::isnan(v) ? std::string() : number(v, 6); };
  for (const ConfigurationResult& r : ev.results)
  {
    const Configuration& c = r.configuration;
    const std::vector<double> sim = simulateModality(c.condition, z);
    const std::vector<bool> truth = groundTruth(c.condition, c.threshold, m1.stable_from);
    const RunTrace run = runMethods(parametersOf(c, o.epsilon), qs, m1.scores, sim);
    const std::string name = c.stem() + ".csv";
    std::ofstream f;
    open(name, f);
    f << "frame,modality1,simulated,truth,fused,fused_q,average,max\n";
    for (std::size_t t = 0; t < sim.size(); ++t)
    {
      f << t << ',' << cell(m1.scores[t]) << ',' << cell(sim[t]) << ',' << (truth[t] ? 1 : 0) << ','
        << cell(run.fused[0][t]) << ',' << cell(run.fused[1][t]) << ',' << cell(run.average[t]) << ','
        << cell(run.maximum[t]) << '\n';
    }
    index << name << ',';
    csvConfig(index, c);
    index << ',' << shortNumber(o.process_noise) << ',' << o.first_seed << ',' << m1.stable_from << '\n';
  }
}

// ---- The command line -----------------------------------------------------------------------------

std::string evaluateUsage()
{
  return "usage: evaluate [options]\n"
         "Reproduces the thesis' experiment (docs/method.md section 7) on the fusion core: the simulated modality\n"
         "(patterns 1, 2; four phases of 140 frames) paired with modality 1, the per-frame ground truth, and\n"
         "the method in thesis mode (q = 0), the method with process noise q, the average and the max\n"
         "baselines on identical inputs. Prints Markdown on stdout: the reading of the thesis' Table 2, the\n"
         "reproduced Table 2 beside it, the thesis' claims checked, a sweep of q and the full grid\n"
         "(p {1, 2} x every condition of Table 2 x theta {0.65, 0.75, 0.85} x W {5, 10} x three priors),\n"
         "each as mean ± std over the seeds.\n"
         "\n"
         "options:\n"
         "  --modality1 SOURCE              'synthetic' (default: the thesis' shape, drawn per seed) or a CSV\n"
         "                                  frame,detected,score,x,y,width,height (score_video); rows with\n"
         "                                  detected = 0 and frames without a row are missing; frames 0-559 used\n"
         "  --modality1-stable-from FRAME   first frame of the CSV trace's stable part (required with a CSV)\n"
         "  --seeds N                       number of seeds, N >= 1 (default 20)\n"
         "  --first-seed S                  seeds S .. S + N - 1 (default 1)\n"
         "  --process-noise Q               q of the method with process noise, >= 0 (default 1e-6)\n"
         "  --sweep Q1,Q2,...|none          values of q for the sweep (default 0,1e-8,1e-7,1e-6,1e-5,1e-4,1e-3)\n"
         "  --epsilon E                     added to every window variance, > 0 (default 1e-6)\n"
         "  --synthetic-stable-std S        std of the synthetic modality 1 in its stable part (default 0.02)\n"
         "  --table2-only                   evaluate only the rows of Table 2, not the full grid\n"
         "  --csv FILE                      also write every result as CSV to FILE\n"
         "  --traces DIR                    write per-frame traces of the first seed, one CSV per configuration\n"
         "                                  (frame,modality1,simulated,truth,fused,fused_q,average,max), and\n"
         "                                  DIR/index.csv\n"
         "  --help                          print this text and exit\n"
         "\n"
         "Output is deterministic: the same options give byte-identical output.\n"
         "exit status: 0 ok, 2 bad option or unreadable input (a one-line message on stderr)\n";
}

namespace
{
double optionDouble(const std::string& option, const std::string& text)
{
  double v = 0.0;
  if (!parseDouble(text, v) || !std::isfinite(v))
  {
    throw std::invalid_argument("option " + option + ": '" + text + "' is not a finite number");
  }
  return v;
}

std::size_t optionSize(const std::string& option, const std::string& text)
{
  std::size_t v = 0;
  if (!parseSize(text, v))
  {
    throw std::invalid_argument("option " + option + ": '" + text + "' is not a non-negative integer");
  }
  return v;
}
}  // namespace

EvaluationOptions parseEvaluateArguments(const std::vector<std::string>& args)
{
  EvaluationOptions o;
  static const char* with_value[] = { "--modality1", "--modality1-stable-from", "--seeds", "--first-seed",
                                      "--process-noise", "--sweep", "--epsilon", "--synthetic-stable-std", "--csv",
                                      "--traces" };
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h")
    {
      o.help = true;
      continue;
    }
    if (arg == "--table2-only")
    {
      o.grid = false;
      continue;
    }
    std::string name = arg, value;
    bool have_value = false;
    const auto eq = arg.find('=');
    if (arg.compare(0, 2, "--") == 0 && eq != std::string::npos)
    {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      have_value = true;
    }
    if (std::find_if(std::begin(with_value), std::end(with_value), [&](const char* k) { return name == k; }) ==
        std::end(with_value))
    {
      throw std::invalid_argument(arg.compare(0, 1, "-") == 0 ? "unknown option " + name + " (see --help)"
                                                              : "unexpected argument '" + arg + "' (see --help)");
    }
    if (!have_value)
    {
      if (i + 1 >= args.size())
      {
        throw std::invalid_argument("option " + name + " needs a value");
      }
      value = args[++i];
    }
    if (name == "--modality1")
    {
      if (value.empty())
      {
        throw std::invalid_argument("option --modality1 needs 'synthetic' or a CSV path");
      }
      o.modality1 = value;
    }
    else if (name == "--modality1-stable-from")
    {
      o.stable_from = optionSize(name, value);
      o.stable_from_given = true;
      if (o.stable_from > kExperimentFrames)
      {
        throw std::invalid_argument(parameterError("--modality1-stable-from", value, "a frame in [0, 560]"));
      }
    }
    else if (name == "--seeds")
    {
      o.seeds = optionSize(name, value);
      if (o.seeds < 1)
      {
        throw std::invalid_argument(parameterError("--seeds", value, "an integer >= 1"));
      }
    }
    else if (name == "--first-seed")
    {
      o.first_seed = optionSize(name, value);
    }
    else if (name == "--process-noise")
    {
      o.process_noise = optionDouble(name, value);
      if (o.process_noise < 0.0)
      {
        throw std::invalid_argument(parameterError("--process-noise", value, "finite and >= 0"));
      }
    }
    else if (name == "--sweep")
    {
      o.sweep.clear();
      if (value != "none")
      {
        std::string item;
        std::istringstream ss(value);
        while (std::getline(ss, item, ','))
        {
          const double q = optionDouble(name, trim(item));
          if (q < 0.0)
          {
            throw std::invalid_argument(parameterError("--sweep", item, "a list of finite values >= 0, or none"));
          }
          o.sweep.push_back(q);
        }
        if (o.sweep.empty())
        {
          throw std::invalid_argument("option --sweep needs a list of values or none");
        }
      }
    }
    else if (name == "--epsilon")
    {
      o.epsilon = optionDouble(name, value);
      if (!(o.epsilon > 0.0))
      {
        throw std::invalid_argument(parameterError("--epsilon", value, "finite and > 0"));
      }
    }
    else if (name == "--synthetic-stable-std")
    {
      o.synthetic.stable_std = optionDouble(name, value);
      o.synthetic_given = true;
      if (o.synthetic.stable_std < 0.0)
      {
        throw std::invalid_argument(parameterError("--synthetic-stable-std", value, "finite and >= 0"));
      }
    }
    else if (name == "--csv")
    {
      o.csv = value;
    }
    else if (name == "--traces")
    {
      o.traces = value;
    }
  }
  if (!o.help)
  {
    if (o.modality1 != "synthetic" && !o.stable_from_given)
    {
      throw std::invalid_argument("--modality1 " + o.modality1 +
                                  " needs --modality1-stable-from FRAME (the first frame of its stable part)");
    }
    if (o.modality1 != "synthetic" && o.synthetic_given)
    {
      throw std::invalid_argument("--synthetic-stable-std is for the synthetic modality 1, not for a CSV trace");
    }
    if (o.modality1 == "synthetic" && o.stable_from_given)
    {
      throw std::invalid_argument("--modality1-stable-from is for a CSV trace; the synthetic trace is stable from "
                                  "frame " + std::to_string(o.synthetic.stable_from));
    }
  }
  return o;
}

int evaluateMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
  EvaluationOptions options;
  try
  {
    options = parseEvaluateArguments(args);
  }
  catch (const std::invalid_argument& e)
  {
    err << "evaluate: " << e.what() << "\n";
    return 2;
  }
  if (options.help)
  {
    out << evaluateUsage();
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  try
  {
    const Evaluation ev = evaluate(options);
    writeMarkdown(ev, out);
    out.flush();
    if (!options.csv.empty())
    {
      std::ofstream csv(options.csv);
      if (!csv)
      {
        throw std::runtime_error("cannot write '" + options.csv + "'");
      }
      writeCsv(ev, csv);
    }
    if (!options.traces.empty())
    {
      writeTraces(ev, options.traces);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    err << "evaluate: " << ev.results.size() << " configurations x " << options.seeds << " seeds x "
        << ev.process_noises.size() << " values of q (+ average, max), modality 1 " << options.modality1;
    if (ev.ignored_rows)
    {
      err << " (" << ev.ignored_rows << " rows at frames >= 560 ignored)";
    }
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f", seconds);
    err << "; " << buf << " s\n";
  }
  catch (const std::exception& e)
  {
    out.flush();
    err << "evaluate: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace reliability_fusion
