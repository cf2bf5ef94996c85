#include "reliability_fusion/laser/person_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "reliability_fusion/common/parameter_error.h"

namespace reliability_fusion
{

void PersonTrackerParameters::validate() const
{
  auto unit = [](const char* name, float v) {
    if (!(v >= 0.0f && v <= 1.0f))
      throw std::invalid_argument(parameterError(name, v, "in [0, 1]"));
  };
  auto fraction = [](const char* name, float v) {
    if (!(v > 0.0f && v <= 1.0f))
      throw std::invalid_argument(parameterError(name, v, "in (0, 1]"));
  };
  background.validate();
  unit("background_level", background_level);
  unit("person_score", person_score);
  unit("still_score", still_score);
  unit("track_score", track_score);
  unit("match_score", match_score);
  unit("start_score", start_score);
  unit("switch_margin", switch_margin);
  fraction("velocity_smoothing", velocity_smoothing);
  fraction("shape_smoothing", shape_smoothing);
  if (!(gate > 0.0f && gate <= 5.0f))
    throw std::invalid_argument(parameterError("gate", gate, "in (0, 5] m"));
  if (!(gate_growth >= 0.0f && gate_growth <= 10.0f))
    throw std::invalid_argument(parameterError("gate_growth", gate_growth, "in [0, 10] m/s"));
  if (!(lost_time >= 0.0f && lost_time <= 60.0f))
    throw std::invalid_argument(parameterError("lost_time", lost_time, "in [0, 60] s"));
  if (confirm_scans < 1 || confirm_scans > 100)
    throw std::invalid_argument(parameterError("confirm_scans", std::to_string(confirm_scans), "an integer in [1, 100]"));
  if (max_tracks < 1 || max_tracks > 10000)
    throw std::invalid_argument(parameterError("max_tracks", std::to_string(max_tracks), "an integer in [1, 10000]"));
  if (!(switch_ratio >= 1.0f && switch_ratio <= 1000.0f))
    throw std::invalid_argument(parameterError("switch_ratio", switch_ratio, "in [1, 1000]"));
  if (switch_scans < 1 || switch_scans > 1000)
    throw std::invalid_argument(parameterError("switch_scans", std::to_string(switch_scans), "an integer in [1, 1000]"));
  if (!(max_speed > 0.0f && max_speed <= 20.0f))
    throw std::invalid_argument(parameterError("max_speed", max_speed, "in (0, 20] m/s"));
  if (!(motion_window > 0.0f && motion_window <= 10.0f))
    throw std::invalid_argument(parameterError("motion_window", motion_window, "in (0, 10] s"));
  if (!(person_moved >= 0.0f && person_moved <= 2.0f))
    throw std::invalid_argument(parameterError("person_moved", person_moved, "in [0, 2] m"));
  if (!(motion_discount >= 0.0f && motion_discount <= 1.0f))
    throw std::invalid_argument(parameterError("motion_discount", motion_discount, "in [0, 1]"));
  if (!(motion_lag > 0.0f && motion_lag < motion_window))
    throw std::invalid_argument(parameterError("motion_lag", motion_lag, "in (0, motion_window) s"));
  if (!(fov_min_deg >= -180.0f && fov_max_deg <= 180.0f && fov_min_deg < fov_max_deg))
    throw std::invalid_argument(parameterError("fov_min_deg", fov_min_deg, "in [-180, fov_max_deg) with fov_max_deg <= 180"));
  if (!(fov_range > 0.0f && fov_range <= 1000.0f))
    throw std::invalid_argument(parameterError("fov_range", fov_range, "in (0, 1000] m"));
  if (!(score_floor > 0.0f && score_floor < 0.5f))
    throw std::invalid_argument(parameterError("score_floor", score_floor, "in (0, 0.5)"));
  if (track_weights.size() != 4 || !std::all_of(track_weights.begin(), track_weights.end(), [](float w) {
        return std::isfinite(w) && std::fabs(w) <= 1e4f;
      }))
    throw std::invalid_argument(parameterError("track_weights", std::to_string(track_weights.size()) + " numbers",
                                               "a list of 4 finite numbers in [-1e4, 1e4]"));
}

bool PersonTrackerParameters::inField(const Eigen::Vector2f& p) const
{
  const float azimuth = std::atan2(p.y(), p.x()) * 180.0f / static_cast<float>(M_PI);
  return azimuth >= fov_min_deg && azimuth <= fov_max_deg && p.norm() <= fov_range;
}

PersonTracker::PersonTracker(const PersonTrackerParameters& parameters)
  : p_(parameters), background_(parameters.background)
{
  p_.validate();
}

void PersonTracker::reset()
{
  tracks_.clear();
  background_.reset();
  person_ = challenger_ = 0;
  challenger_scans_ = 0;
  pose_ = Eigen::Isometry2f::Identity();
}

PersonTracker::Track* PersonTracker::find(std::uint32_t id)
{
  for (auto& t : tracks_)
    if (t.id == id)
      return &t;
  return nullptr;
}

Eigen::Vector2f PersonTracker::predicted(const Track& t, double stamp) const
{
  return t.position + t.velocity * static_cast<float>(stamp - t.seen);
}

void PersonTracker::correct(Track& t, const PersonCandidate& c, double stamp)
{
  const Eigen::Vector2f z = pose_ * c.position;
  const double dt = stamp - t.seen;
  t.jitter = 0.3f * (z - predicted(t, stamp)).norm() + 0.7f * t.jitter;
  if (dt > 1e-6)
  {
    const Eigen::Vector2f v = (z - t.position) / static_cast<float>(dt);
    t.velocity = p_.velocity_smoothing * v + (1.0f - p_.velocity_smoothing) * t.velocity;
    if (t.velocity.norm() > p_.max_speed)
      t.velocity *= p_.max_speed / t.velocity.norm();
  }
  t.position = z;
  t.seen = stamp;
  ++t.hits;
  ++t.streak;
  const float logit = std::log(c.score / (1.0f - c.score));
  t.shape_logit = p_.shape_smoothing * logit + (1.0f - p_.shape_smoothing) * t.shape_logit;
  remember(t, c, stamp);
}

void PersonTracker::remember(Track& t, const PersonCandidate& c, double stamp)
{
  while (!t.history.empty() && t.history.front().stamp < stamp - p_.motion_window)
    t.history.pop_front();
  // each leg now: how far from the nearest leg the track had between motion_window and
  // motion_lag ago; the candidate moved as far as its less moving leg (a furniture leg that
  // comes into view beside one seen before does not make the furniture walk)
  float moved = std::numeric_limits<float>::infinity();
  bool old = false;
  for (const Eigen::Vector2f& local : { c.foot_a, c.foot_b })
  {
    const Eigen::Vector2f foot = pose_ * local;
    for (const auto& h : t.history)
    {
      if (h.stamp > stamp - p_.motion_lag)
        break;
      old = true;
      const Eigen::Isometry2f since = h.laser.inverse() * pose_;
      const float unknown = p_.motion_discount * (std::fabs(Eigen::Rotation2Df(since.linear()).angle()) * local.norm() +
                                                   since.translation().norm());
      moved = std::min({ moved, std::max(0.0f, (foot - h.a).norm() - unknown),
                         std::max(0.0f, (foot - h.b).norm() - unknown) });
    }
  }
  t.moved = old ? std::min(2.0f, moved) : 0.0f;
  t.walked = t.walked || t.moved >= p_.person_moved;
  t.history.push_back({ stamp, pose_ * c.foot_a, pose_ * c.foot_b, pose_ });
  const float under =
      0.5f * (background_.level(t.history.back().a, stamp) + background_.level(t.history.back().b, stamp));
  t.background = t.hits <= 1 ? under : p_.shape_smoothing * under + (1.0f - p_.shape_smoothing) * t.background;
}

void PersonTracker::scoreTrack(Track& t, double stamp)
{
  if (t.history.empty() || t.history.back().stamp < stamp - p_.motion_window)
    t.moved = 0.0f;  // unseen for a while: no evidence of motion
  const auto& w = p_.track_weights;
  const float lo = std::log(p_.score_floor / (1.0f - p_.score_floor));
  const float z = std::clamp(w[0] + w[1] * t.shape_logit + w[2] * t.moved + w[3] * t.shape_logit * t.moved, lo, -lo);
  t.score = 1.0f / (1.0f + std::exp(-z));
}

// Greedy nearest-neighbour association of tracks and candidates within the gates, confirmed
// tracks first (a new track on one leg must not take a person's candidate from its track).
void PersonTracker::associate(const std::vector<PersonCandidate>& c, double stamp)
{
  std::vector<std::tuple<int, float, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < tracks_.size(); ++i)
  {
    if (tracks_[i].candidate < 0)
      tracks_[i].streak = 0;  // unseen in the last scan
    tracks_[i].candidate = -1;
    const float gate = p_.gate + p_.gate_growth * static_cast<float>(stamp - tracks_[i].seen);
    const Eigen::Vector2f prediction = predicted(tracks_[i], stamp);
    for (std::size_t j = 0; j < c.size(); ++j)
    {
      if (!c[j].selected || c[j].score < p_.match_score)
        continue;
      const float d = (pose_ * c[j].position - prediction).norm();
      if (d <= gate)
        pairs.emplace_back(tracks_[i].hits >= p_.confirm_scans ? 0 : 1, d, i, j);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> used(c.size(), 0);
  for (const auto& [tentative, d, i, j] : pairs)
  {
    if (tracks_[i].candidate >= 0 || used[j])
      continue;
    used[j] = 1;
    tracks_[i].candidate = static_cast<int>(j);
    correct(tracks_[i], c[j], stamp);
  }
  // lost tracks go, new candidates start tracks
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return stamp - t.seen > p_.lost_time; }),
                tracks_.end());
  for (std::size_t j = 0; j < c.size(); ++j)
  {
    if (used[j] || !c[j].selected || c[j].score < p_.track_score)
      continue;
    Track t;
    t.id = next_id_++;
    t.position = pose_ * c[j].position;
    t.seen = stamp;
    t.hits = t.streak = 1;
    t.candidate = static_cast<int>(j);
    t.shape_logit = std::log(c[j].score / (1.0f - c[j].score));
    remember(t, c[j], stamp);
    tracks_.push_back(std::move(t));
  }
  if (static_cast<int>(tracks_.size()) > p_.max_tracks)
  {
    std::stable_sort(tracks_.begin(), tracks_.end(), [](const Track& a, const Track& b) { return a.seen > b.seen; });
    tracks_.resize(static_cast<std::size_t>(p_.max_tracks));
  }
  for (auto& t : tracks_)
    scoreTrack(t, stamp);
}

// Likely people come first, the nearest of them; without one, the most person-like track
// (score x (1 - background)).
int PersonTracker::rank(const Track& t) const
{
  return t.likely ? 0 : 1;
}

float PersonTracker::evidence(const Track& t) const
{
  return t.score * (1.0f - t.background);
}

void PersonTracker::choosePerson(TrackUpdate& u, double stamp)
{
  auto eligible = [&](const Track& t) {
    return t.hits >= p_.confirm_scans && t.score >= p_.start_score && p_.inField(inScan(predicted(t, stamp)));
  };
  for (auto& t : tracks_)
    if (t.candidate >= 0 && t.streak >= p_.confirm_scans && t.score >= p_.person_score &&
        t.background < p_.background_level && t.walked)
      t.likely = true;
  Track* person = find(person_);
  if (person && !p_.inField(inScan(predicted(*person, stamp))))
    person = nullptr;  // it left the field
  // the best eligible track, other than the person, that would be a better person: a likely person
  // over any other; between likely people, a clearly higher score; between the others, clearly
  // more evidence; anything while the person is unseen
  auto better = [&](const Track& t) {
    if (!person || person->candidate < 0 || rank(t) < rank(*person))
      return true;
    if (rank(t) > rank(*person))
      return false;
    return rank(t) == 0 ? t.score >= person->score + p_.switch_margin
                        : evidence(t) >= std::min(evidence(*person) + p_.switch_margin,
                                                  p_.switch_ratio * evidence(*person) + 0.1f * p_.switch_margin);
  };
  Track* best = nullptr;
  for (auto& t : tracks_)
  {
    if (&t == person || !eligible(t) || !better(t))
      continue;
    if (!best || rank(t) < rank(*best))
    {
      best = &t;
      continue;
    }
    if (rank(t) > rank(*best))
      continue;
    // between likely people: one seen in this scan before one that is not, then the nearer
    const bool seen_first = (t.candidate >= 0) != (best->candidate >= 0);
    const bool nearer = inScan(predicted(t, stamp)).norm() < inScan(predicted(*best, stamp)).norm();
    if (rank(t) == 0 ? (seen_first ? t.candidate >= 0 : nearer) : evidence(t) > evidence(*best))
      best = &t;
  }
  if (!person)
  {
    challenger_scans_ = 0;
    person = best;
  }
  else if (best)
  {
    challenger_scans_ = best->id == challenger_ ? challenger_scans_ + 1 : 1;
    challenger_ = best->id;
    // the person unseen and the challenger where the person would be, within twice the gate
    // grown while unseen (a new track on the same person): it takes over at once
    const float reach = 2.0f * p_.gate + p_.gate_growth * static_cast<float>(stamp - person->seen);
    const bool taken_over =
        person->candidate < 0 && (predicted(*best, stamp) - predicted(*person, stamp)).norm() <= reach;
    // a likely person, seen, over a track that is not one: at once (likely is sticky: no flapping)
    const bool promoted = best->candidate >= 0 && rank(*best) < rank(*person);
    if (challenger_scans_ >= p_.switch_scans || taken_over || promoted)
    {
      if (taken_over)
      {
        // the same person on a new track: what the old one had shown holds
        best->walked = best->walked || person->walked;
        best->likely = best->likely || person->likely;
      }
      person = best;
      u.switched = true;
      challenger_scans_ = 0;
    }
  }
  else
  {
    challenger_scans_ = 0;
  }
  person_ = person ? person->id : 0;
  if (!person)
    return;
  u.has_track = true;
  u.id = person->id;
  u.detected = person->candidate >= 0;
  u.candidate = person->candidate;
  u.position = inScan(predicted(*person, stamp));
  u.velocity = pose_.linear().transpose() * person->velocity;
  u.score = person->walked ? person->score : std::min(person->score, p_.still_score);
  u.unseen = stamp - person->seen;
}

TrackUpdate PersonTracker::update(const std::vector<PersonCandidate>& c, double stamp,
                                  const Eigen::Isometry2f& current_to_previous,
                                  const std::vector<Eigen::Vector2f>* returns)
{
  TrackUpdate u;
  if (has_stamp_ && stamp < last_stamp_)
  {
    reset();
    u.time_jump = true;
  }
  else if (has_stamp_)
  {
    pose_ = pose_ * current_to_previous;
  }
  has_stamp_ = true;
  last_stamp_ = stamp;
  associate(c, stamp);
  choosePerson(u, stamp);
  if (u.detected)
    u.position = c[static_cast<std::size_t>(u.candidate)].position;
  if (returns)
  {
    std::vector<Eigen::Vector2f> odometry;
    odometry.reserve(returns->size());
    for (const Eigen::Vector2f& q : *returns)
      odometry.push_back(pose_ * q);
    background_.add(odometry, stamp);
  }
  for (const auto& t : tracks_)
  {
    TrackState s;
    s.id = t.id;
    s.position = inScan(predicted(t, stamp));
    s.velocity = pose_.linear().transpose() * t.velocity;
    s.hits = t.hits;
    s.candidate = t.candidate;
    s.shape_logit = t.shape_logit;
    s.moved = t.moved;
    s.jitter = t.jitter;
    s.background = t.background;
    s.score = t.score;
    u.tracks.push_back(s);
  }
  return u;
}

}  // namespace reliability_fusion
