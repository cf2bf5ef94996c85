// Laser scorer: milliseconds per scan on one core for 720- and 1440-beam scans (generated: a
// hallway, and a cafeteria crowded with chairs and tables), against the same scorer pairing
// legs by scoring every pair of segments, measured in the same run. Run: scripts/bench
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "reliability_fusion/laser/laser_scorer.h"
#include "reliability_fusion/laser/synthetic_scan.h"

using namespace reliability_fusion;

namespace
{
// Frame k of a scene: people walking, furniture standing.
PlanarScene hallway(int k)
{
  PlanarScene s;
  s.addWall({ -2, 3 }, { 12, 3 });
  s.addWall({ -2, -3 }, { 12, -3 });
  s.addWall({ 12, -3 }, { 12, 3 });
  s.addChair(2.5f, -1.8f);
  s.addChair(4.0f, 2.0f);
  s.addTable(6.0f, 1.8f);
  s.addTable(8.0f, -1.8f);
  s.addPerson(7.0f - 0.1f * k, 0.4f, 3.1416f, k % 4 < 2 ? 0.3f : -0.3f);
  s.addPerson(2.0f + 0.08f * k, -0.8f, 0.0f, k % 4 < 2 ? 0.3f : -0.3f);
  s.addPerson(-1.0f, 1.5f);
  return s;
}

PlanarScene cafeteria(int k)
{
  PlanarScene s;
  s.addBox(4.0f, 0.0f, 16.0f, 14.0f);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
    {
      const float x = 1.5f + 2.0f * i, y = -3.0f + 3.0f * j;
      s.addTable(x, y, 1.0f, 0.8f);
      s.addChair(x - 0.8f, y);
      s.addChair(x + 0.8f, y);
    }
  for (int p = 0; p < 6; ++p)
    s.addPerson(0.5f + 1.2f * p + 0.05f * k, -1.5f + 0.9f * (p % 4), 0.0f, (k + p) % 4 < 2 ? 0.3f : -0.3f);
  return s;
}

// A hall of shelving posts and a crowd: hundreds of leg-sized segments (the pairing's worst case).
PlanarScene warehouse(int k)
{
  PlanarScene s;
  s.addBox(5.0f, 0.0f, 18.0f, 18.0f);
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 14; ++j)
      s.circles.push_back({ Eigen::Vector2f(0.8f + 0.55f * i + 0.1f * (j % 2), -3.6f + 0.55f * j), 0.05f });
  for (int p = 0; p < 10; ++p)
    s.addPerson(-1.0f + 0.3f * p + 0.05f * k, -4.0f + 0.9f * p, 0.0f, (k + p) % 4 < 2 ? 0.3f : -0.3f);
  return s;
}

struct Timing
{
  double ms = 0.0;
  std::size_t segments = 0, candidates = 0;
  int detected = 0;
};

Timing run(PlanarScene (*scene)(int), int beams, const std::string& pairing, int scans, bool ego_motion = true)
{
  LaserModel laser;
  laser.beams = beams;
  std::mt19937 rng(1);
  std::vector<PlanarScan> input;
  for (int k = 0; k < scans; ++k)
    input.push_back(scanPlanarScene(scene(k % 40), laser, rng, 0.1 * k));
  LaserScorerParameters p;
  p.pairing.method = pairing;
  p.ego_motion = ego_motion;
  LaserScorer scorer(p);
  std::vector<double> t;
  Timing r;
  for (const auto& s : input)
  {
    const auto t0 = std::chrono::steady_clock::now();
    const LaserScore out = scorer.process(s);
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    r.segments += out.segments.size();
    r.candidates += out.people.size();
    r.detected += out.detected ? 1 : 0;
  }
  std::sort(t.begin(), t.end());
  r.ms = t[t.size() / 2];
  r.segments /= input.size();
  r.candidates /= input.size();
  return r;
}
}  // namespace

int main()
{
  std::printf("laser scorer benchmark (median ms per scan over 200 scans, one core)\n");
  std::printf("%-34s %6s %9s %11s %10s %14s %9s %12s %10s\n", "scene", "beams", "segments", "candidates",
              "scorer ms", "all-pairs ms", "ratio", "no-ICP ms", "detected");
  struct Case
  {
    const char* name;
    PlanarScene (*scene)(int);
  };
  for (const Case& c : { Case{ "hallway, 3 people (generated)", hallway }, Case{ "cafeteria, 6 people (generated)", cafeteria },
                         Case{ "warehouse posts, 10 people (generated)", warehouse } })
    for (int beams : { 720, 1440 })
    {
      const Timing grid = run(c.scene, beams, "grid", 200), naive = run(c.scene, beams, "all_pairs", 200);
      const Timing still = run(c.scene, beams, "grid", 200, false);
      std::printf("%-34s %6d %9zu %11zu %10.3f %14.3f %8.2fx %12.3f %6d/200%s\n", c.name, beams, grid.segments,
                  grid.candidates, grid.ms, naive.ms, naive.ms / grid.ms, still.ms, grid.detected,
                  grid.detected == naive.detected ? "" : " (differs!)");
    }
  std::printf("ratio: all-pairs ms / scorer ms (the same people found); no-ICP: ego_motion false (a laser that stands still)\n");
  // the pairing step alone, as the number of segments grows
  std::printf("\npairing alone (median of 50 runs): segments spread over 20 x 20 m\n%10s %12s %14s %9s\n", "segments",
              "grid ms", "all-pairs ms", "ratio");
  const LegModel model = defaultLegModel();
  for (int n : { 50, 200, 800 })
  {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> pos(-10.0f, 10.0f), logit(-6.0f, 6.0f);
    std::vector<LegCandidate> legs(static_cast<std::size_t>(n));
    for (auto& l : legs)
    {
      l.centroid = Eigen::Vector2f(pos(rng), pos(rng));
      l.logit = logit(rng);
    }
    auto time = [&](bool grid) {
      std::vector<double> t;
      for (int i = 0; i < 50; ++i)
      {
        const auto t0 = std::chrono::steady_clock::now();
        const auto c = grid ? pairLegs(legs, model, PairingParameters()) : pairLegsNaive(legs, model, PairingParameters());
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() +
                    0.0 * static_cast<double>(c.size()));
      }
      std::sort(t.begin(), t.end());
      return t[t.size() / 2];
    };
    const double g = time(true), a = time(false);
    std::printf("%10d %12.3f %14.3f %8.1fx\n", n, g, a, a / g);
  }
  return 0;
}
