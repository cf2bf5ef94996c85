// Synthetic LiDAR scans of a scene with people and distractors, for tests, benchmarks and the
// demo bag. Ray casting against simple primitives; ROS-free and PCL-free (Eigen only).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace reliability_fusion
{

/// A scene in a frame whose z is up and whose ground is z = 0.
struct SyntheticScene
{
  struct Cylinder  ///< vertical
  {
    Eigen::Vector2f centre;
    float radius, z0, z1;
  };
  struct Sphere
  {
    Eigen::Vector3f centre;
    float radius;
  };
  struct Box  ///< axis-aligned
  {
    Eigen::Vector3f min, max;
  };
  bool floor = true;
  float wall_y = 0.0f;  ///< > 0: walls at y = +-wall_y (a hallway along x)
  std::vector<Cylinder> cylinders;
  std::vector<Sphere> spheres;
  std::vector<Box> boxes;

  /// Adds a standing person (legs, torso, arms, head; height ~1.75 m) at (x, y).
  void addPerson(float x, float y, float height = 1.75f);
  void addPole(float x, float y, float height = 2.0f, float radius = 0.05f);
  void addBox(float x, float y, float size_x, float size_y, float height);
  /// A chair-height blob (a sphere of radius 0.35 m centred 0.45 m above the ground).
  void addBlob(float x, float y);
};

/// A spinning multi-beam LiDAR at `sensor` (scene frame), beams evenly spread in elevation.
struct LidarModel
{
  int beams = 64;
  float min_elevation_deg = -25.0f;
  float max_elevation_deg = 15.0f;
  int azimuth_steps = 1800;       ///< per revolution (0.2 degrees)
  float max_range = 60.0f;
  float range_noise = 0.01f;      ///< standard deviation, m
  float dropout = 0.0f;           ///< probability that a return is lost (low reflectivity)
  float min_azimuth_deg = -180.0f;///< restrict the scan to an azimuth range
  float max_azimuth_deg = 180.0f;
};

/// One scan: points in the sensor's own frame (x forward, z up, origin at the sensor). Rays that
/// hit nothing produce no point unless `keep_misses` (then NaN points: an organized scan of
/// beams x azimuth_steps).
std::vector<Eigen::Vector3f> scanScene(const SyntheticScene& scene, const LidarModel& lidar,
                                       const Eigen::Vector3f& sensor, std::mt19937& rng, bool keep_misses = false);

}  // namespace reliability_fusion
