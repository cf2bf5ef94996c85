// The evaluation's CSV outputs: every result, the scenario verdicts and the per-frame traces.
#include "reliability_fusion/evaluation/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "report_format.h"

namespace reliability_fusion
{

using report::number;
using report::shortNumber;

namespace
{
void csvSummary(std::ostream& out, const Summary& s)
{
  const auto m = report::asArray(s.mean);
  const auto d = report::asArray(s.std);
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

/// A text cell, quoted when it holds a comma or a quote (RFC 4180).
std::string textCell(const std::string& text)
{
  if (text.find_first_of(",\"") == std::string::npos)
  {
    return text;
  }
  std::string out = "\"";
  for (char c : text)
  {
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return out + "\"";
}

/// The lines of ScenarioVerdict::describe() that missed their target, without the "MISSED", joined by "; ".
std::string missedTargets(const ScenarioVerdict& v)
{
  std::string out, line;
  std::istringstream lines(v.describe());
  while (std::getline(lines, line))
  {
    const std::size_t at = line.rfind(": MISSED");
    if (at == std::string::npos)
      continue;
    std::string text;
    for (std::size_t i = 0; i < at; ++i)  // collapse the column padding
    {
      if (line[i] != ' ' || (!text.empty() && text.back() != ' '))
        text += line[i];
    }
    out += (out.empty() ? "" : "; ") + text;
  }
  return out;
}

/// One CSV line of a result.
struct CsvLine
{
  std::ostream& out;
  void operator()(const char* section, int row, const ConfigurationResult& r, const char* method, const std::string& q,
                  const Summary& s, const ThesisCell* thesis) const
  {
    out << section << ',' << (row ? std::to_string(row) : "") << ',';
    csvConfig(out, r.configuration);
    out << ',' << r.positives << ',' << method << ',' << q << ',';
    csvSummary(out, s);
    for (std::size_t i = 0; i < 4; ++i)
    {
      out << ',' << (thesis ? number(thesis[i].value, 2) : "");
    }
    out << '\n';
  }
};
}  // namespace

void writeCsv(const Evaluation& ev, std::ostream& out)
{
  out << "section,row,pattern,mu_s,sigma_s,theta,prior_mean,prior_std,window,positives,method,process_noise,seeds,"
         "acc_mean,acc_std,prec_mean,prec_std,rec_mean,rec_std,spec_mean,spec_std,tp_mean,fp_mean,tn_mean,fn_mean,"
         "thesis_acc,thesis_prec,thesis_rec,thesis_spec\n";
  const std::vector<Configuration> grid = ev.options.grid ? evaluationGrid(ev.thesis.table) : std::vector<Configuration>();
  const CsvLine line{ out };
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
    line("grid", 0, r, "robot", "", r.robot, nullptr);
  }
  const std::size_t kq = ev.noiseIndex(ev.options.process_noise);
  for (const ThesisRow& t : ev.thesis.table)
  {
    const ConfigurationResult* r = report::resultOf(ev, t);
    if (!r)
    {
      continue;
    }
    line("table2", t.number, *r, "fused", "0", r->fused[0], &t.cells[0]);
    line("table2", t.number, *r, "fused", shortNumber(ev.options.process_noise), r->fused[kq], nullptr);
    line("table2", t.number, *r, "average", "", r->average, &t.cells[4]);
    line("table2", t.number, *r, "max", "", r->maximum, &t.cells[8]);
    line("table2", t.number, *r, "robot", "", r->robot, nullptr);
  }
}

void writeScenarioCsv(const Evaluation& ev, std::ostream& out)
{
  out << "variant,method,seed,nobody_clear_share,onset,person_brake_share,gone_clear,blind_not_clear,return_clear,"
         "false_brake_share,steady_weight_share,meets_targets,missed\n";
  auto cell = [](double v) { return std::isinf(v) ? std::string("inf") : number(v, 4); };
  for (const ScenarioVariant& v : ev.scenarios.variants)
  {
    for (std::size_t m = 0; m < kScenarioMethods; ++m)
    {
      for (std::size_t s = 0; s < v.verdicts[m].size(); ++s)
      {
        const ScenarioVerdict& x = v.verdicts[m][s];
        out << textCell(v.name) << ',' << scenarioMethodKey(m) << ',' << ev.scenarios.first_seed + s << ','
            << cell(x.nobody_clear_share) << ',' << cell(x.onset) << ',' << cell(x.person_brake_share) << ','
            << cell(x.gone_clear) << ',' << cell(x.blind_not_clear) << ',' << cell(x.return_clear) << ','
            << cell(x.false_brake_share) << ',' << cell(x.steady_weight_share) << ',' << (x.meetsTargets() ? 1 : 0)
            << ',' << textCell(missedTargets(x)) << '\n';
      }
    }
  }
}

namespace
{
std::ofstream openIn(const std::string& directory, const std::string& name)
{
  const std::string path = (std::filesystem::path(directory) / name).string();
  std::ofstream f(path);
  if (!f)
  {
    throw std::runtime_error("cannot write '" + path + "'");
  }
  return f;
}

std::string cell(double v)
{
  return std::isnan(v) ? std::string() : number(v, 6);
}


/// The first seed of the default-noise scenario: every method's score and level per step, the
/// scores the sensors sent and the phases.
void writeScenarioTraces(const Evaluation& ev, const std::string& directory)
{
  if (ev.scenarios.variants.empty())
  {
    return;
  }
  const Scenario scenario = makeRobotScenario(ev.scenarios.variants[0].options);
  const ScenarioRun run = runScenario(scenario, ev.scenarios.process_noise);
  std::ofstream steps = openIn(directory, "scenario_steps.csv");
  steps << "stamp,phase";
  for (std::size_t m = 0; m < kScenarioMethods; ++m)
  {
    const std::string k = scenarioMethodKey(m);
    steps << ',' << k << ',' << k << "_level," << k << "_weight_camera," << k << "_weight_cloud";
  }
  steps << '\n';
  for (std::size_t i = 0; i < run.steps[0].size(); ++i)
  {
    const double t = run.steps[0][i].stamp;
    const ScenarioPhase* p = scenario.phaseAt(t);
    steps << number(t, 4) << ',' << textCell(p ? p->name : "");
    for (const auto& method : run.steps)
    {
      const ScenarioStep& s = method[i];
      steps << ',' << cell(s.fused) << ',' << toString(s.level) << ','
            << (s.weights.size() > 1 ? cell(s.weights[0]) + ',' + cell(s.weights[1]) : std::string(","));
    }
    steps << '\n';
  }
  std::ofstream inputs = openIn(directory, "scenario_inputs.csv");
  inputs << "stamp,modality,detected,score\n";
  for (const ScenarioEvent& e : scenario.events)
  {
    inputs << number(e.input.stamp, 4) << ',' << scenario.modalities[e.modality] << ',' << (e.input.detected ? 1 : 0)
           << ',' << (e.input.detected ? cell(e.input.score) : std::string()) << '\n';
  }
  std::ofstream phases = openIn(directory, "scenario_phases.csv");
  phases << "name,start,end,seed\n";
  for (const ScenarioPhase& p : scenario.phases)
  {
    phases << textCell(p.name) << ',' << number(p.start, 2) << ',' << number(p.end, 2) << ',' << ev.scenarios.first_seed << '\n';
  }
}
}  // namespace

void writeTraces(const Evaluation& ev, const std::string& directory)
{
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec)
  {
    throw std::runtime_error("cannot create '" + directory + "': " + ec.message());
  }
  const EvaluationOptions& o = ev.options;
  const Modality1Trace m1 = modality1Of(o, o.first_seed);
  const std::vector<double> z = standardNormals(o.first_seed);
  const std::vector<double> qs = { 0.0, o.process_noise };
  std::ofstream index = openIn(directory, "index.csv");
  index << "file,pattern,mu_s,sigma_s,theta,prior_mean,prior_std,window,process_noise,seed,stable_from\n";
  for (const ConfigurationResult& r : ev.results)
  {
    const Configuration& c = r.configuration;
    const std::vector<double> sim = simulateModality(c.condition, z);
    const std::vector<bool> truth = groundTruth(c.condition, c.threshold, m1.stable_from);
    const RunTrace run = runMethods(parametersOf(c, o.epsilon), qs, m1.scores, sim);
    const std::string name = c.stem() + ".csv";
    std::ofstream f = openIn(directory, name);
    f << "frame,modality1,simulated,truth,fused,fused_q,average,max,robot\n";
    for (std::size_t t = 0; t < sim.size(); ++t)
    {
      f << t << ',' << cell(m1.scores[t]) << ',' << cell(sim[t]) << ',' << (truth[t] ? 1 : 0) << ','
        << cell(run.fused[0][t]) << ',' << cell(run.fused[1][t]) << ',' << cell(run.average[t]) << ','
        << cell(run.maximum[t]) << ',' << cell(run.robot[t]) << '\n';
    }
    index << name << ',';
    csvConfig(index, c);
    index << ',' << shortNumber(o.process_noise) << ',' << o.first_seed << ',' << m1.stable_from << '\n';
  }
  writeScenarioTraces(ev, directory);
}

}  // namespace reliability_fusion
