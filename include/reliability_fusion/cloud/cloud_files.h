// Readers of point-cloud files (ROS-free): PCD (the header checked here, the body read by PCL's
// PCDReader), KITTI's velodyne .bin (float32 x, y, z, intensity) and nuScenes' .pcd.bin (float32
// x, y, z, intensity, ring). Every reader refuses a file beyond the limits below, or one whose
// header does not match its length, before it allocates anything for the points: a hostile or
// damaged file ends in a std::runtime_error naming the file and what is wrong, never a crash.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace reliability_fusion
{

/// Points of the largest cloud read (a 128-beam LiDAR gives ~2.6 * 10^5 per turn).
constexpr std::uint64_t kMaxCloudPoints = 10000000;
/// Bytes of point data (points x bytes per point) of the largest cloud read: 1 GiB.
constexpr std::uint64_t kMaxCloudBytes = 1ULL << 30;
/// PCD header limits: bytes before the DATA line's end, fields, bytes per point.
constexpr std::uint64_t kMaxPcdHeaderBytes = 65536;
constexpr std::size_t kMaxPcdFields = 256;
constexpr std::uint64_t kMaxPcdPointStep = 65536;
/// LZF (PCD's binary_compressed) expands at most 264 bytes from a 3-byte back-reference: a file
/// that claims more than this ratio is corrupt.
constexpr std::uint64_t kMaxLzfRatio = 90;

/// "kitti" (4 floats per point), "nuscenes" (5), or "pcd"; from the file name: *.pcd.bin is
/// nuscenes, *.bin kitti, *.pcd pcd; "" when the name says nothing.
std::string cloudFormatFromName(const std::string& path);

/// Floats per point of a raw binary format ("kitti" 4, "nuscenes" 5); throws std::invalid_argument
/// for any other name.
int floatsPerPoint(const std::string& format);

/// The x, y, z of every point of a little-endian float32 file with `floats_per_point` values per
/// point. Throws std::runtime_error "'PATH': ..." when the file cannot be read, is empty, its size
/// is not a whole number of points, or it has more than kMaxCloudPoints points.
std::vector<Eigen::Vector3f> readBinaryCloud(const std::string& path, int floats_per_point);

/// One field of a PCD header.
struct PcdField
{
  std::string name;
  char type = 'F';             ///< I, U or F
  unsigned size = 4;           ///< bytes of one value: 1, 2, 4, 8 (F: 4 or 8)
  std::uint64_t count = 1;     ///< values per point
  std::uint64_t offset = 0;    ///< byte offset in a point
};

enum class PcdData
{
  Ascii,
  Binary,
  BinaryCompressed
};

/// A PCD header that passed checkPcdHeader.
struct PcdHeader
{
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 0, points = 0, point_step = 0;
  PcdData data = PcdData::Ascii;
  std::uint64_t data_offset = 0;  ///< the first byte after the DATA line
  std::uint64_t compressed_size = 0, uncompressed_size = 0;  ///< binary_compressed only
  int xyz[3] = { -1, -1, -1 };    ///< indices of the x, y, z fields
};

/// Reads and checks the header of a PCD file of `file_size` bytes from `in` (at the file's
/// start), in the strict form PCL writes (PCD v0.5-0.7, LF line ends): `# comment` and empty
/// lines, then exactly VERSION, FIELDS, SIZE, TYPE, [COUNT], WIDTH, HEIGHT, [VIEWPOINT], POINTS,
/// DATA in this order; SIZE/TYPE/COUNT one value per field (sizes 1, 2, 4, 8; types I, U, F, F only
/// 4 or 8; counts >= 1); x, y and z fields of one F value each; WIDTH * HEIGHT = POINTS <=
/// kMaxCloudPoints; the data's size against the file's length (ascii: at least two bytes per
/// value; binary: POINTS * point size; binary_compressed: the compressed size in the file, the
/// uncompressed size POINTS * point size, at most kMaxLzfRatio times the compressed size, no '_'
/// padding fields); and no line after DATA that PCL's reader would take for a header line.
/// Throws std::runtime_error saying what is wrong (without the file name).
PcdHeader checkPcdHeader(std::istream& in, std::uint64_t file_size);

/// The x, y, z of every point of PCD point data in the layout of `header` (point_step bytes per
/// point, the x, y, z fields at their offsets, float32 or float64); `data` holds header.points
/// points. Throws std::runtime_error when its size does not match.
std::vector<Eigen::Vector3f> pcdPoints(const PcdHeader& header, const std::vector<std::uint8_t>& data);

/// A PCD file's points: checkPcdHeader, then PCL's PCDReader (silenced) on a file that passed,
/// then the reader's result checked against the header. Throws std::runtime_error "'PATH': ...".
std::vector<Eigen::Vector3f> readPcdFile(const std::string& path);

}  // namespace reliability_fusion
