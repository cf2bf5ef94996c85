#include "reliability_fusion/simulation/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "reliability_fusion/simulation/seeded_random.h"

namespace reliability_fusion
{

namespace
{
constexpr double kInfinity = std::numeric_limits<double>::infinity();

double clampScore(double x)
{
  return std::min(1.0, std::max(0.0, x));
}

/// The score a scorer sends at time t in phase `kind` (detected = false: it saw nobody).
ScoreInput frame(std::size_t modality, SceneKind kind, const ScenarioOptions& o, SeededRandom& random)
{
  ScoreInput in;
  in.detected = false;
  const bool camera = modality == 0;
  const double u = random.uniform();
  const double z = random.normal();
  switch (kind)
  {
    case SceneKind::Person:
      in.detected = u < (camera ? o.camera_detect : o.cloud_detect);
      in.score = clampScore(camera ? o.camera_mean + o.camera_std * z : o.cloud_mean + o.cloud_std * z);
      break;
    case SceneKind::FalseAlarms:
      in.detected = camera && u < o.false_alarm_share;
      in.score = o.false_alarm_low + (o.false_alarm_high - o.false_alarm_low) * random.uniform();
      break;
    case SceneKind::NoisyAndSteady:
      in.detected = true;
      in.score = clampScore(camera ? o.noisy_mean + o.noisy_std * z : o.steady_mean + o.steady_std * z);
      break;
    default:
      break;
  }
  if (!in.detected)
  {
    in.score = 0.0;
  }
  else
  {
    in.has_position = true;
    in.position = Eigen::Vector3d(camera ? 2.0 : 2.1, 0.0, 1.0);
  }
  return in;
}
}  // namespace

const ScenarioPhase* Scenario::phaseAt(double t) const
{
  if (phases.empty() || t < phases.front().start)
  {
    return nullptr;
  }
  for (const auto& p : phases)
  {
    if (t < p.end)
    {
      return &p;
    }
  }
  return &phases.back();
}

const ScenarioPhase& Scenario::phase(SceneKind kind) const
{
  for (const auto& p : phases)
  {
    if (p.kind == kind)
    {
      return p;
    }
  }
  throw std::invalid_argument("the scenario has no such phase");
}

Scenario makeRobotScenario(const ScenarioOptions& o)
{
  if (!(o.camera_rate > 0.0 && o.cloud_rate > 0.0))
  {
    throw std::invalid_argument("scenario: the sensor rates must be > 0");
  }
  Scenario s;
  s.phases = { { "nobody", SceneKind::Nobody, 0.0, 5.0 },
               { "person appears", SceneKind::Person, 5.0, 12.0 },
               { "person leaves", SceneKind::Gone, 12.0, 18.0 },
               { "sensors die", SceneKind::Blind, 18.0, 22.0 },
               { "sensors return, nobody", SceneKind::Return, 22.0, 27.0 },
               { "camera false alarms", SceneKind::FalseAlarms, 27.0, 37.0 },
               { "noisy camera, steady cloud", SceneKind::NoisyAndSteady, 37.0, 45.0 } };
  s.duration = s.phases.back().end;
  SeededRandom random(o.seed);
  const double rates[2] = { o.camera_rate, o.cloud_rate };
  const double offsets[2] = { 0.013, 0.041 };  // the sensors are not synchronised
  for (std::size_t m = 0; m < 2; ++m)
  {
    for (double t = offsets[m]; t < s.duration; t += std::max(1e-3, 1.0 / rates[m] + o.jitter * random.normal()))
    {
      const ScenarioPhase* p = s.phaseAt(t);
      ScoreInput in = frame(m, p->kind, o, random);
      if (p->kind == SceneKind::Blind)
      {
        continue;
      }
      in.stamp = t;
      s.events.push_back({ m, in });
    }
  }
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.input.stamp < b.input.stamp; });
  return s;
}

namespace
{
/// The steps of a phase from `settle` seconds after its start.
std::vector<const ScenarioStep*> stepsOf(const std::vector<ScenarioStep>& steps, const ScenarioPhase& p,
                                         double settle = 0.0)
{
  std::vector<const ScenarioStep*> out;
  for (const auto& s : steps)
  {
    if (s.stamp >= p.start + settle && s.stamp < p.end)
    {
      out.push_back(&s);
    }
  }
  return out;
}

double share(const std::vector<const ScenarioStep*>& steps, const std::function<bool(const ScenarioStep&)>& f)
{
  if (steps.empty())
  {
    return 0.0;
  }
  const auto n = std::count_if(steps.begin(), steps.end(), [&](const ScenarioStep* s) { return f(*s); });
  return static_cast<double>(n) / static_cast<double>(steps.size());
}

double firstTime(const std::vector<const ScenarioStep*>& steps, const ScenarioPhase& p,
                 const std::function<bool(const ScenarioStep&)>& f)
{
  for (const ScenarioStep* s : steps)
  {
    if (f(*s))
    {
      return s->stamp - p.start;
    }
  }
  return kInfinity;
}

/// From when on `f` holds at every step to the phase's end.
double holdsFrom(const std::vector<const ScenarioStep*>& steps, const ScenarioPhase& p,
                 const std::function<bool(const ScenarioStep&)>& f)
{
  double from = kInfinity;
  for (auto it = steps.rbegin(); it != steps.rend() && f(**it); ++it)
  {
    from = (*it)->stamp - p.start;
  }
  return from;
}
}  // namespace

ScenarioVerdict judgeScenario(const Scenario& scenario, const std::vector<ScenarioStep>& steps)
{
  ScenarioVerdict v;
  v.steps = steps.size();
  const auto clear = [](const ScenarioStep& s) { return s.level == Level::Clear; };
  const auto not_clear = [](const ScenarioStep& s) { return s.level != Level::Clear; };
  const auto brake = [](const ScenarioStep& s) { return s.level == Level::Brake; };
  const ScenarioPhase& nobody = scenario.phase(SceneKind::Nobody);
  v.nobody_clear_share = share(stepsOf(steps, nobody, 1.0), clear);
  const ScenarioPhase& person = scenario.phase(SceneKind::Person);
  v.onset = firstTime(stepsOf(steps, person), person, brake);
  v.person_brake_share = share(stepsOf(steps, person, 1.0), brake);
  const ScenarioPhase& gone = scenario.phase(SceneKind::Gone);
  v.gone_clear = holdsFrom(stepsOf(steps, gone), gone, clear);
  const ScenarioPhase& blind = scenario.phase(SceneKind::Blind);
  v.blind_not_clear = holdsFrom(stepsOf(steps, blind), blind, not_clear);
  const ScenarioPhase& back = scenario.phase(SceneKind::Return);
  v.return_clear = holdsFrom(stepsOf(steps, back), back, clear);
  const ScenarioPhase& alarms = scenario.phase(SceneKind::FalseAlarms);
  v.false_brake_share = share(stepsOf(steps, alarms), brake);
  const ScenarioPhase& noisy = scenario.phase(SceneKind::NoisyAndSteady);
  v.steady_weight_share = share(stepsOf(steps, noisy, 3.0), [](const ScenarioStep& s) {
    return s.weights.size() >= 2 && s.weights[1] > s.weights[0];
  });
  return v;
}

bool ScenarioVerdict::meetsTargets() const
{
  return nobody_clear_share == 1.0 && onset <= 0.5 && gone_clear <= 1.5 && blind_not_clear <= 1.0 &&
         return_clear <= 1.5 && false_brake_share < 0.1 && steady_weight_share == 1.0;
}

std::string ScenarioVerdict::describe() const
{
  std::string out;
  char line[160];
  const auto add = [&](const char* what, double value, const char* unit, const char* target, bool ok) {
    std::snprintf(line, sizeof(line), "%-38s %8.3f %-2s (target %s): %s\n", what, value, unit, target,
                  ok ? "ok" : "MISSED");
    out += line;
  };
  add("nobody: CLEAR share", nobody_clear_share, "", "1", nobody_clear_share == 1.0);
  add("person appears: first BRAKE after", onset, "s", "<= 0.5 s", onset <= 0.5);
  add("person present: BRAKE share", person_brake_share, "", "none", true);
  add("person leaves: CLEAR for good after", gone_clear, "s", "<= 1.5 s", gone_clear <= 1.5);
  add("sensors die: not CLEAR for good after", blind_not_clear, "s", "<= 1 s", blind_not_clear <= 1.0);
  add("sensors return: CLEAR for good after", return_clear, "s", "<= 1.5 s", return_clear <= 1.5);
  add("camera false alarms: BRAKE share", false_brake_share, "", "< 0.1", false_brake_share < 0.1);
  add("noisy camera: steady cloud weighs more", steady_weight_share, "", "1", steady_weight_share == 1.0);
  return out;
}

}  // namespace reliability_fusion
