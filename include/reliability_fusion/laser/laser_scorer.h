// The 2-D laser modality (issue 12): segment the scan by jump distance, features per segment,
// legs paired into people with a calibrated person score, and a single-person tracker, for a
// legacy AMR's safety laser. ROS-free (std + Eigen).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "reliability_fusion/laser/leg_pairing.h"
#include "reliability_fusion/laser/person_tracker.h"
#include "reliability_fusion/laser/planar_scan.h"
#include "reliability_fusion/laser/scan_matcher.h"
#include "reliability_fusion/laser/scan_segmentation.h"
#include "reliability_fusion/laser/segment_features.h"

namespace reliability_fusion
{

struct LaserScorerParameters
{
  SegmentationParameters segmentation;
  PairingParameters pairing;
  PersonTrackerParameters tracker;     ///< its track_weights are replaced by the model's
  ScanMatcherParameters scan_matcher;
  /// true: the laser's own motion from scan matching (a laser on a moving robot); false: the
  /// laser stands still (tracks stay in the scan's frame).
  bool ego_motion = true;
  LegModel model = defaultLegModel();
  std::size_t max_beams = kMaxScanBeams;  ///< larger scans are rejected as malformed
  /// s: the person's track unseen for up to this long (a leg hidden behind the other, a scan
  /// that missed the legs) is still reported, with its score, at its prediction; longer: not
  /// detected. 0: only a person seen in the scan is reported. Beyond the tracker's lost_time the
  /// track is gone: a longer hold_time changes nothing.
  double hold_time = 0.25;

  /// Throws std::invalid_argument naming the first bad parameter and its range.
  void validate() const;
};

struct LaserScore
{
  bool detected = false;        ///< the tracked person is reported: seen, or unseen for at most hold_time
  bool seen = false;            ///< the tracked person was seen in this scan
  float score = 0.0f;           ///< its calibrated person score (never exactly 0 or 1)
  std::uint32_t track_id = 0;
  bool has_track = false;       ///< a confirmed track (seen, or coasting on its prediction)
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  ///< the person (or the prediction), scan frame, z = 0
  Eigen::Vector2f velocity = Eigen::Vector2f::Zero();  ///< m/s, scan frame
  int tracked = -1;             ///< index into people when seen (-1 while held unseen)
  bool switched = false;        ///< the track moved to a better person in this scan
  bool time_jump = false;       ///< the stamp went backwards: the tracker was reset
  ScanMotion ego_motion;        ///< the laser's motion since the last scan (invalid: taken as none)
  int segmented_points = 0;     ///< returns in segments
  std::vector<Segment> segments;
  std::vector<SegmentFeatures> features;  ///< one per segment
  std::vector<float> leg_probability;     ///< one per segment
  std::vector<PersonCandidate> people;    ///< every candidate, best first; `selected`: the scan's people
  std::vector<TrackState> tracks;         ///< every track (the person is the one with track_id)
};

class LaserScorer
{
public:
  explicit LaserScorer(const LaserScorerParameters& parameters);
  ~LaserScorer();

  /// Scores one scan. Throws std::invalid_argument with checkScan's message when it is malformed
  /// (the tracker is then left as it was).
  LaserScore process(const PlanarScan& scan);
  void reset();
  const LaserScorerParameters& parameters() const { return parameters_; }

private:
  LaserScorerParameters parameters_;
  std::unique_ptr<PersonTracker> tracker_;
  std::unique_ptr<ScanMatcher> matcher_;
  Eigen::Isometry2f last_motion_ = Eigen::Isometry2f::Identity();
};

}  // namespace reliability_fusion
