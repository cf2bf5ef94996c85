#include "reliability_fusion/cloud/clustering.h"

#include <algorithm>
#include <cmath>

namespace reliability_fusion
{

OffGroundPoints offGroundPoints(const std::vector<Eigen::Vector3f>& cloud, const GroundFrame& ground,
                                const CloudScorerParameters& p)
{
  OffGroundPoints objects;
  for (const auto& q : cloud)
  {
    const float h = ground.height(q);
    if (h > p.ground_band && h < p.max_height)
    {
      objects.points.push_back(q);
      objects.heights.push_back(h);
    }
  }
  return objects;
}

std::vector<ClusterIndices> gridClusters(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& origin,
                                         const GroundFrame& ground, float cell, float max_range, int min_points,
                                         int max_points)
{
  // cell of each point (a linked list of the points per cell)
  const int half = static_cast<int>(std::ceil(max_range / cell)) + 1;
  const int side = 2 * half + 1;
  std::vector<int> cell_of(points.size());
  std::vector<int> head(static_cast<std::size_t>(side) * side, -1), next(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Eigen::Vector3f rel = points[i] - origin;
    const int cx = std::clamp(static_cast<int>(std::floor(ground.forward.dot(rel) / cell)) + half, 0, side - 1);
    const int cy = std::clamp(static_cast<int>(std::floor(ground.left.dot(rel) / cell)) + half, 0, side - 1);
    const int c = cy * side + cx;
    cell_of[i] = c;
    next[i] = head[static_cast<std::size_t>(c)];
    head[static_cast<std::size_t>(c)] = static_cast<int>(i);
  }
  // 8-connected components of the occupied cells
  std::vector<ClusterIndices> clusters;
  std::vector<char> visited(head.size(), 0);
  std::vector<int> stack;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const int start = cell_of[i];
    if (visited[static_cast<std::size_t>(start)])
      continue;
    ClusterIndices component;
    visited[static_cast<std::size_t>(start)] = 1;
    stack.assign(1, start);
    while (!stack.empty())
    {
      const int c = stack.back();
      stack.pop_back();
      for (int j = head[static_cast<std::size_t>(c)]; j >= 0; j = next[static_cast<std::size_t>(j)])
        component.push_back(j);
      const int x = c % side, y = c / side;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= side || ny >= side)
            continue;
          const int n = ny * side + nx;
          if (!visited[static_cast<std::size_t>(n)] && head[static_cast<std::size_t>(n)] >= 0)
          {
            visited[static_cast<std::size_t>(n)] = 1;
            stack.push_back(n);
          }
        }
    }
    const int size = static_cast<int>(component.size());
    if (size >= min_points && size <= max_points)
      clusters.push_back(std::move(component));
  }
  return clusters;
}

std::vector<ClusterIndices> clusterPoints(const OffGroundPoints& objects, const Eigen::Vector3f& origin,
                                          const GroundFrame& ground, const CloudScorerParameters& p)
{
  if (objects.points.empty())
    return {};
  if (p.clustering == "euclidean")
    return euclideanClusters(objects.points, p.cluster_tolerance, p.min_cluster_points, p.max_cluster_points);
  return gridClusters(objects.points, origin, ground, p.cluster_tolerance, p.max_range, p.min_cluster_points,
                      p.max_cluster_points);
}

}  // namespace reliability_fusion
