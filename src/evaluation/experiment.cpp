// The thesis' experiment on the fusion core (docs/method.md section 7) with the robot mode beside it
// (section 8).
#include "reliability_fusion/evaluation/experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "reliability_fusion/evaluation/modality1_csv.h"
#include "reliability_fusion/fusion/fusion_core.h"

namespace reliability_fusion
{

// ---- One run ----------------------------------------------------------------------------------

FusionParameters robotParametersFor(const FusionParameters& thesis)
{
  FusionParameters p = FusionParameters::robotDefaults();
  p.window = thesis.window;
  p.prior_mean = thesis.prior_mean;
  p.prior_std = thesis.prior_std;
  p.epsilon = thesis.epsilon;
  p.threshold = thesis.threshold;
  return p;
}

namespace
{
/// Hands the frame's scores to a core and steps it at the frame's stamp. A NaN score is a "not
/// detected" message: the thesis mode counts it as missing, the robot mode as a score of 0.
FusionResult stepFrame(FusionCore& core, double stamp, const double (&scores)[2], bool send_not_detected)
{
  for (std::size_t m = 0; m < 2; ++m)
  {
    const bool missing = std::isnan(scores[m]);
    if (missing && !send_not_detected)
    {
      continue;
    }
    ScoreInput input;
    input.stamp = stamp;
    input.detected = !missing;
    input.score = missing ? 0.0 : scores[m];
    core.addScore(m, input, stamp);
  }
  return core.step(stamp);
}
}  // namespace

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
  FusionCore robot(robotParametersFor(base), names);
  const std::size_t n = simulated.size();
  RunTrace trace;
  trace.fused.assign(process_noises.size(), std::vector<double>(n));
  trace.robot.resize(n);
  trace.average.resize(n);
  trace.maximum.resize(n);
  for (std::size_t t = 0; t < n; ++t)
  {
    const double stamp = static_cast<double>(t) / kFrameRate;
    const double scores[2] = { modality1[t], simulated[t] };
    for (std::size_t k = 0; k < cores.size(); ++k)
    {
      const FusionResult r = stepFrame(cores[k], stamp, scores, false);
      trace.fused[k][t] = r.fused;
      if (k == 0)
      {
        trace.average[t] = r.average;
        trace.maximum[t] = r.maximum;
      }
    }
    trace.robot[t] = stepFrame(robot, stamp, scores, true).fused;
  }
  return trace;
}

// ---- Configurations ---------------------------------------------------------------------------

namespace
{
std::string number(double v, int decimals)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}
}  // namespace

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
std::vector<std::pair<std::string, std::string>> tableConditions(const ThesisTable& table)
{
  std::vector<std::pair<std::string, std::string>> out;
  for (const ThesisRow& r : table)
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

std::vector<Configuration> evaluationGrid(const ThesisTable& table)
{
  std::vector<Configuration> grid;
  const double thresholds[] = { 0.65, 0.75, 0.85 };
  const std::size_t windows[] = { 5, 10 };
  const double priors[] = { 0.5, 0.2, 0.6 };
  for (int pattern : { 1, 2 })
  {
    for (const auto& mc : tableConditions(table))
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

FusionParameters parametersOf(const Configuration& c, double epsilon)
{
  FusionParameters p = FusionParameters::thesisDefaults();
  p.window = c.window;
  p.prior_mean = c.prior_mean;
  p.prior_std = c.prior_std;
  p.threshold = c.threshold;
  p.epsilon = epsilon;
  return p;
}

Modality1Trace modality1Of(const EvaluationOptions& options, std::uint64_t seed, std::size_t* ignored)
{
  if (options.modality1 == "synthetic")
  {
    return syntheticModality1(options.synthetic, seed);
  }
  return loadModality1Csv(options.modality1, options.stable_from, ignored);
}

// ---- The evaluation ---------------------------------------------------------------------------

namespace
{
std::vector<double> processNoises(const EvaluationOptions& options)
{
  std::vector<double> qs = { 0.0, options.process_noise };
  qs.insert(qs.end(), options.sweep.begin(), options.sweep.end());
  std::vector<double> out;
  for (double q : qs)
  {
    if (std::find(out.begin(), out.end(), q) == out.end())
    {
      out.push_back(q);
    }
  }
  return out;
}

std::vector<Configuration> configurations(const EvaluationOptions& options, const ThesisTable& table)
{
  std::vector<Configuration> configs;
  if (options.grid)
  {
    configs = evaluationGrid(table);
  }
  for (const ThesisRow& r : table)
  {
    if (r.readable && std::find(configs.begin(), configs.end(), configurationOf(r)) == configs.end())
    {
      configs.push_back(configurationOf(r));
    }
  }
  return configs;
}

/// The confusion matrices of every configuration and method over the seeds: methods are the process
/// noise values, then the robot mode, the average and the max.
struct Tally
{
  std::vector<std::vector<std::vector<Confusion>>> confusions;  ///< [configuration][method][seed]
  std::vector<std::size_t> positives;
};

void runSeed(const Modality1Trace& m1, std::uint64_t seed, const std::vector<Configuration>& configs,
             const Evaluation& ev, Tally& tally)
{
  const std::vector<double> z = standardNormals(seed);
  std::map<std::string, std::vector<double>> simulated;  // by condition label
  const std::size_t nq = ev.process_noises.size();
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
    tally.positives[c] = countTrue(truth);
    const RunTrace run = runMethods(parametersOf(config, ev.options.epsilon), ev.process_noises, m1.scores, it->second);
    std::vector<std::vector<Confusion>>& out = tally.confusions[c];
    for (std::size_t k = 0; k < nq; ++k)
    {
      out[k].push_back(confusion(decide(run.fused[k], config.threshold), truth));
    }
    out[nq].push_back(confusion(decide(run.robot, config.threshold), truth));
    out[nq + 1].push_back(confusion(decide(run.average, config.threshold), truth));
    out[nq + 2].push_back(confusion(decide(run.maximum, config.threshold), truth));
  }
}
}  // namespace

Evaluation evaluate(const EvaluationOptions& options)
{
  Evaluation ev;
  ev.options = options;
  ev.thesis = loadThesisData(options.data_dir.empty() ? defaultDataDirectory() : options.data_dir);
  ev.process_noises = processNoises(options);
  const std::vector<Configuration> configs = configurations(options, ev.thesis.table);
  const bool from_csv = options.modality1 != "synthetic";
  Modality1Trace csv_trace;
  if (from_csv)
  {
    csv_trace = modality1Of(options, 0, &ev.ignored_rows);
  }
  const std::size_t nq = ev.process_noises.size();
  Tally tally;
  tally.confusions.assign(configs.size(), std::vector<std::vector<Confusion>>(nq + 3));
  tally.positives.assign(configs.size(), 0);
  for (std::size_t s = 0; s < options.seeds; ++s)
  {
    const std::uint64_t seed = options.first_seed + s;
    const Modality1Trace m1 = from_csv ? csv_trace : modality1Of(options, seed);
    if (s == 0)
    {
      for (double x : m1.scores)
      {
        ev.clamped_modality1 += !std::isnan(x) && (x < 0.0 || x > 1.0);
      }
    }
    runSeed(m1, seed, configs, ev, tally);
  }
  ev.results.resize(configs.size());
  for (std::size_t c = 0; c < configs.size(); ++c)
  {
    ConfigurationResult& r = ev.results[c];
    r.configuration = configs[c];
    r.positives = tally.positives[c];
    for (std::size_t k = 0; k < nq; ++k)
    {
      r.fused.push_back(summarize(tally.confusions[c][k]));
    }
    r.robot = summarize(tally.confusions[c][nq]);
    r.average = summarize(tally.confusions[c][nq + 1]);
    r.maximum = summarize(tally.confusions[c][nq + 2]);
  }
  ev.scenarios = evaluateScenarios(options.scenario_seeds, options.first_seed, options.process_noise);
  return ev;
}

}  // namespace reliability_fusion
