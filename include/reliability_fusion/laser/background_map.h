// The laser tracker's background: how long each 0.1 m cell of the floor (odometry frame) has held
// a return lately. Furniture, walls and the robot's own fixtures hold their cells scan after scan;
// a person walking in does not, until they have stood still for a while. An exponentially fading
// hit rate per cell, with a time constant, as a share of the rate of a cell hit in every scan since
// the map began: on a map older than a few time constants, a cell hit in every scan for one time
// constant reads 0.63, for three 0.95; on a young map, a cell hit since it began reads 1 at once
// (the furniture is background from the first scans). Cells are kept in a hash map; beyond
// max_cells the most faded are pruned.
// ROS-free (std + Eigen).
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace reliability_fusion
{

struct BackgroundParameters
{
  float cell = 0.1f;           ///< m
  float time_constant = 5.0f;  ///< s: how long a cell must be held to read 0.63
  std::size_t max_cells = 200000;  ///< faded cells are pruned beyond this

  /// Throws std::invalid_argument naming the first bad parameter and its range.
  void validate() const;
};

class BackgroundMap
{
public:
  explicit BackgroundMap(const BackgroundParameters& parameters = BackgroundParameters());

  /// The returns of one scan at `stamp` (odometry frame): each cell hit counts once per scan. A
  /// stamp earlier than the last forgets the map (time went backwards).
  void add(const std::vector<Eigen::Vector2f>& returns, double stamp);
  /// The background level in [0, 1) at `point` at `stamp`: the highest of its cell and the eight
  /// around it (a leg seen a few centimetres off is still on its furniture's cells).
  float level(const Eigen::Vector2f& point, double stamp) const;
  void reset();
  std::size_t size() const { return cells_.size(); }

private:
  struct Cell
  {
    float value = 0.0f;
    double stamp = 0.0;  // of the last update
  };
  /// The cell of a coordinate, false beyond +-1e6 m (or not a number): such a point is no floor.
  bool cellOf(float v, long& index) const;
  static std::uint64_t key(long ix, long iy)
  {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) | static_cast<std::uint32_t>(iy);
  }
  float faded(const Cell& c, double stamp) const;
  float share(float faded_value, double stamp) const;
  void prune(double stamp);

  BackgroundParameters p_;
  std::unordered_map<std::uint64_t, Cell> cells_;
  double last_stamp_ = 0.0, first_stamp_ = 0.0;
  bool has_stamp_ = false;
};

}  // namespace reliability_fusion
