// The tables of the evaluation report: the run's configuration, the reading of the thesis' Table 2,
// Table 2 reproduced, the sweep of q and the full grid (docs/method.md section 7).
#include "reliability_fusion/evaluation/report.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "report_format.h"

namespace reliability_fusion
{
namespace report
{

namespace
{
/// Summaries of the three thesis methods (Ours = q = 0) of a result.
std::array<const Summary*, 3> thesisMethods(const ConfigurationResult& r)
{
  return { &r.fused[0], &r.average, &r.maximum };
}
}  // namespace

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
  out << "| Seeds | " << seedsText(o.seeds, o.first_seed) << "; modality 1 (synthetic) uses mt19937_64(seed XOR 0x9E3779B97F4A7C15) |\n";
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

namespace
{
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

}  // namespace

void writeThesisReading(const Evaluation& ev, std::ostream& out)
{
  const std::size_t stable_from = 300;  // the thesis' RGB trace
  begin(out, "thesis_reading");
  out << "| # | p | mu_s: thesis.txt -> read | sigma_s | theta | mu_p, sigma_p | W: thesis.txt -> read | Garbled cells: "
         "thesis.txt -> read | Reading | P (spec) | Ours | Average | Max |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ThesisRow& r : ev.thesis.table)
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
  for (const ThesisRow& r : ev.thesis.table)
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
  for (const ThesisRow& r : ev.thesis.table)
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

}  // namespace report

void writeMarkdown(const Evaluation& ev, std::ostream& out)
{
  report::writeConfiguration(ev, out);
  report::writeThesisReading(ev, out);
  report::writeTable2(ev, out);
  report::writeTable2Q(ev, out);
  report::writeClaims(ev, out);
  report::writeSweep(ev, out);
  report::writeGrid(ev, out);
  report::writeRobotSections(ev, out);
}

}  // namespace reliability_fusion
