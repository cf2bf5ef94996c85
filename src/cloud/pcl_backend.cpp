// The only translation unit of the point-cloud scorer that includes PCL (builds with PCL are slow).
#include "reliability_fusion/cloud/pcl_backend.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace reliability_fusion
{

namespace
{
pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const std::vector<Eigen::Vector3f>& points)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const auto& q : points)
    cloud->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  return cloud;
}
}  // namespace

std::vector<Eigen::Vector3f> voxelGridFilter(const std::vector<Eigen::Vector3f>& points, float leaf)
{
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(toPcl(points));
  grid.setLeafSize(leaf, leaf, leaf);
  pcl::PointCloud<pcl::PointXYZ> filtered;
  grid.filter(filtered);
  std::vector<Eigen::Vector3f> out;
  out.reserve(filtered.size());
  for (const auto& q : filtered)
    out.emplace_back(q.x, q.y, q.z);
  return out;
}

PlaneFit fitPlaneNearAxis(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& axis,
                          float max_tilt_rad, float tolerance, int max_iterations)
{
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(axis);
  seg.setEpsAngle(max_tilt_rad);
  seg.setDistanceThreshold(tolerance);
  seg.setMaxIterations(max_iterations);
  seg.setInputCloud(toPcl(points));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  PlaneFit fit;
  if (coefficients.values.size() != 4)
    return fit;
  fit.found = true;
  fit.normal = Eigen::Vector3f(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  fit.d = coefficients.values[3];
  fit.inliers = std::move(inliers.indices);
  return fit;
}

std::vector<ClusterIndices> euclideanClusters(const std::vector<Eigen::Vector3f>& points, float tolerance,
                                              int min_size, int max_size)
{
  std::vector<ClusterIndices> out;
  if (points.empty())
    return out;
  const auto cloud = toPcl(points);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance);
  ec.setMinClusterSize(min_size);
  ec.setMaxClusterSize(max_size);
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);
  out.reserve(clusters.size());
  for (auto& c : clusters)
    out.push_back(std::move(c.indices));
  return out;
}

}  // namespace reliability_fusion
