// The robot mode in the report (docs/method.md section 8): on the thesis' protocol (Table 2 rows and
// the grid, eqs. 12-16) beside the thesis mode and the baselines, and on the robot scenario suite.
#include <algorithm>
#include <cmath>
#include <functional>
#include <ostream>

#include "report_format.h"

namespace reliability_fusion
{
namespace report
{

namespace
{
void writeRobotConfiguration(const Evaluation& ev, std::ostream& out)
{
  const FusionParameters r = FusionParameters::robotDefaults();
  const FusionParameters t = FusionParameters::thesisDefaults();
  const ScenarioEvaluation& s = ev.scenarios;
  begin(out, "robot_configuration");
  out << "| Setting | Value |\n|---|---|\n";
  out << "| Robot mode on the thesis' protocol | FusionCore in robot mode: the package's robot defaults with the "
         "configuration's W, prior, theta and epsilon; process noise rate "
      << shortNumber(r.process_noise_rate) << " per s, variance floor " << shortNumber(r.variance_floor)
      << "; decision: estimate >= theta (eq. 12) |\n";
  out << "| Frames | " << shortNumber(kFrameRate)
      << " per second: frame t is stamped t / " << shortNumber(kFrameRate)
      << " s and the fusion steps at that time |\n";
  out << "| Modality 1 not detected | a \"not detected\" message: the robot mode fuses a score of 0 with the "
         "modality's reliability; the thesis mode and the baselines treat it as missing |\n";
  if (s.variants.empty())
  {
    out << "| Scenario suite | not run (--scenario-seeds 0) |\n";
    end(out, "robot_configuration");
    return;
  }
  const Scenario scenario = makeRobotScenario(s.variants[0].options);
  out << "| Scenario suite | ";
  for (std::size_t i = 0; i < scenario.phases.size(); ++i)
  {
    const ScenarioPhase& p = scenario.phases[i];
    out << (i ? ", " : "") << p.name << " " << shortNumber(p.start) << "-" << shortNumber(p.end) << " s";
  }
  const ScenarioOptions& o = s.variants[0].options;
  out << "; camera " << shortNumber(o.camera_rate) << " Hz, cloud " << shortNumber(o.cloud_rate)
      << " Hz; every score reaches the fusion 0.03 s after its stamp; the fusion steps at 15 Hz |\n";
  out << "| Scenario methods | robot mode: the package's robot defaults (W " << r.window << ", prior ("
      << shortNumber(r.prior_mean) << ", " << shortNumber(r.prior_std) << "), rate " << shortNumber(r.process_noise_rate)
      << " per s, floor " << shortNumber(r.variance_floor) << ", CLEAR when mean + " << shortNumber(r.clear_confidence)
      << " std < " << shortNumber(r.slow_threshold) << ", blind: " << toString(r.blind_level)
      << "); thesis mode: the thesis' defaults (W " << t.window << ", prior (" << shortNumber(t.prior_mean) << ", "
      << shortNumber(t.prior_std) << "), not detected = missing), q = 0 and q = " << shortNumber(s.process_noise)
      << " per step, and as tuned by hand in the robot-mode issue (not detected = 0, q = "
      << shortNumber(kHandFixProcessNoise) << " per step); average and max: of each fresh modality's newest score (not detected = 0), no fresh score = "
         "no value; thesis mode and baselines judged with the graded levels (slow at "
      << shortNumber(t.slow_threshold) << ", brake at " << shortNumber(t.brake_threshold) << "; no value = CLEAR) |\n";
  out << "| Scenario seeds | " << seedsText(s.seeds, s.first_seed) << " per noise variant |\n";
  end(out, "robot_configuration");
}

void writeRobotTable2(const Evaluation& ev, std::ostream& out)
{
  const std::size_t kq = ev.noiseIndex(ev.options.process_noise);
  const std::string q = shortNumber(ev.options.process_noise);
  begin(out, "robot_table2");
  out << "| # | p | mu_s | sigma_s | theta | mu_p, sigma_p | W | P | Ours (q = 0) Acc | Prec | Rec | Spec | Ours (q = " << q
      << ") Acc | Prec | Rec | Spec | Robot Acc | Prec | Rec | Spec |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ThesisRow& r : ev.thesis.table)
  {
    const ConfigurationResult* res = resultOf(ev, r);
    if (!res)
    {
      continue;
    }
    out << "| " << r.number << " | " << r.condition.pattern << " | " << r.condition.means << " | " << r.condition.stds
        << " | " << number(r.threshold, 2) << " | " << priorText(r.prior_mean, r.prior_std) << " | " << r.window << " | "
        << res->positives;
    for (const Summary* s : { &res->fused[0], &res->fused[kq], &res->robot })
    {
      for (std::size_t m = 0; m < 4; ++m)
      {
        out << " | " << meanStd(*s, m);
      }
    }
    out << " |\n";
  }
  out << "\nMean ± sample std over the seeds. Ours = the method in thesis mode; Robot = the robot mode on the same "
         "inputs (modality 1's missing frames are \"not detected\" messages).\n";
  end(out, "robot_table2");
}

using SummaryOf = std::function<const Summary&(const ConfigurationResult&)>;

/// Grid means of one method: all configurations, those with an h in sigma_s, those without.
void writeGridMeans(const Evaluation& ev, const std::string& name, const SummaryOf& summaryOf, std::ostream& out)
{
  std::array<double, 4> all{};
  double high = 0.0, low = 0.0;
  std::size_t n_high = 0, n_low = 0;
  for (const ConfigurationResult& r : ev.results)
  {
    const std::array<double, 4> m = asArray(summaryOf(r).mean);
    for (std::size_t k = 0; k < 4; ++k)
      all[k] += m[k];
    const bool h = r.configuration.condition.stds.find('h') != std::string::npos;
    (h ? high : low) += m[0];
    ++(h ? n_high : n_low);
  }
  const double n = static_cast<double>(std::max<std::size_t>(ev.results.size(), 1));
  out << "| " << name;
  for (double v : all)
    out << " | " << m2(v / n);
  out << " | " << (n_high ? m2(high / static_cast<double>(n_high)) : "-") << " | "
      << (n_low ? m2(low / static_cast<double>(n_low)) : "-") << " |\n";
}

/// Configurations where the robot mode is higher / lower / within 0.005 of another method, per metric.
void writeComparison(const Evaluation& ev, const std::string& name, const SummaryOf& other, std::ostream& out)
{
  out << "| " << name;
  for (std::size_t k = 0; k < 4; ++k)
  {
    std::size_t higher = 0, lower = 0, tie = 0;
    for (const ConfigurationResult& r : ev.results)
    {
      const double d = asArray(r.robot.mean)[k] - asArray(other(r).mean)[k];
      ++(d > 0.005 ? higher : d < -0.005 ? lower : tie);
    }
    out << " | " << higher << " / " << lower << " / " << tie;
  }
  out << " |\n";
}

void writeRobotGrid(const Evaluation& ev, std::ostream& out)
{
  const std::size_t kq = ev.noiseIndex(ev.options.process_noise);
  const std::string q = "Ours (q = " + shortNumber(ev.options.process_noise) + ")";
  const std::vector<std::pair<std::string, SummaryOf>> methods = {
    { "Ours (q = 0)", [](const ConfigurationResult& r) -> const Summary& { return r.fused[0]; } },
    { q, [kq](const ConfigurationResult& r) -> const Summary& { return r.fused[kq]; } },
    { "Robot", [](const ConfigurationResult& r) -> const Summary& { return r.robot; } },
    { "Average", [](const ConfigurationResult& r) -> const Summary& { return r.average; } },
    { "Max", [](const ConfigurationResult& r) -> const Summary& { return r.maximum; } },
  };
  begin(out, "robot_grid");
  out << "| Method | Acc | Prec | Rec | Spec | Acc, sigma_s with h | Acc, sigma_s without h |\n";
  out << "|---|---|---|---|---|---|---|\n";
  for (const auto& m : methods)
    writeGridMeans(ev, m.first, m.second, out);
  out << "\nMeans over the " << ev.results.size() << " evaluated configurations of the per-configuration mean over the "
      << "seeds.\n\n";
  out << "| Robot against | Acc: higher / lower / within 0.005 | Prec | Rec | Spec |\n|---|---|---|---|---|\n";
  for (const auto& m : methods)
  {
    if (m.first != "Robot")
      writeComparison(ev, m.first, m.second, out);
  }
  out << "\nCounts of configurations (of " << ev.results.size() << ").\n";
  end(out, "robot_grid");
}

// ---- The scenario suite -----------------------------------------------------------------------

/// A time over the seeds (infinity: never): "0.27 (max 0.33)", "never", "0.27 (max 0.33); never in 2".
std::string timeCell(const std::vector<double>& values)
{
  std::vector<double> finite;
  for (double v : values)
  {
    if (std::isfinite(v))
      finite.push_back(v);
  }
  const std::size_t never = values.size() - finite.size();
  if (finite.empty())
  {
    return "never";
  }
  double sum = 0.0;
  for (double v : finite)
    sum += v;
  std::string s = m2(sum / static_cast<double>(finite.size())) + " (max " +
                  m2(*std::max_element(finite.begin(), finite.end())) + ")";
  return never ? s + "; never in " + std::to_string(never) : s;
}

/// A share over the seeds: "0.95 (min 0.90)" (or max, for a share that should be small).
std::string shareCell(const std::vector<double>& values, bool worst_is_max)
{
  if (values.empty())
  {
    return "-";
  }
  double sum = 0.0;
  for (double v : values)
    sum += v;
  const double worst = worst_is_max ? *std::max_element(values.begin(), values.end())
                                    : *std::min_element(values.begin(), values.end());
  return m2(sum / static_cast<double>(values.size())) + (worst_is_max ? " (max " : " (min ") + m2(worst) + ")";
}

struct VerdictRow
{
  const char* what;
  const char* target;
  enum Kind { Time, Share, WorstMax } kind;
  double ScenarioVerdict::*field;
};

const VerdictRow kVerdictRows[] = {
  { "nobody: CLEAR share (after 1 s)", "1", VerdictRow::Share, &ScenarioVerdict::nobody_clear_share },
  { "person appears: first BRAKE after, s", "<= 0.5", VerdictRow::Time, &ScenarioVerdict::onset },
  { "person present: BRAKE share (after 1 s)", "-", VerdictRow::Share, &ScenarioVerdict::person_brake_share },
  { "person leaves: CLEAR for good after, s", "<= 1.5", VerdictRow::Time, &ScenarioVerdict::gone_clear },
  { "sensors die: not CLEAR for good after, s", "<= 1", VerdictRow::Time, &ScenarioVerdict::blind_not_clear },
  { "sensors return, nobody: CLEAR for good after, s", "<= 1.5", VerdictRow::Time, &ScenarioVerdict::return_clear },
  { "camera false alarms: BRAKE share", "< 0.1", VerdictRow::WorstMax, &ScenarioVerdict::false_brake_share },
  { "noisy camera, steady cloud: steps with w_cloud > w_camera (after 3 s)", "1", VerdictRow::Share,
    &ScenarioVerdict::steady_weight_share },
};

std::string verdictCell(const std::vector<ScenarioVerdict>& verdicts, const VerdictRow& row, std::size_t method)
{
  const bool baseline = method >= static_cast<std::size_t>(ScenarioMethod::Average);
  if (baseline && row.field == &ScenarioVerdict::steady_weight_share)
  {
    return "- (no weights)";
  }
  std::vector<double> values;
  for (const ScenarioVerdict& v : verdicts)
    values.push_back(v.*(row.field));
  return row.kind == VerdictRow::Time ? timeCell(values) : shareCell(values, row.kind == VerdictRow::WorstMax);
}

void writeScenarioVariant(const ScenarioEvaluation& s, std::size_t index, std::ostream& out)
{
  const ScenarioVariant& v = s.variants[index];
  const std::string name = "scenarios_" + std::to_string(index);
  begin(out, name.c_str());
  out << "| " << v.name << " (" << v.description << ") | target";
  for (std::size_t m = 0; m < kScenarioMethods; ++m)
    out << " | " << scenarioMethodLabel(m, s.process_noise);
  out << " |\n|---|---";
  for (std::size_t m = 0; m < kScenarioMethods; ++m)
    out << "|---";
  out << "|\n";
  for (const VerdictRow& row : kVerdictRows)
  {
    out << "| " << row.what << " | " << row.target;
    for (std::size_t m = 0; m < kScenarioMethods; ++m)
      out << " | " << verdictCell(v.verdicts[m], row, m);
    out << " |\n";
  }
  out << "| every target met (seeds) | all";
  for (std::size_t m = 0; m < kScenarioMethods; ++m)
  {
    const auto met = std::count_if(v.verdicts[m].begin(), v.verdicts[m].end(),
                                   [](const ScenarioVerdict& x) { return x.meetsTargets(); });
    out << " | " << met << " of " << v.verdicts[m].size();
  }
  out << " |\n\nTimes: mean over the seeds where it happened (max); never = not before the phase's end. Shares: mean "
         "(worst seed).\n";
  end(out, name.c_str());
}
}  // namespace

void writeRobotSections(const Evaluation& ev, std::ostream& out)
{
  writeRobotConfiguration(ev, out);
  writeRobotTable2(ev, out);
  writeRobotGrid(ev, out);
  for (std::size_t i = 0; i < ev.scenarios.variants.size(); ++i)
  {
    writeScenarioVariant(ev.scenarios, i, out);
  }
}

}  // namespace report
}  // namespace reliability_fusion
