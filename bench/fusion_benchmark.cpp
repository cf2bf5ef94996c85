// Benchmark of one fusion step (one new score per modality + FusionCore::step) against a naive
// implementation that recomputes every window from scratch, measured in the same run.
// Prints ns per step and the ratios. Run: scripts/bench
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "naive_fusion.h"
#include "reliability_fusion/fusion/fusion_core.h"

namespace
{

volatile double g_sink = 0.0;

std::vector<double> makeScores(std::size_t n)
{
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> s(n);
  for (auto& v : s)
    v = u(rng);
  return s;
}

template <typename StepFn>
double nsPerStep(StepFn&& step, double min_seconds)
{
  using clock = std::chrono::steady_clock;
  std::vector<double> samples;
  for (int rep = 0; rep < 5; ++rep)
  {
    std::size_t iterations = 0;
    const auto start = clock::now();
    double elapsed = 0.0;
    do
    {
      for (int i = 0; i < 64; ++i)
        step();
      iterations += 64;
      elapsed = std::chrono::duration<double>(clock::now() - start).count();
    } while (elapsed < min_seconds);
    samples.push_back(elapsed * 1e9 / static_cast<double>(iterations));
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];  // median of 5
}

}  // namespace

int main(int argc, char** argv)
{
  const double min_seconds = argc > 1 ? std::atof(argv[1]) : 0.2;
  const std::vector<double> scores = makeScores(1 << 16);
  std::printf("fusion step: one new score per modality + one step (median of 5 runs of >= %.2f s each)\n",
              min_seconds);
  std::printf("%-7s %-10s %-7s %14s %16s %14s %16s\n", "mode", "modalities", "W", "core ns/step", "naive ns/step",
              "naive / core", "core / core(W=5)");
  for (const auto mode : { reliability_fusion::FusionMode::Thesis, reliability_fusion::FusionMode::Robot })
  {
    for (std::size_t n : { std::size_t(2), std::size_t(8) })
    {
      double core_w5 = 0.0;
      for (std::size_t window : { std::size_t(5), std::size_t(100), std::size_t(10000) })
      {
        std::vector<std::string> names;
        for (std::size_t m = 0; m < n; ++m)
          names.push_back("m" + std::to_string(m));
        reliability_fusion::FusionParameters p = reliability_fusion::FusionParameters::defaults(mode);
        p.window = window;
        reliability_fusion::FusionCore core(p, names);
        naive::NaiveFusion ref(n, window, 0.5, 0.05, 1e-6, 0.0);
        double t = 0.0;
        std::size_t k = 0;
        const auto add = [&](std::size_t m, double v) {
          reliability_fusion::ScoreInput in;
          in.stamp = t;
          in.score = v;
          core.addScore(m, in, t);
        };
        for (std::size_t i = 0; i < window + 1; ++i)  // fill every window first
        {
          for (std::size_t m = 0; m < n; ++m)
          {
            add(m, scores[k & 0xffff]);
            ref.add(m, scores[k & 0xffff]);
            ++k;
          }
          core.step(t);
          ref.step();
          t += 1.0 / 15.0;
        }
        const double core_ns = nsPerStep(
            [&] {
              for (std::size_t m = 0; m < n; ++m)
                add(m, scores[(k++) & 0xffff]);
              g_sink = g_sink + core.step(t).fused;
              t += 1.0 / 15.0;
            },
            min_seconds);
        const bool thesis = mode == reliability_fusion::FusionMode::Thesis;
        const double naive_ns = thesis ? nsPerStep(
                                             [&] {
                                               for (std::size_t m = 0; m < n; ++m)
                                                 ref.add(m, scores[(k++) & 0xffff]);
                                               g_sink = g_sink + ref.step().fused;
                                             },
                                             min_seconds)
                                       : 0.0;
        if (window == 5)
          core_w5 = core_ns;
        if (thesis)
          std::printf("%-7s %-10zu %-7zu %14.1f %16.1f %13.1fx %15.2fx\n", "thesis", n, window, core_ns, naive_ns,
                      naive_ns / core_ns, core_ns / core_w5);
        else
          std::printf("%-7s %-10zu %-7zu %14.1f %16s %14s %15.2fx\n", "robot", n, window, core_ns, "-", "-",
                      core_ns / core_w5);
      }
    }
  }
  return 0;
}
