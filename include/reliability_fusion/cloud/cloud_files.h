// Readers for the raw LiDAR scan files of public data sets (ROS-free, PCL-free): KITTI's velodyne
// .bin (float32 x, y, z, intensity) and nuScenes' .pcd.bin (float32 x, y, z, intensity, ring).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace reliability_fusion
{

/// "kitti" (4 floats per point), "nuscenes" (5), or "pcd"; from the file name: *.pcd.bin is
/// nuscenes, *.bin kitti, *.pcd pcd; "" when the name says nothing.
std::string cloudFormatFromName(const std::string& path);

/// Floats per point of a raw binary format ("kitti" 4, "nuscenes" 5); throws std::invalid_argument
/// for any other name.
int floatsPerPoint(const std::string& format);

/// The x, y, z of every point of a little-endian float32 file with `floats_per_point` values per
/// point. Throws std::runtime_error when the file cannot be read or its size is not a whole
/// number of points.
std::vector<Eigen::Vector3f> readBinaryCloud(const std::string& path, int floats_per_point);

}  // namespace reliability_fusion
