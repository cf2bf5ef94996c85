// Leg pairing: which candidates exist, how they score, the selection of a scan's people, and the
// grid search agreeing with the all-pairs baseline.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "reliability_fusion/laser/leg_pairing.h"

using namespace reliability_fusion;

namespace
{
LegCandidate leg(float x, float y, float logit)
{
  LegCandidate c;
  c.centroid = Eigen::Vector2f(x, y);
  c.logit = logit;
  return c;
}

const PersonCandidate* find(const std::vector<PersonCandidate>& all, int a, int b)
{
  for (const auto& c : all)
    if (c.leg_a == a && c.leg_b == b)
      return &c;
  return nullptr;
}
}  // namespace

TEST(LegPairing, TwoGoodLegsMakeOnePersonBetweenThem)
{
  const std::vector<LegCandidate> legs = { leg(2.0f, 0.1f, 2.0f), leg(2.0f, -0.15f, 2.5f), leg(5.0f, 3.0f, 2.0f) };
  const auto all = pairLegs(legs, defaultLegModel(), PairingParameters());
  // three singles and one pair (the third leg is 3 m away from the others)
  ASSERT_EQ(all.size(), 4u);
  const PersonCandidate* pair = find(all, 0, 1);
  ASSERT_TRUE(pair);
  EXPECT_TRUE(pair->selected);
  EXPECT_NEAR(pair->position.x(), 2.0f, 1e-5f);
  EXPECT_NEAR(pair->position.y(), -0.025f, 1e-5f);
  EXPECT_NEAR(pair->separation, 0.25f, 1e-5f);
  EXPECT_GT(pair->score, find(all, 1, -1)->score) << "two legs are better evidence than one";
  EXPECT_FALSE(find(all, 0, -1)->selected) << "its legs belong to the pair";
  EXPECT_FALSE(find(all, 1, -1)->selected);
  EXPECT_TRUE(find(all, 2, -1)->selected) << "a person on one visible leg";
  EXPECT_EQ(find(all, 0, 2), nullptr);
  for (std::size_t i = 1; i < all.size(); ++i)
    EXPECT_GE(all[i - 1].score, all[i].score) << "best first";
}

TEST(LegPairing, ScoresAreCalibratedProbabilitiesNeverCertain)
{
  const LegModel m = defaultLegModel();
  PairingParameters p;
  const LegCandidate great = leg(1, 0, 20.0f), hopeless = leg(1, 0, -20.0f), partner = leg(1, 0.2f, 20.0f);
  EXPECT_FLOAT_EQ(personScore(great, &partner, m, p), 0.99f);
  EXPECT_FLOAT_EQ(personScore(hopeless, nullptr, m, p), 0.01f);
  float last = 0.0f;
  for (float l = -4.0f; l <= 4.0f; l += 1.0f)
  {
    const float s = personScore(leg(1, 0, l), nullptr, m, p);
    EXPECT_GT(s, last) << "monotonic in the leg logit";
    last = s;
  }
  // the single model: sigmoid(v0 + v1 L)
  const float l = 1.5f;
  EXPECT_NEAR(personScore(leg(1, 0, l), nullptr, m, p),
              1.0f / (1.0f + std::exp(-(m.single_weights[0] + m.single_weights[1] * l))), 1e-6f);
  // wider apart than a stride: less of a person
  const LegCandidate near = leg(1, 0.2f, 2), far = leg(1, 0.75f, 2);
  EXPECT_GT(personScore(leg(1, 0, 2), &near, m, p), personScore(leg(1, 0, 2), &far, m, p));
}

TEST(LegPairing, SegmentsThatAreNoLegsArePartOfNoPerson)
{
  PairingParameters p;
  p.leg_min = 0.2f;  // logit -1.39
  const std::vector<LegCandidate> legs = { leg(2, 0, 2.0f), leg(2, 0.2f, -2.0f), leg(4, 0, -1.0f) };
  const auto all = pairLegs(legs, defaultLegModel(), p);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_TRUE(find(all, 0, -1));
  EXPECT_TRUE(find(all, 2, -1));
}

TEST(LegPairing, TheGridFindsWhatAllPairsFind)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> pos(-6.0f, 6.0f), logit(-6.0f, 6.0f);
  for (int trial = 0; trial < 20; ++trial)
  {
    std::vector<LegCandidate> legs;
    for (int i = 0; i < 120; ++i)
      legs.push_back(leg(pos(rng), pos(rng), logit(rng)));
    const auto fast = pairLegs(legs, defaultLegModel(), PairingParameters());
    const auto naive = pairLegsNaive(legs, defaultLegModel(), PairingParameters());
    ASSERT_EQ(fast.size(), naive.size());
    for (std::size_t i = 0; i < fast.size(); ++i)
    {
      EXPECT_EQ(fast[i].leg_a, naive[i].leg_a);
      EXPECT_EQ(fast[i].leg_b, naive[i].leg_b);
      EXPECT_EQ(fast[i].selected, naive[i].selected);
      EXPECT_FLOAT_EQ(fast[i].score, naive[i].score);
    }
  }
}

TEST(LegPairing, BadParametersAreNamed)
{
  PairingParameters p;
  p.max_pair_distance = 0.0f;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = PairingParameters();
  p.score_floor = 0.5f;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = PairingParameters();
  p.leg_min = 1.0f;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}
