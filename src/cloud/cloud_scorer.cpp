#include "reliability_fusion/cloud/cloud_scorer.h"

#include "reliability_fusion/cloud/cluster_splitting.h"
#include "reliability_fusion/cloud/clustering.h"
#include "reliability_fusion/cloud/ground.h"
#include "reliability_fusion/cloud/pcl_backend.h"
#include "reliability_fusion/cloud/visibility.h"

namespace reliability_fusion
{

CloudScorer::CloudScorer(const CloudScorerParameters& parameters)
  : parameters_(parameters), tracker_(parameters)
{
  parameters_.validate();
}

std::vector<Eigen::Vector3f> regionOfInterest(const std::vector<Eigen::Vector3f>& input,
                                              const Eigen::Isometry3f& to_work, const CloudScorerParameters& p,
                                              int& valid_points)
{
  std::vector<Eigen::Vector3f> roi;
  roi.reserve(input.size());
  for (const auto& q : input)
  {
    if (!q.allFinite())
      continue;
    ++valid_points;
    const float r = q.norm();
    if (r < p.min_range || r > p.max_range)
      continue;
    roi.push_back(to_work * q);
  }
  return roi;
}

void scoreClusters(const std::vector<ClusterIndices>& clusters, const OffGroundPoints& objects, const ViewLimits& view,
                   const GroundFrame& ground, const CloudScorerParameters& p, std::vector<ClusterScore>& scored)
{
  std::vector<Eigen::Vector2f> polar;  // made once, when a cluster's bottom needs explaining
  for (std::size_t i = 0; i < scored.size(); ++i)
  {
    ClusterScore& c = scored[i];
    c.top_cut = topCut(c.top, c.range, view);
    if (c.bottom > p.bottom_max)
    {
      if (polar.empty())
        polar = polarCoordinates(objects, ground);
      c.hidden_below = hiddenBelow(clusters[i], objects, polar, view);
    }
    c.likeness = personLikeness(c, p);
    c.score = calibratedScore(c.likeness, p);
  }
}

CloudScore CloudScorer::process(const std::vector<Eigen::Vector3f>& input,
                                const std::optional<Eigen::Isometry3f>& sensor_to_base)
{
  const CloudScorerParameters& p = parameters_;
  CloudScore result;
  const Eigen::Isometry3f to_work = sensor_to_base ? *sensor_to_base : Eigen::Isometry3f::Identity();
  const Eigen::Vector3f origin = to_work.translation();

  // 1. region of interest, 2. voxel grid
  std::vector<Eigen::Vector3f> cloud = regionOfInterest(input, to_work, p, result.valid_points);
  if (cloud.size() < 10)
    return result;
  if (p.voxel_size > 0.0f)
    cloud = voxelGridFilter(cloud, p.voxel_size);

  // 3. ground: the plane that defines "up" and the heights
  const GroundFrame ground = findGround(cloud, origin, sensor_to_base.has_value(), p);
  result.ground_found = ground.found;
  result.ground_fallback = ground.fallback;
  if (!ground.found)
    return result;
  result.ground = groundInInputFrame(ground, to_work);

  // 4. off-ground points, 5. clusters, split at head peaks
  const OffGroundPoints objects = offGroundPoints(cloud, ground, p);
  const std::vector<ClusterIndices> clusters =
      splitAtHeadPeaks(clusterPoints(objects, origin, ground, p), objects, ground, p);

  // 6. features and scores
  const Eigen::Isometry3f to_input = to_work.inverse();
  result.clusters.reserve(clusters.size());
  for (const auto& idx : clusters)
    result.clusters.push_back(clusterFeatures(idx, objects, ground, origin, to_input, p));
  scoreClusters(clusters, objects, viewLimits(cloud, ground), ground, p, result.clusters);

  // 7. tracking
  const int chosen = tracker_.update(result.clusters, to_work, ground);
  result.track_id = tracker_.id();
  if (chosen >= 0)
  {
    const ClusterScore& c = result.clusters[static_cast<std::size_t>(chosen)];
    result.detected = true;
    result.score = c.score;
    result.position = c.centroid;
    result.points = c.points;
    result.tracked = chosen;
  }
  else if (tracker_.hasTrack())
  {
    result.position = to_input * tracker_.position();
  }
  return result;
}

}  // namespace reliability_fusion
