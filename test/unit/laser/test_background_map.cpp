// BackgroundMap: the fading hit rate per cell that tells furniture from a person walking in.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "reliability_fusion/laser/background_map.h"

using namespace reliability_fusion;

namespace
{
// `seconds` of scans at 10 Hz hitting `points`, from `start`
double hold(BackgroundMap& map, const std::vector<Eigen::Vector2f>& points, double start, double seconds)
{
  double t = start;
  for (int k = 0; k < static_cast<int>(std::round(seconds * 10.0)); ++k, t += 0.1)
    map.add(points, t);
  return t - 0.1;
}
}  // namespace

TEST(BackgroundMap, ACellHeldForTheTimeConstantReadsOneMinusOneOverE)
{
  BackgroundParameters p;
  p.time_constant = 10.0f;
  BackgroundMap map(p);
  const Eigen::Vector2f wall(5.0f, 0.0f), leg(2.0f, 1.0f);
  double t = hold(map, { wall }, 0.0, 0.5);
  EXPECT_GT(map.level(wall, t), 0.95f) << "held since the map began: background from the first scans";
  t = hold(map, { wall }, t + 0.1, 60.0);
  t = hold(map, { wall, leg }, t + 0.1, 10.0);  // a person stands there for one time constant
  EXPECT_NEAR(map.level(leg, t), 1.0 - std::exp(-1.0), 0.03);
  EXPECT_GT(map.level(wall, t), 0.99f);
  t = hold(map, { wall, leg }, t + 0.1, 20.0);
  EXPECT_NEAR(map.level(leg, t), 1.0 - std::exp(-3.0), 0.03);
  // many returns in one cell in one scan count once
  BackgroundMap dense(p);
  double u = hold(dense, { wall }, 0.0, 60.0);
  std::vector<Eigen::Vector2f> many(50, leg);
  many.push_back(wall);
  u = hold(dense, many, u + 0.1, 10.0);
  EXPECT_NEAR(dense.level(leg, u), 1.0 - std::exp(-1.0), 0.03);
}

TEST(BackgroundMap, ItFadesWhenTheCellIsLeftAndLooksAtTheNeighbours)
{
  BackgroundParameters p;
  p.time_constant = 5.0f;
  BackgroundMap map(p);
  const Eigen::Vector2f leg(-1.0f, 3.0f);
  const double t = hold(map, { leg }, 0.0, 30.0);
  const float held = map.level(leg, t);
  EXPECT_GT(held, 0.99f);
  EXPECT_NEAR(map.level(leg + Eigen::Vector2f(0.1f, -0.1f), t), held, 1e-6) << "a neighbouring cell";
  EXPECT_EQ(map.level(leg + Eigen::Vector2f(0.3f, 0.0f), t), 0.0f) << "three cells away";
  EXPECT_EQ(map.level(Eigen::Vector2f(NAN, 0.0f), t), 0.0f);
  // the scans go on without it: left for one time constant
  const double later = hold(map, { Eigen::Vector2f(8.0f, 8.0f) }, t + 0.1, 5.0);
  EXPECT_NEAR(map.level(leg, later), held * std::exp(-1.0), 0.02);
  EXPECT_NEAR(map.level(leg, later + 100.0), map.level(leg, later), 1e-5) << "no scans since: nothing new is known";
  // a person walking through, 0.5 m/s, into a room mapped for 20 s: each cell held for 0.2 s
  BackgroundMap walk(p);
  double u = hold(walk, { Eigen::Vector2f(9.0f, 9.0f) }, 0.0, 20.0);
  for (int k = 0; k < 50; ++k)
    walk.add({ Eigen::Vector2f(9.0f, 9.0f), Eigen::Vector2f(0.05f * static_cast<float>(k), 0.0f) }, u += 0.1);
  EXPECT_LT(walk.level(Eigen::Vector2f(2.45f, 0.0f), u), 0.1f);
}

TEST(BackgroundMap, TimeGoingBackwardsForgetsAndTheSizeIsBounded)
{
  BackgroundParameters p;
  p.max_cells = 1000;
  BackgroundMap map(p);
  const Eigen::Vector2f leg(1.0f, 1.0f);
  hold(map, { leg }, 100.0, 5.0);
  EXPECT_GT(map.level(leg, 104.9), 0.3f);
  map.add({}, 50.0);
  EXPECT_EQ(map.level(leg, 50.0), 0.0f);
  EXPECT_EQ(map.size(), 0u);
  // a scan of 2000 distinct cells: pruned back under the bound, the cells just hit kept
  std::vector<Eigen::Vector2f> wide;
  for (int k = 0; k < 2000; ++k)
    wide.emplace_back(0.5f * static_cast<float>(k % 50), 0.5f * static_cast<float>(k / 50));
  map.add(wide, 60.0);
  EXPECT_LE(map.size(), 1000u);
  map.add({ leg }, 60.1);
  EXPECT_GT(map.level(leg, 60.1), 0.0f);
  p.time_constant = 0.0f;
  EXPECT_THROW({ BackgroundMap bad(p); }, std::invalid_argument);
}
