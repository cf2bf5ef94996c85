#include "reliability_fusion/laser/leg_pairing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "reliability_fusion/common/parameter_error.h"

namespace reliability_fusion
{

void PairingParameters::validate() const
{
  if (!(leg_min >= 0.0f && leg_min < 1.0f))
    throw std::invalid_argument(parameterError("leg_min", leg_min, "in [0, 1)"));
  if (!(max_pair_distance > 0.0f && max_pair_distance <= 2.0f))
    throw std::invalid_argument(parameterError("max_pair_distance", max_pair_distance, "in (0, 2] m"));
  if (!(score_floor > 0.0f && score_floor < 0.5f))
    throw std::invalid_argument(parameterError("score_floor", score_floor, "in (0, 0.5)"));
  if (method != "grid" && method != "all_pairs")
    throw std::invalid_argument(parameterError("pairing", "'" + method + "'", "'grid' or 'all_pairs'"));
}

namespace
{
float sigmoid(float z)
{
  return 1.0f / (1.0f + std::exp(-z));
}

float logitOf(float p)
{
  return std::log(p / (1.0f - p));
}

PersonCandidate candidate(const std::vector<LegCandidate>& legs, int a, int b, const LegModel& model,
                          const PairingParameters& p)
{
  PersonCandidate c;
  c.leg_a = a;
  c.leg_b = b;
  const LegCandidate& la = legs[static_cast<std::size_t>(a)];
  c.foot_a = c.foot_b = la.centroid;
  if (b < 0)
  {
    c.position = la.centroid;
  }
  else
  {
    const LegCandidate& lb = legs[static_cast<std::size_t>(b)];
    c.foot_b = lb.centroid;
    c.position = 0.5f * (la.centroid + lb.centroid);
    c.separation = (la.centroid - lb.centroid).norm();
  }
  c.score = personScore(la, b < 0 ? nullptr : &legs[static_cast<std::size_t>(b)], model, p);
  return c;
}

// Best first (ties: lower segment indices first), then the greedy selection.
void select(std::vector<PersonCandidate>& all, std::size_t segments)
{
  std::sort(all.begin(), all.end(), [](const PersonCandidate& x, const PersonCandidate& y) {
    if (x.score != y.score)
      return x.score > y.score;
    if (x.leg_a != y.leg_a)
      return x.leg_a < y.leg_a;
    return x.leg_b < y.leg_b;
  });
  std::vector<char> used(segments, 0);
  for (auto& c : all)
  {
    const bool free_a = !used[static_cast<std::size_t>(c.leg_a)];
    const bool free_b = c.leg_b < 0 || !used[static_cast<std::size_t>(c.leg_b)];
    if (free_a && free_b)
    {
      c.selected = true;
      used[static_cast<std::size_t>(c.leg_a)] = 1;
      if (c.leg_b >= 0)
        used[static_cast<std::size_t>(c.leg_b)] = 1;
    }
  }
}
}  // namespace

float personScore(const LegCandidate& a, const LegCandidate* b, const LegModel& model, const PairingParameters& p)
{
  float z;
  if (!b)
  {
    z = model.single_weights[0] + model.single_weights[1] * a.logit;
  }
  else
  {
    const float d = (a.centroid - b->centroid).norm();
    const auto& w = model.pair_weights;
    z = w[0] + w[1] * 0.5f * (a.logit + b->logit) + w[2] * std::fabs(a.logit - b->logit) + w[3] * d + w[4] * d * d;
  }
  const float lo = logitOf(p.score_floor);
  return sigmoid(std::clamp(std::isfinite(z) ? z : lo, lo, -lo));
}

std::vector<PersonCandidate> pairLegs(const std::vector<LegCandidate>& legs, const LegModel& model,
                                      const PairingParameters& p)
{
  const float min_logit = p.leg_min > 0.0f ? logitOf(p.leg_min) : -1e30f;
  std::vector<PersonCandidate> all;
  // grid cells of max_pair_distance: a partner within that distance is in the 3 x 3 block
  std::unordered_map<unsigned long long, std::vector<int>> grid;
  auto key = [](long long x, long long y) {
    return (static_cast<unsigned long long>(x) << 32) ^ (static_cast<unsigned long long>(y) & 0xffffffffULL);
  };
  const float cell = p.max_pair_distance;
  std::vector<long long> cx(legs.size()), cy(legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i)
  {
    if (!(legs[i].logit >= min_logit))
      continue;
    cx[i] = static_cast<long long>(std::floor(legs[i].centroid.x() / cell));
    cy[i] = static_cast<long long>(std::floor(legs[i].centroid.y() / cell));
    grid[key(cx[i], cy[i])].push_back(static_cast<int>(i));
    all.push_back(candidate(legs, static_cast<int>(i), -1, model, p));
  }
  for (std::size_t i = 0; i < legs.size(); ++i)
  {
    if (!(legs[i].logit >= min_logit))
      continue;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
      {
        const auto it = grid.find(key(cx[i] + dx, cy[i] + dy));
        if (it == grid.end())
          continue;
        for (int j : it->second)
          if (j > static_cast<int>(i) && (legs[i].centroid - legs[static_cast<std::size_t>(j)].centroid).norm() <=
                                             p.max_pair_distance)
            all.push_back(candidate(legs, static_cast<int>(i), j, model, p));
      }
  }
  select(all, legs.size());
  return all;
}

std::vector<PersonCandidate> pairLegsNaive(const std::vector<LegCandidate>& legs, const LegModel& model,
                                           const PairingParameters& p)
{
  const float min_logit = p.leg_min > 0.0f ? logitOf(p.leg_min) : -1e30f;
  std::vector<PersonCandidate> all;
  for (std::size_t i = 0; i < legs.size(); ++i)
  {
    for (std::size_t j = i; j < legs.size(); ++j)
    {
      // every pair scored, then kept when both are legs close enough (j == i: the segment alone)
      PersonCandidate c = candidate(legs, static_cast<int>(i), j == i ? -1 : static_cast<int>(j), model, p);
      const bool legs_ok = legs[i].logit >= min_logit && legs[j].logit >= min_logit;
      if (legs_ok && (j == i || c.separation <= p.max_pair_distance))
        all.push_back(c);
    }
  }
  select(all, legs.size());
  return all;
}

}  // namespace reliability_fusion
