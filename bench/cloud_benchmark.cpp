// Cloud scorer vs a naive pipeline (the same steps without voxel downsampling and without the
// region of interest, PCL's kd-tree clustering) on the same generated clouds, one core, same run.
// Run: scripts/bench
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "reliability_fusion/cloud/cloud_scorer.h"
#include "reliability_fusion/cloud/synthetic_scene.h"

using namespace reliability_fusion;

namespace
{
double msPerCloud(CloudScorer& scorer, const std::vector<Eigen::Vector3f>& cloud, int runs, CloudScore& last)
{
  std::vector<double> t;
  for (int i = 0; i < runs; ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    last = scorer.process(cloud);
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
}  // namespace

int main()
{
  SyntheticScene hallway;
  hallway.wall_y = 3.0f;
  hallway.addPerson(5.0f, 0.5f);
  hallway.addPerson(9.0f, -1.0f);
  hallway.addPole(4.0f, -1.5f);
  hallway.addBox(7.0f, 1.5f, 0.5f, 0.5f, 1.2f);
  hallway.addBlob(3.0f, -2.0f);
  std::mt19937 rng(1);
  LidarModel lidar;  // 64 beams x 1800 azimuth steps
  const auto scan = scanScene(hallway, lidar, Eigen::Vector3f(0, 0, 1.7f), rng);
  // a 640x480 organized depth cloud: a camera 1 m high, 58 x 44 degrees, in its optical frame
  LidarModel depth;
  depth.beams = 480;
  depth.min_elevation_deg = -22.0f;
  depth.max_elevation_deg = 22.0f;
  depth.azimuth_steps = 640;
  depth.min_azimuth_deg = -29.0f;
  depth.max_azimuth_deg = 29.0f;
  depth.max_range = 8.0f;
  const auto body = scanScene(hallway, depth, Eigen::Vector3f(0, 0, 1.0f), rng, true);
  std::vector<Eigen::Vector3f> optical;
  for (const auto& q : body)
    optical.emplace_back(-q.y(), -q.z(), q.x());

  std::printf("cloud scorer benchmark (median of 15 runs, one core)\n");
  std::printf("%-40s %9s %12s %12s %9s %9s %12s\n", "cloud", "points", "scorer ms", "naive ms", "speed-up", "score",
              "naive score");
  struct Case
  {
    const char* name;
    const std::vector<Eigen::Vector3f>* cloud;
    const char* up;
  };
  for (const Case& c : { Case{ "64-beam LiDAR hallway (generated)", &scan, "z" },
                         Case{ "640x480 organized depth (generated)", &optical, "-y" } })
  {
    CloudScorerParameters p;
    p.up_axis = c.up;
    CloudScorer scorer(p);
    CloudScorerParameters n = p;
    n.voxel_size = 0.0f;
    n.min_range = 0.0f;
    n.max_range = 1000.0f;
    n.clustering = "euclidean";
    n.cluster_tolerance = 0.25f;
    n.max_cluster_points = 1000000;
    CloudScorer naive(n);
    CloudScore a, b;
    const double ms = msPerCloud(scorer, *c.cloud, 15, a);
    const double naive_ms = msPerCloud(naive, *c.cloud, 5, b);
    std::printf("%-40s %9zu %12.1f %12.1f %8.1fx %9.2f %12.2f%s\n", c.name, c.cloud->size(), ms, naive_ms, naive_ms / ms,
                a.score, b.score, b.ground_found ? "" : " (no ground)");
  }
  return 0;
}
