// Tracking of the point-cloud scorer: one person, nearest neighbour within a gate around a
// constant-velocity prediction; a new track starts on the nearest person-like cluster in the
// safety field of view, and a track is given up for a better person (nearer, or the track's own
// cluster weak, outside the field of view or not seen) seen for switch_clouds clouds in a row.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reliability_fusion/cloud/cloud_parameters.h"
#include "reliability_fusion/cloud/ground.h"
#include "reliability_fusion/cloud/person_features.h"

namespace reliability_fusion
{

class CloudTracker
{
public:
  explicit CloudTracker(const CloudScorerParameters& parameters) : p_(parameters) {}

  /// One cloud's clusters (centroids in the input frame; `to_work` maps them into the work frame,
  /// whose ground plane `ground` gives the horizontal distances). Returns the index of the tracked
  /// cluster, or -1 when the track coasts (or there is none). A track given up for a better person
  /// is replaced by a new one (a new id) on it.
  int update(const std::vector<ClusterScore>& clusters, const Eigen::Isometry3f& to_work, const GroundFrame& ground);
  void reset();

  bool hasTrack() const { return has_track_; }
  std::uint32_t id() const { return has_track_ ? id_ : 0; }
  const Eigen::Vector3f& position() const { return position_; }  ///< work frame (the prediction when coasting)

private:
  int continueTrack(const std::vector<ClusterScore>& clusters, const Eigen::Isometry3f& to_work,
                    const GroundFrame& ground);
  int startTrack(const std::vector<ClusterScore>& clusters, const Eigen::Isometry3f& to_work);
  /// The nearest cluster in the field of view scoring >= start_score other than `tracked`, if it is
  /// better than the tracked one (-1: none is).
  int betterPerson(const std::vector<ClusterScore>& clusters, int tracked) const;

  CloudScorerParameters p_;
  bool has_track_ = false;
  std::uint32_t next_id_ = 1, id_ = 0;
  Eigen::Vector3f position_ = Eigen::Vector3f::Zero();  // work frame
  Eigen::Vector3f velocity_ = Eigen::Vector3f::Zero();
  int missed_ = 0;
  bool velocity_known_ = false;  // the track was seen in two clouds
  int challenged_ = 0;  // clouds in a row with a better person than the tracked one
};

}  // namespace reliability_fusion
