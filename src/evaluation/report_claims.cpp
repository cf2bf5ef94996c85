// The thesis' claims (docs/method.md section 7, thesis section 4.2.1) checked on the results. The
// thesis' numbers come from its Table 2 and from the comparisons of its text, as read from the data
// files (thesis_table.h).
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
constexpr double kTie = 0.005;  ///< "higher" means higher by more than this

/// The thesis' headline example (docs/method.md section 7): p = 1, llll/hhhh, theta 0.75, W 5, prior (0.5, 0.05).
Configuration headlineCell()
{
  Configuration c;
  c.condition = Condition{ 1, "llll", "hhhh" };
  return c;
}

std::string verdict(bool holds, bool numbers)
{
  return holds ? (numbers ? "holds, numbers reproduced" : "holds in direction") : "does not hold";
}

/// Writes the claims table: one line per claim, the thesis' value, the reproduction with q = 0 and
/// with the run's q, and both verdicts.
struct ClaimWriter
{
  const Evaluation& ev;
  std::ostream& out;
  std::array<std::size_t, 2> ks;  ///< indices of q = 0 and of the run's q in ev.process_noises

  const ConfigurationResult* get(const Configuration& c) const
  {
    const std::size_t i = ev.find(c);
    return i == ev.results.size() ? nullptr : &ev.results[i];
  }
  /// The readable Table 2 row of a configuration, or nullptr.
  const ThesisRow* row(const Configuration& c) const
  {
    for (const ThesisRow& r : ev.thesis.table)
    {
      if (r.readable && configurationOf(r) == c)
        return &r;
    }
    return nullptr;
  }
  void line(const std::string& claim, const std::string& thesis, const std::array<std::string, 2>& text,
            const std::array<std::string, 2>& verdicts) const
  {
    out << "| " << claim << " | " << thesis << " | " << text[0] << " | " << text[1] << " | " << verdicts[0] << " | "
        << verdicts[1] << " |\n";
  }
};

// Claims 1, 2: the headline cell against Table 2's numbers for it.
void headlineClaims(const ClaimWriter& w)
{
  const ConfigurationResult* h = w.get(headlineCell());
  const ThesisRow* t = w.row(headlineCell());
  if (!h || !t)
  {
    return;
  }
  const double thesis_ours_prec = t->cells[1].value, thesis_avg_prec = t->cells[5].value;
  const double thesis_ours_spec = t->cells[3].value, thesis_max_spec = t->cells[11].value;
  std::array<std::string, 2> text, verdicts;
  const double a = h->average.mean.precision;
  for (std::size_t i = 0; i < 2; ++i)
  {
    const double o = h->fused[w.ks[i]].mean.precision;
    text[i] = "average " + m2(a) + " -> ours " + m2(o);
    verdicts[i] = verdict(o > a + kTie, std::fabs(a - thesis_avg_prec) <= 0.05 && std::fabs(o - thesis_ours_prec) <= 0.05);
  }
  w.line("Precision against average, p = 1, llll/hhhh, theta 0.75, W 5, prior (0.5, 0.05)",
         "average " + m2(thesis_avg_prec) + " -> ours " + m2(thesis_ours_prec), text, verdicts);
  const double x = h->maximum.mean.specificity;
  for (std::size_t i = 0; i < 2; ++i)
  {
    const double s = h->fused[w.ks[i]].mean.specificity;
    text[i] = "max " + m2(x) + " -> ours " + m2(s);
    verdicts[i] = verdict(s > x + kTie, std::fabs(x - thesis_max_spec) <= 0.05 && std::fabs(s - thesis_ours_spec) <= 0.05);
  }
  w.line("Specificity against max, same cell", "max " + m2(thesis_max_spec) + " -> ours " + m2(thesis_ours_spec), text,
         verdicts);
}

// Claims 3, 4: over every evaluated configuration.
void overallClaims(const ClaimWriter& w)
{
  std::array<std::size_t, 2> prec{}, spec{}, both{};
  std::array<double, 2> dacc_avg{}, dacc_max{};
  std::size_t n = 0, stable = 0;
  for (const ConfigurationResult& r : w.ev.results)
  {
    const bool high = r.configuration.condition.stds.find('h') != std::string::npos;
    n += high;
    stable += !high;
    for (std::size_t i = 0; i < 2; ++i)
    {
      const Summary& o = r.fused[w.ks[i]];
      if (high)
      {
        const bool p = o.mean.precision >= std::max(r.average.mean.precision, r.maximum.mean.precision) - kTie;
        const bool s = o.mean.specificity >= std::max(r.average.mean.specificity, r.maximum.mean.specificity) - kTie;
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
  std::array<std::string, 2> text, verdicts;
  if (n)
  {
    for (std::size_t i = 0; i < 2; ++i)
    {
      text[i] = "precision " + std::to_string(prec[i]) + ", specificity " + std::to_string(spec[i]) + ", both " +
                std::to_string(both[i]) + " of " + std::to_string(n) + " configurations";
      verdicts[i] = both[i] == n ? "holds" : 4 * both[i] >= 3 * n ? "holds mostly" : "does not hold";
    }
    w.line("Higher precision and specificity than average and max in high-variance conditions (sigma_s with an h), "
           "every evaluated configuration, ties within 0.005",
           "\"consistently\"", text, verdicts);
  }
  if (stable)
  {
    for (std::size_t i = 0; i < 2; ++i)
    {
      const double a = dacc_avg[i] / static_cast<double>(stable), m = dacc_max[i] / static_cast<double>(stable);
      text[i] = "mean abs. accuracy difference to average " + m2(a) + ", to max " + m2(m) + " (" +
                std::to_string(stable) + " configurations)";
      verdicts[i] = std::max(a, m) <= 0.05 ? "holds" : "does not hold";
    }
    w.line("Similar accuracy of the three methods in stable conditions (sigma_s without h)", "\"similar\"", text,
           verdicts);
  }
}

const char* const kQuotedNames[3] = { "precision", "recall", "specificity" };
const std::size_t kQuotedCells[3] = { 1, 2, 3 };  ///< their cells in a Table 2 row (the method's)

double metricOf(const Metrics& m, std::size_t quoted)
{
  return quoted == 0 ? m.precision : quoted == 1 ? m.recall : m.specificity;
}

/// The metrics a rule compares, in the order precision, recall, specificity.
std::vector<std::size_t> ruleMetrics(ClaimRule rule)
{
  return rule == ClaimRule::RecallFallsPrecisionKept ? std::vector<std::size_t>{ 0, 1 }
                                                     : std::vector<std::size_t>{ 1, 2 };
}

/// "0.94" and, when Table 2 has the configuration with another value, " (table: 0.87)".
std::string quotedValue(const ClaimWriter& w, const Configuration& c, double value, std::size_t quoted)
{
  std::string s = m2(value);
  if (const ThesisRow* r = w.row(c))
  {
    const double table = r->cells[kQuotedCells[quoted]].value;
    if (std::fabs(table - value) > 0.005)
      s += " (table: " + m2(table) + ")";
  }
  return s;
}

bool claimHolds(ClaimRule rule, const Metrics& x, const Metrics& y)
{
  switch (rule)
  {
    case ClaimRule::RecallFallsPrecisionKept:
      return y.recall < x.recall - kTie && y.precision >= x.precision - kTie;
    case ClaimRule::RecallRisesSpecificityKept:
      return y.recall > x.recall + kTie && y.specificity >= x.specificity - 0.01;
    case ClaimRule::RecallFallsSpecificityRises:
      break;
  }
  return y.recall < x.recall - kTie && y.specificity > x.specificity + kTie;
}

// Claims 5-7: the comparisons of the thesis' text (data/thesis_claims.csv).
void textClaims(const ClaimWriter& w)
{
  for (const ThesisClaim& claim : w.ev.thesis.claims)
  {
    Configuration ca, cb;
    ca.condition = claim.a;
    cb.condition = claim.b;
    ca.threshold = claim.threshold_a;
    cb.threshold = claim.threshold_b;
    for (Configuration* c : { &ca, &cb })
    {
      c->window = claim.window;
      c->prior_mean = claim.prior_mean;
      c->prior_std = claim.prior_std;
    }
    const ConfigurationResult* a = w.get(ca);
    const ConfigurationResult* b = w.get(cb);
    if (!a || !b)
    {
      continue;
    }
    std::string thesis;
    for (std::size_t k = 0; k < 3; ++k)
    {
      if (!std::isnan(claim.quoted_a[k]))
      {
        thesis += std::string(thesis.empty() ? "" : ", ") + kQuotedNames[k] + " " +
                  quotedValue(w, ca, claim.quoted_a[k], k) + " -> " + quotedValue(w, cb, claim.quoted_b[k], k);
      }
    }
    std::array<std::string, 2> text, verdicts;
    for (std::size_t i = 0; i < 2; ++i)
    {
      const Metrics& x = a->fused[w.ks[i]].mean;
      const Metrics& y = b->fused[w.ks[i]].mean;
      for (std::size_t k : ruleMetrics(claim.rule))
      {
        text[i] += std::string(text[i].empty() ? "" : ", ") + kQuotedNames[k] + " " + m2(metricOf(x, k)) + " -> " +
                   m2(metricOf(y, k));
      }
      verdicts[i] = verdict(claimHolds(claim.rule, x, y), false);
    }
    w.line(claim.claim + ", W " + std::to_string(claim.window) + ", prior (" + shortNumber(claim.prior_mean) + ", " +
               shortNumber(claim.prior_std) + ")",
           thesis, text, verdicts);
  }
}

// Claim 8: the window, on the Table 2 rows that exist with W = 5 and W = 10.
void windowClaim(const ClaimWriter& w)
{
  std::array<double, 2> r5{}, r10{};
  std::array<std::size_t, 2> fewer{};
  double t5 = 0.0, t10 = 0.0;
  std::size_t n = 0;
  for (const ThesisRow& r : w.ev.thesis.table)
  {
    for (const ThesisRow& s : w.ev.thesis.table)
    {
      if (!r.readable || r.window != 10 || !s.readable || s.window != 5 ||
          s.condition.label() != r.condition.label() || s.threshold != r.threshold || s.prior_mean != r.prior_mean)
      {
        continue;
      }
      const ConfigurationResult* a = w.get(configurationOf(s));
      const ConfigurationResult* b = w.get(configurationOf(r));
      if (!a || !b)
      {
        continue;
      }
      ++n;
      t5 += s.cells[2].value;
      t10 += r.cells[2].value;
      for (std::size_t i = 0; i < 2; ++i)
      {
        const double x = a->fused[w.ks[i]].mean.recall, y = b->fused[w.ks[i]].mean.recall;
        r5[i] += x;
        r10[i] += y;
        fewer[i] += y < x - kTie;
      }
    }
  }
  if (!n)
  {
    return;
  }
  const double d = static_cast<double>(n);
  std::array<std::string, 2> text, verdicts;
  for (std::size_t i = 0; i < 2; ++i)
  {
    text[i] = "mean recall " + m2(r5[i] / d) + " -> " + m2(r10[i] / d) + " (lower in " + std::to_string(fewer[i]) +
              " of " + std::to_string(n) + ")";
    verdicts[i] = fewer[i] == n ? "holds in direction" : fewer[i] ? "holds partly" : "does not hold";
  }
  w.line("A longer window W = 10 lowers recall (the " + std::to_string(n) + " row pairs of Table 2 with W = 5 and 10)",
         "mean recall " + m2(t5 / d) + " -> " + m2(t10 / d), text, verdicts);
}
}  // namespace

void writeClaims(const Evaluation& ev, std::ostream& out)
{
  const ClaimWriter w{ ev, out, { 0, ev.noiseIndex(ev.options.process_noise) } };
  const std::string qtext = "q = " + shortNumber(ev.options.process_noise);
  begin(out, "claims");
  out << "| Claim (thesis) | Thesis | Reproduced, Ours (q = 0) | Reproduced, Ours (" << qtext
      << ") | Verdict (q = 0) | Verdict (" << qtext << ") |\n";
  out << "|---|---|---|---|---|---|\n";
  headlineClaims(w);
  overallClaims(w);
  textClaims(w);
  windowClaim(w);
  end(out, "claims");
}

}  // namespace report
}  // namespace reliability_fusion
