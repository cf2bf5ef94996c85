#include "reliability_fusion/cloud/cloud_tracker.h"

#include <algorithm>
#include <cmath>

namespace reliability_fusion
{

void CloudTracker::reset()
{
  has_track_ = false;
  missed_ = 0;
  challenged_ = 0;
  velocity_known_ = false;
  velocity_.setZero();
}

int CloudTracker::update(const std::vector<ClusterScore>& clusters, const Eigen::Isometry3f& to_work,
                         const GroundFrame& ground)
{
  int chosen = -1;
  if (has_track_)
    chosen = continueTrack(clusters, to_work, ground);
  if (!has_track_)
    return startTrack(clusters, to_work);
  if (betterPerson(clusters, chosen) < 0)
  {
    challenged_ = 0;
    return chosen;
  }
  if (++challenged_ < p_.switch_clouds)
    return chosen;
  reset();  // the track started on the wrong cluster, or a nearer person came: give it up
  return startTrack(clusters, to_work);
}

int CloudTracker::betterPerson(const std::vector<ClusterScore>& clusters, int tracked) const
{
  int best = -1;
  for (std::size_t i = 0; i < clusters.size(); ++i)
  {
    const ClusterScore& c = clusters[i];
    if (static_cast<int>(i) != tracked && c.score >= p_.start_score && c.in_fov &&
        (best < 0 || c.range < clusters[static_cast<std::size_t>(best)].range))
      best = static_cast<int>(i);
  }
  if (best < 0 || tracked < 0)
    return best;  // none, or the track coasts while a person is in view
  const ClusterScore& t = clusters[static_cast<std::size_t>(tracked)];
  const bool weak = t.score < p_.start_score || !t.in_fov;
  return weak || clusters[static_cast<std::size_t>(best)].range < t.range - p_.switch_margin ? best : -1;
}

int CloudTracker::continueTrack(const std::vector<ClusterScore>& clusters, const Eigen::Isometry3f& to_work,
                                const GroundFrame& ground)
{
  const Eigen::Vector3f prediction = position_ + velocity_;
  // seen once: the velocity (the person's and the sensor's own motion) is not known yet, so the
  // second sighting may be farther (start_gate, growing once if that cloud missed it), but beyond
  // `gate` only a cluster likely to be a person (start_score) is taken for it
  const bool first_step = !velocity_known_;
  const float wide = std::max(p_.start_gate, p_.gate) * static_cast<float>(std::min(1 + missed_, 2));
  float best = first_step ? wide : p_.gate;
  int chosen = -1;
  for (std::size_t i = 0; i < clusters.size(); ++i)
  {
    if (clusters[i].score < p_.match_score)
      continue;
    const Eigen::Vector3f d = Eigen::Vector3f(to_work * clusters[i].centroid) - prediction;
    const float distance = std::hypot(ground.forward.dot(d), ground.left.dot(d));
    if (distance > p_.gate && clusters[i].score < p_.start_score)
      continue;
    if (distance <= best)
    {
      best = distance;
      chosen = static_cast<int>(i);
    }
  }
  if (chosen >= 0)
  {
    const Eigen::Vector3f now = to_work * clusters[static_cast<std::size_t>(chosen)].centroid;
    velocity_ = first_step ? Eigen::Vector3f((now - position_) / static_cast<float>(1 + missed_))
                           : Eigen::Vector3f(0.5f * (now - position_) + 0.5f * velocity_);
    position_ = now;
    missed_ = 0;
    velocity_known_ = true;
  }
  else
  {
    position_ = prediction;
    if (++missed_ > p_.lost_clouds)
      reset();
  }
  return chosen;
}

int CloudTracker::startTrack(const std::vector<ClusterScore>& clusters, const Eigen::Isometry3f& to_work)
{
  float nearest = 1e9f;
  int chosen = -1;
  for (std::size_t i = 0; i < clusters.size(); ++i)
  {
    const ClusterScore& c = clusters[i];
    if (c.score >= p_.start_score && c.in_fov && c.range < nearest)
    {
      nearest = c.range;
      chosen = static_cast<int>(i);
    }
  }
  if (chosen >= 0)
  {
    has_track_ = true;
    id_ = next_id_++;
    position_ = to_work * clusters[static_cast<std::size_t>(chosen)].centroid;
    velocity_.setZero();
    missed_ = 0;
    velocity_known_ = false;
  }
  return chosen;
}

}  // namespace reliability_fusion
