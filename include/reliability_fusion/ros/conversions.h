// Conversions between ROS messages and the ROS-free cores' types (no PCL).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <sensor_msgs/PointCloud2.h>

namespace reliability_fusion
{

/// The x, y, z of a PointCloud2 (FLOAT32 or FLOAT64 fields, any point layout, organized or not,
/// NaN points kept). Every field and step is checked (in unsigned 64-bit arithmetic) before any
/// byte is read: throws std::invalid_argument with a clear message when the cloud is empty or
/// big-endian, has no (or two) x/y/z fields, a field of another type or outside point_step, a
/// row_step below width * point_step, data of another size than row_step * height, or more than
/// kMaxCloudPoints points.
std::vector<Eigen::Vector3f> cloudToPoints(const sensor_msgs::PointCloud2& cloud);

/// An unorganized FLOAT32 cloud of the points; with `intensity`, a fourth field of that value per
/// point (e.g. a cluster's score, for rviz's Intensity colouring).
sensor_msgs::PointCloud2 pointsToCloud(const std_msgs::Header& header, const std::vector<Eigen::Vector3f>& points,
                                       const std::vector<float>* intensity = nullptr);

}  // namespace reliability_fusion
