// Synthetic 2-D laser scans at knee height, for tests and benchmarks: people are two small
// circles (legs), clutter is chair and table legs (thinner circles in a rectangle), walls and
// boxes are line segments. Ray casting; ROS-free (Eigen only).
#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "reliability_fusion/laser/planar_scan.h"

namespace reliability_fusion
{

/// A scene in the laser's frame (x forward, y left, the laser at the origin).
struct PlanarScene
{
  struct Circle
  {
    Eigen::Vector2f centre;
    float radius;
  };
  struct Wall
  {
    Eigen::Vector2f a, b;
  };
  std::vector<Circle> circles;
  std::vector<Wall> walls;

  /// A person at (x, y) walking towards `heading` (rad): legs of `leg_radius`, `stance` apart
  /// side to side and `stride` apart along the heading (0: standing).
  void addPerson(float x, float y, float heading = 0.0f, float stride = 0.0f, float leg_radius = 0.06f,
                 float stance = 0.2f);
  /// Four legs at the corners of a size x size square centred at (x, y).
  void addChair(float x, float y, float size = 0.45f, float leg_radius = 0.015f);
  /// Four legs at the corners of a size_x x size_y table centred at (x, y).
  void addTable(float x, float y, float size_x = 1.2f, float size_y = 0.8f, float leg_radius = 0.03f);
  void addWall(const Eigen::Vector2f& a, const Eigen::Vector2f& b);
  /// An axis-aligned box (four walls).
  void addBox(float x, float y, float size_x, float size_y);
};

struct LaserModel
{
  int beams = 720;
  float fov_deg = 270.0f;          ///< centred on x
  float range_min = 0.05f, range_max = 20.0f;
  float range_noise = 0.01f;       ///< standard deviation, m
  float dropout = 0.0f;            ///< probability that a return is lost (NaN)
};

/// One scan of the scene: misses are +inf (REP 117), lost returns NaN.
PlanarScan scanPlanarScene(const PlanarScene& scene, const LaserModel& laser, std::mt19937& rng, double stamp = 0.0);

}  // namespace reliability_fusion
