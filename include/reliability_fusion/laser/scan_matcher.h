// The laser's own motion between two scans, from the scans alone (no odometry needed): a
// trimmed point-to-point ICP on the segment points, nearest neighbours in a grid. The tracker
// uses it to keep tracks in place while the robot drives and turns, and to tell a walking person
// from furniture that only seems to move. ROS-free.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reliability_fusion
{

struct ScanMatcherParameters
{
  int iterations = 12;
  float max_distance = 0.5f;     ///< m: pairs farther apart are ignored in the first iteration ...
  float min_distance = 0.08f;    ///< ... shrinking to this in the last one
  int max_points = 400;          ///< the current scan's points are subsampled to at most this many
  int min_pairs = 30;            ///< fewer pairs: no estimate
  float max_translation = 1.0f;  ///< m between two scans; more: no estimate
  float max_rotation_deg = 30.0f;

  void validate() const;
};

struct ScanMotion
{
  bool valid = false;
  /// Maps a point of the current scan's frame into the previous scan's frame.
  Eigen::Isometry2f current_to_previous = Eigen::Isometry2f::Identity();
  int pairs = 0;
  float rms = 0.0f;  ///< m, of the pairs of the last iteration
};

class ScanMatcher
{
public:
  explicit ScanMatcher(const ScanMatcherParameters& parameters);
  /// The motion from the previous `points` given to this call to these (invalid on the first
  /// call, or when the scans do not overlap enough). `guess`: the expected motion (e.g. the last
  /// one).
  ScanMotion match(const std::vector<Eigen::Vector2f>& points,
                   const Eigen::Isometry2f& guess = Eigen::Isometry2f::Identity());
  void reset() { previous_.clear(); }

private:
  void buildGrid();
  int nearest(const Eigen::Vector2f& q, float max_distance) const;

  ScanMatcherParameters p_;
  std::vector<Eigen::Vector2f> previous_;
  // grid over previous_: cell -> first point, next point in the same cell
  float cell_ = 0.5f;
  Eigen::Vector2f origin_ = Eigen::Vector2f::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<int> head_, next_;
};

}  // namespace reliability_fusion
