// The robot scenario suite for every method of the evaluation (docs/method.md sections 4 and 8).
#include "reliability_fusion/evaluation/scenario_runs.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "reliability_fusion/fusion/fusion_core.h"

namespace reliability_fusion
{

std::string scenarioMethodKey(std::size_t method)
{
  static const char* const keys[kScenarioMethods] = { "robot", "thesis", "thesis_q", "thesis_fix", "average", "max" };
  return method < kScenarioMethods ? keys[method] : "unknown";
}

std::string scenarioMethodLabel(std::size_t method, double process_noise)
{
  char q[32], fix[32];
  std::snprintf(q, sizeof(q), "%g", process_noise);
  std::snprintf(fix, sizeof(fix), "%g", kHandFixProcessNoise);
  switch (static_cast<ScenarioMethod>(method))
  {
    case ScenarioMethod::Robot:
      return "robot mode";
    case ScenarioMethod::Thesis:
      return "thesis mode (q = 0)";
    case ScenarioMethod::ThesisWithNoise:
      return std::string("thesis mode (q = ") + q + ")";
    case ScenarioMethod::ThesisHandFix:
      return std::string("thesis mode, not detected = 0, q = ") + fix;
    case ScenarioMethod::Average:
      return "average";
    case ScenarioMethod::Maximum:
      return "max";
  }
  return "unknown";
}

namespace
{
ScenarioStep fusedStep(const FusionResult& r)
{
  ScenarioStep step{ r.stamp, r.fused, r.level, {} };
  for (const auto& m : r.modalities)
  {
    step.weights.push_back(m.weight);
  }
  return step;
}

ScenarioStep baselineStep(double stamp, double value, const FusionParameters& p)
{
  // levelOf(NaN) is CLEAR: no score at all decides "nobody", as eq. 12 does for a missing score.
  return ScenarioStep{ stamp, value, levelOf(value, p.slow_threshold, p.brake_threshold), {} };
}
}  // namespace

ScenarioRun runScenario(const Scenario& scenario, double process_noise, double rate, double latency)
{
  const std::size_t kRobot = static_cast<std::size_t>(ScenarioMethod::Robot);
  const std::size_t kThesis = static_cast<std::size_t>(ScenarioMethod::Thesis);
  const std::size_t kThesisQ = static_cast<std::size_t>(ScenarioMethod::ThesisWithNoise);
  const std::size_t kFix = static_cast<std::size_t>(ScenarioMethod::ThesisHandFix);
  FusionParameters thesis_q = FusionParameters::thesisDefaults();
  thesis_q.process_noise = process_noise;
  FusionParameters fix = FusionParameters::thesisDefaults();
  fix.no_detection = NoDetection::Zero;
  fix.process_noise = kHandFixProcessNoise;
  const FusionParameters robot = FusionParameters::robotDefaults();
  std::vector<FusionCore> cores = { FusionCore(robot, scenario.modalities),
                                    FusionCore(FusionParameters::thesisDefaults(), scenario.modalities),
                                    FusionCore(thesis_q, scenario.modalities), FusionCore(fix, scenario.modalities) };
  ScenarioRun run;
  std::size_t next = 0;
  for (int k = 1; k / rate < scenario.duration; ++k)
  {
    const double now = k / rate;
    for (; next < scenario.events.size() && scenario.events[next].input.stamp + latency <= now; ++next)
    {
      const ScenarioEvent& e = scenario.events[next];
      for (FusionCore& core : cores)
      {
        core.addScore(e.modality, e.input, e.input.stamp + latency);
      }
    }
    const FusionResult r = cores[kRobot].step(now);
    run.steps[kRobot].push_back(fusedStep(r));
    run.steps[kThesis].push_back(fusedStep(cores[kThesis].step(now)));
    run.steps[kThesisQ].push_back(fusedStep(cores[kThesisQ].step(now)));
    run.steps[kFix].push_back(fusedStep(cores[kFix].step(now)));
    run.steps[static_cast<std::size_t>(ScenarioMethod::Average)].push_back(baselineStep(now, r.average, robot));
    run.steps[static_cast<std::size_t>(ScenarioMethod::Maximum)].push_back(baselineStep(now, r.maximum, robot));
  }
  return run;
}

std::vector<ScenarioVariant> scenarioVariants()
{
  ScenarioVariant standard;
  standard.name = "default noise";
  standard.description = "the suite's ScenarioOptions";
  ScenarioVariant harsh;
  harsh.name = "harsher noise";
  harsh.options.camera_detect = 0.92;
  harsh.options.cloud_detect = 0.95;
  harsh.description = "the camera misses a present person in 8% of its frames (camera_detect 0.92), the cloud in 5% "
                      "(cloud_detect 0.95)";
  return { standard, harsh };
}

ScenarioEvaluation evaluateScenarios(std::size_t seeds, std::uint64_t first_seed, double process_noise)
{
  ScenarioEvaluation ev;
  ev.process_noise = process_noise;
  ev.seeds = seeds;
  ev.first_seed = first_seed;
  if (seeds == 0)
  {
    return ev;
  }
  ev.variants = scenarioVariants();
  for (ScenarioVariant& v : ev.variants)
  {
    v.options.seed = first_seed;
    for (std::size_t s = 0; s < seeds; ++s)
    {
      ScenarioOptions o = v.options;
      o.seed = first_seed + s;
      const Scenario scenario = makeRobotScenario(o);
      const ScenarioRun run = runScenario(scenario, process_noise);
      for (std::size_t m = 0; m < kScenarioMethods; ++m)
      {
        v.verdicts[m].push_back(judgeScenario(scenario, run.steps[m]));
      }
    }
  }
  return ev;
}

}  // namespace reliability_fusion
