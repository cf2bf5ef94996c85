// The laser modality's tracker. Every person candidate is tracked (gate around a
// constant-velocity prediction, greedy nearest-neighbour association) in an odometry frame that
// the scan matcher's estimate of the laser's own motion keeps fixed, so that furniture stays
// still while the robot drives and a walking person moves. A track's person score combines its
// smoothed candidate score with the distance it moved (the leg model's track weights); a
// background map of the same frame says how long the cells under its legs have held returns.
// The person reported is the nearest likely person in the field of view (score >= person_score,
// off the background, seen to move; one seen in the scan before one that is not), else the most
// person-like confirmed track (reported at no more than still_score while it has not been seen to
// move); it is kept while it lives and stays in the field, and given up for a clearly
// better track seen for switch_scans scans (at once for a new track where the unseen person would
// be, and for a likely person seen when the person is not one). Positions in and out are in the
// scan's frame. ROS-free.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reliability_fusion/laser/background_map.h"
#include "reliability_fusion/laser/leg_pairing.h"

namespace reliability_fusion
{

struct PersonTrackerParameters
{
  // every candidate's track
  float track_score = 0.2f;     ///< least candidate score that starts a track ...
  float match_score = 0.1f;     ///< ... and that continues one (0.1: a weak candidate does not carry a track along furniture)
  float gate = 0.3f;            ///< m around the prediction ...
  float gate_growth = 0.5f;     ///< ... plus this many m per second since the track was last seen
  float lost_time = 1.0f;       ///< s unseen before a track is dropped
  int confirm_scans = 3;        ///< times seen before a track may be the person
  int max_tracks = 60;          ///< the least recently seen tracks go first
  float max_speed = 2.5f;       ///< m/s: the velocity estimate is capped
  float velocity_smoothing = 0.3f;  ///< weight of the newest velocity measurement, (0, 1]
  float shape_smoothing = 0.3f;     ///< weight of the newest candidate logit in the track's, (0, 1]
  /// The motion evidence: how far each leg of the track's candidate is from every leg it had at
  /// least motion_lag and at most motion_window seconds ago (the nearer leg counts). Furniture
  /// whose legs pair up differently as the robot passes does not move; walking legs do.
  float motion_window = 1.0f;
  float motion_lag = 0.5f;
  /// What the laser's own motion since then leaves unknown, taken off the motion evidence: this
  /// share of the turn (radians) times the leg's range plus this share of the laser's travel (the
  /// scan matching's error grows with both; a laser standing still loses nothing).
  float motion_discount = 0.3f;
  /// The background: how long the cells under a track's legs have held returns (BackgroundMap),
  /// smoothed like the shape. The person is sought first among the tracks off the background
  /// (below background_level): a walker among furniture, not the table leg nearer to the laser.
  BackgroundParameters background;
  float background_level = 0.5f;
  /// A likely person: a track seen in confirm_scans scans in a row, scoring at least this with its
  /// legs off the background; once one, one while the track lives (a walker who stops is still
  /// the person).
  float person_score = 0.3f;
  /// ... and seen to move at least this far once (the motion evidence, m): a walker, not a still
  /// thing that a driving or turning robot has only just brought into view (its cells are new to
  /// the background). 0: no motion asked for (nor any limit to the score, still_score).
  float person_moved = 0.1f;
  /// The most a person never seen to move person_moved is reported at: the laser cannot tell a
  /// person standing still from furniture whose arcs look like legs, and most such still things
  /// are furniture. Below even odds and above the fusion's slow_threshold (0.3): maybe a person,
  /// never more likely than not. 1: no limit.
  float still_score = 0.45f;
  // the person
  /// Least track score of the person reported at all. 0: any confirmed track, however low its
  /// score (a standing person and a table leg look alike: the score tells them apart as far as
  /// the laser can, the ranking and the switching prefer a clearly better track).
  float start_score = 0.0f;
  int switch_scans = 3;         ///< scans a better track must be seen before the person moves to it
  /// Better: a score (between likely people) or an evidence, score x (1 - background) (between
  /// the others), this much higher; any track while the person is unseen. A likely person seen
  /// takes over at once from a track that is not one.
  float switch_margin = 0.2f;
  /// Between tracks that are not likely people, also better: switch_ratio times the person's
  /// evidence plus a tenth of switch_margin, when that is less (a clear lead among tracks that
  /// all look like furniture, where 0.2 more evidence than 0.01 is not to be had).
  float switch_ratio = 2.0f;
  /// The field the person must be in: azimuth (x forward, degrees) and range (m).
  float fov_min_deg = -90.0f, fov_max_deg = 90.0f, fov_range = 10.0f;
  float score_floor = 0.01f;    ///< track scores stay in [score_floor, 1 - score_floor]
  std::vector<float> track_weights = { 0.0f, 1.0f, 0.0f, 0.0f };  ///< LegModel::track_weights

  void validate() const;
  bool inField(const Eigen::Vector2f& p) const;
};

/// One track as the scorer reports it (scan frame).
struct TrackState
{
  std::uint32_t id = 0;
  Eigen::Vector2f position = Eigen::Vector2f::Zero();  ///< seen, or predicted
  Eigen::Vector2f velocity = Eigen::Vector2f::Zero();  ///< m/s over the ground (the laser's motion removed)
  int hits = 0;
  int candidate = -1;           ///< the candidate it was matched to in this scan, else -1
  float shape_logit = 0.0f;     ///< smoothed candidate logit
  float moved = 0.0f;           ///< m: the motion evidence (motion_window, motion_lag)
  float jitter = 0.0f;          ///< m: smoothed distance between the prediction and the candidate
  float background = 0.0f;      ///< smoothed background level under its legs, [0, 1)
  float score = 0.0f;           ///< person score
};

struct TrackUpdate
{
  bool detected = false;        ///< the person was seen in this scan
  int candidate = -1;           ///< the candidate that is the person
  std::uint32_t id = 0;         ///< 0: no person
  bool has_track = false;       ///< a person (seen, or coasting)
  Eigen::Vector2f position = Eigen::Vector2f::Zero();  ///< the person seen, else the prediction
  Eigen::Vector2f velocity = Eigen::Vector2f::Zero();
  float score = 0.0f;           ///< the person's track score (at most still_score until seen to move)
  double unseen = 0.0;          ///< s since the person was last seen (0: seen in this scan)
  bool switched = false;        ///< the person moved to a better track in this scan
  bool time_jump = false;       ///< the stamp went backwards: the tracker was reset first
  std::vector<TrackState> tracks;
};

class PersonTracker
{
public:
  explicit PersonTracker(const PersonTrackerParameters& parameters);

  /// One scan's candidates (only the `selected` ones are tracked) at `stamp` seconds;
  /// `current_to_previous`: the laser's motion since the previous scan (ScanMatcher); `returns`:
  /// the scan's points (scan frame), for the background (none: no background is learnt).
  TrackUpdate update(const std::vector<PersonCandidate>& candidates, double stamp,
                     const Eigen::Isometry2f& current_to_previous = Eigen::Isometry2f::Identity(),
                     const std::vector<Eigen::Vector2f>* returns = nullptr);
  void reset();
  const PersonTrackerParameters& parameters() const { return p_; }

private:
  struct Track
  {
    std::uint32_t id = 0;
    Eigen::Vector2f position = Eigen::Vector2f::Zero(), velocity = Eigen::Vector2f::Zero();  // odometry frame
    double seen = 0.0;
    int hits = 0, streak = 0, candidate = -1;  // streak: scans seen in a row, up to this one
    float shape_logit = 0.0f, moved = 0.0f, score = 0.0f, jitter = 0.0f, background = 0.0f;
    bool likely = false;  // it has been a likely person: it stays one while it lives
    bool walked = false;  // it was seen to move person_moved once
    struct Seen
    {
      double stamp;
      Eigen::Vector2f a, b;  // its legs, odometry frame
      Eigen::Isometry2f laser;  // the laser's pose then
    };
    std::deque<Seen> history;
  };

  void associate(const std::vector<PersonCandidate>& c, double stamp);
  void correct(Track& t, const PersonCandidate& c, double stamp);
  void remember(Track& t, const PersonCandidate& c, double stamp);
  void scoreTrack(Track& t, double stamp);
  void choosePerson(TrackUpdate& u, double stamp);
  int rank(const Track& t) const;
  float evidence(const Track& t) const;
  Eigen::Vector2f inScan(const Eigen::Vector2f& world) const { return pose_.inverse() * world; }
  Eigen::Vector2f predicted(const Track& t, double stamp) const;
  Track* find(std::uint32_t id);

  PersonTrackerParameters p_;
  std::vector<Track> tracks_;
  BackgroundMap background_;
  std::uint32_t next_id_ = 1, person_ = 0, challenger_ = 0;
  int challenger_scans_ = 0;
  Eigen::Isometry2f pose_ = Eigen::Isometry2f::Identity();  // the laser in the odometry frame
  double last_stamp_ = 0.0;
  bool has_stamp_ = false;
};

}  // namespace reliability_fusion
