#include "reliability_fusion/laser/laser_scorer.h"

#include <cmath>
#include <stdexcept>

#include "reliability_fusion/common/parameter_error.h"

namespace reliability_fusion
{

void LaserScorerParameters::validate() const
{
  segmentation.validate();
  pairing.validate();
  model.validate();
  PersonTrackerParameters t = tracker;
  t.track_weights = model.track_weights;
  t.validate();
  scan_matcher.validate();
  if (max_beams < 1 || max_beams > 10 * kMaxScanBeams)
    throw std::invalid_argument(parameterError("max_beams", std::to_string(max_beams), "an integer in [1, 1000000]"));
  if (!(hold_time >= 0.0 && hold_time <= 10.0))
    throw std::invalid_argument(parameterError("hold_time", hold_time, "in [0, 10] s"));
}

LaserScorer::LaserScorer(const LaserScorerParameters& parameters) : parameters_(parameters)
{
  parameters_.validate();
  parameters_.tracker.track_weights = parameters_.model.track_weights;
  parameters_.tracker.score_floor = parameters_.pairing.score_floor;
  tracker_ = std::make_unique<PersonTracker>(parameters_.tracker);
  matcher_ = std::make_unique<ScanMatcher>(parameters_.scan_matcher);
}

LaserScorer::~LaserScorer() = default;

void LaserScorer::reset()
{
  tracker_->reset();
  matcher_->reset();
  last_motion_ = Eigen::Isometry2f::Identity();
}

LaserScore LaserScorer::process(const PlanarScan& scan)
{
  const std::string error = checkScan(scan, parameters_.max_beams);
  if (!error.empty())
    throw std::invalid_argument("malformed scan: " + error);
  LaserScore r;
  r.segments = segmentScan(scan, parameters_.segmentation);
  std::vector<LegCandidate> legs;
  legs.reserve(r.segments.size());
  r.features.reserve(r.segments.size());
  for (const auto& s : r.segments)
  {
    r.segmented_points += static_cast<int>(s.points.size());
    r.features.push_back(computeFeatures(s, scan.angle_increment));
    LegCandidate leg;
    leg.centroid = s.centroid();
    leg.logit = legLogit(r.features.back(), parameters_.model);
    legs.push_back(leg);
    r.leg_probability.push_back(1.0f / (1.0f + std::exp(-leg.logit)));
  }
  r.people = parameters_.pairing.method == "grid" ? pairLegs(legs, parameters_.model, parameters_.pairing)
                                                 : pairLegsNaive(legs, parameters_.model, parameters_.pairing);
  std::vector<Eigen::Vector2f> points;
  points.reserve(static_cast<std::size_t>(r.segmented_points));
  for (const auto& s : r.segments)
    points.insert(points.end(), s.points.begin(), s.points.end());
  if (parameters_.ego_motion)
  {
    r.ego_motion = matcher_->match(points, last_motion_);
    last_motion_ = r.ego_motion.current_to_previous;  // the identity when invalid
  }
  const TrackUpdate u = tracker_->update(r.people, scan.stamp, r.ego_motion.current_to_previous, &points);
  r.seen = u.detected;
  const bool held = u.has_track && parameters_.hold_time > 0.0 && u.unseen <= parameters_.hold_time + 1e-6;
  r.detected = u.detected || held;
  r.score = r.detected ? u.score : 0.0f;
  r.track_id = u.id;
  r.has_track = u.has_track;
  r.position = Eigen::Vector3f(u.position.x(), u.position.y(), 0.0f);
  r.velocity = u.velocity;
  r.tracked = u.candidate;
  r.switched = u.switched;
  r.time_jump = u.time_jump;
  r.tracks = u.tracks;
  return r;
}

}  // namespace reliability_fusion
