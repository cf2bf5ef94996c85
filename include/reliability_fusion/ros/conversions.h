// Conversions between ROS messages and the ROS-free cores' types (no PCL).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <sensor_msgs/PointCloud2.h>

namespace reliability_fusion
{

/// The x, y, z of a PointCloud2 (FLOAT32 or FLOAT64 fields, any point layout, organized or not,
/// NaN points kept). Throws std::invalid_argument with a clear message when the cloud is empty,
/// has no x/y/z fields, or its data size does not match width, height, point_step and row_step.
std::vector<Eigen::Vector3f> cloudToPoints(const sensor_msgs::PointCloud2& cloud);

/// An unorganized FLOAT32 cloud of the points; with `intensity`, a fourth field of that value per
/// point (e.g. a cluster's score, for rviz's Intensity colouring).
sensor_msgs::PointCloud2 pointsToCloud(const std_msgs::Header& header, const std::vector<Eigen::Vector3f>& points,
                                       const std::vector<float>* intensity = nullptr);

}  // namespace reliability_fusion
