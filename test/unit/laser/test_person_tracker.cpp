// The tracker on candidates the test places: confirmation, constant velocity through an
// occlusion, the gate, giving up a wrong track for a better one, the field of view, the laser's
// own motion, the background (furniture behind a walker), stamps that go backwards.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "reliability_fusion/laser/person_tracker.h"
#include "reliability_fusion/laser/segment_features.h"

using namespace reliability_fusion;

namespace
{
PersonCandidate person(float x, float y, float score)
{
  PersonCandidate c;
  c.position = c.foot_a = c.foot_b = Eigen::Vector2f(x, y);  // both legs in one segment
  c.score = score;
  c.selected = true;
  return c;
}

PersonTrackerParameters calibrated()
{
  PersonTrackerParameters p;
  p.track_weights = defaultLegModel().track_weights;
  return p;
}

constexpr double kDt = 0.1;  // a 10 Hz laser
}  // namespace

TEST(PersonTracker, AWalkingPersonIsConfirmedAndKeepsItsId)
{
  PersonTracker t(calibrated());
  std::uint32_t id = 0;
  for (int k = 0; k < 20; ++k)
  {
    const TrackUpdate u = t.update({ person(4.0f - 0.1f * k, 0.5f, 0.9f) }, k * kDt);  // 1 m/s towards the laser
    if (k < 2)
    {
      EXPECT_FALSE(u.has_track) << "confirmed after confirm_scans (3) scans";
      continue;
    }
    ASSERT_TRUE(u.detected) << k;
    EXPECT_EQ(u.candidate, 0);
    if (k == 2)
      id = u.id;
    EXPECT_EQ(u.id, id);
    EXPECT_NEAR(u.position.x(), 4.0f - 0.1f * k, 1e-5f);
    if (k >= 10)
    {
      EXPECT_NEAR(u.velocity.x(), -1.0f, 0.05f);
      EXPECT_NEAR(u.velocity.y(), 0.0f, 0.05f);
      ASSERT_EQ(u.tracks.size(), 1u);
      EXPECT_NEAR(u.tracks[0].moved, 0.5f, 0.01f) << "from where it was motion_lag (0.5 s) ago";
      EXPECT_GT(u.score, 0.8f) << "leg-like and walking";
      EXPECT_LE(u.score, 0.99f) << "never certain";
    }
  }
}

TEST(PersonTracker, ItCoastsThroughAnOcclusionOnItsVelocity)
{
  PersonTracker t(calibrated());
  std::uint32_t id = 0;
  for (int k = 0; k < 10; ++k)
    id = t.update({ person(1.0f, -2.0f + 0.12f * k, 0.9f) }, k * kDt).id;  // 1.2 m/s across
  for (int k = 10; k < 14; ++k)
  {
    const TrackUpdate u = t.update({}, k * kDt);  // hidden behind a pillar for 0.4 s
    EXPECT_FALSE(u.detected);
    ASSERT_TRUE(u.has_track);
    EXPECT_EQ(u.id, id);
    EXPECT_NEAR(u.position.y(), -2.0f + 0.12f * k, 0.08f) << "the prediction";
  }
  const TrackUpdate back = t.update({ person(1.0f, -2.0f + 0.12f * 14, 0.9f) }, 14 * kDt);
  EXPECT_TRUE(back.detected);
  EXPECT_EQ(back.id, id) << "the same person";
  // gone for longer than lost_time (1 s): dropped
  for (int k = 15; k < 27; ++k)
    t.update({}, k * kDt);
  EXPECT_FALSE(t.update({}, 27 * kDt).has_track);
}

TEST(PersonTracker, TheGateKeepsAJumpFromBeingThePerson)
{
  PersonTracker t(calibrated());
  std::uint32_t id = 0;
  for (int k = 0; k < 5; ++k)
    id = t.update({ person(2.0f, 0.0f, 0.9f) }, k * kDt).id;
  const TrackUpdate u = t.update({ person(2.0f, 1.0f, 0.9f) }, 5 * kDt);  // 1 m aside in 0.1 s
  EXPECT_EQ(u.id, id);
  EXPECT_FALSE(u.detected) << "not the person's candidate";
  EXPECT_EQ(u.tracks.size(), 2u) << "a new track";
}

TEST(PersonTracker, ItGivesUpAWrongTrackForABetterOne)
{
  PersonTracker t(calibrated());
  // a table leg 1 m away is the nearest candidate, then someone walks in 3 m away
  std::uint32_t table = 0;
  int switched_at = -1;
  for (int k = 0; k < 30; ++k)
  {
    std::vector<PersonCandidate> c = { person(1.0f, 0.0f, 0.8f) };
    if (k >= 5)
      c.push_back(person(3.0f, -1.5f + 0.12f * (k - 5), 0.9f));
    const TrackUpdate u = t.update(c, k * kDt);
    if (k == 4)
    {
      ASSERT_TRUE(u.detected);
      table = u.id;
      EXPECT_LT(u.score, 0.2f) << "still: unlikely a person";
    }
    if (u.switched)
    {
      EXPECT_EQ(switched_at, -1) << "once";
      switched_at = k;
      EXPECT_NE(u.id, table);
      EXPECT_EQ(u.candidate, 1);
    }
  }
  // confirmed at k = 7; it takes over once it has led for switch_scans (3) scans, or at once when
  // it is a likely person (the next test)
  EXPECT_GE(switched_at, 8);
  EXPECT_LE(switched_at, 16);
}

TEST(PersonTracker, ALikelyPersonTakesOverAtOnceFromATrackThatIsNot)
{
  // the table leg of the test above is the person (still: not a likely person); the walker takes
  // over in the scan its track first is a likely person (seen in confirm_scans scans in a row,
  // scoring >= person_score), however many scans switch_scans asks a challenger to lead. Seen in
  // scans 5 and 6, missed in 7 and 8 (a hop between two pieces of furniture looks like this), its
  // track must first be seen three times in a row again
  for (const bool missed : { false, true })
  {
    PersonTrackerParameters p = calibrated();
    p.switch_scans = 50;
    PersonTracker t(p);
    int likely_at = -1;
    int switched_at = -1;
    int in_a_row = 0;
    for (int k = 0; k < 30; ++k)
    {
      std::vector<PersonCandidate> c = { person(1.0f, 0.0f, 0.8f) };
      const bool walker = k >= 5 && !(missed && (k == 7 || k == 8));
      if (walker)
        c.push_back(person(3.0f, -1.5f + 0.12f * static_cast<float>(k - 5), 0.9f));
      in_a_row = walker ? in_a_row + 1 : 0;
      const TrackUpdate u = t.update(c, k * kDt);
      for (const auto& s : u.tracks)
      {
        if (likely_at < 0 && s.candidate == 1 && in_a_row >= p.confirm_scans && s.score >= p.person_score)
          likely_at = k;
      }
      if (u.switched)
      {
        EXPECT_EQ(switched_at, -1) << "once";
        switched_at = k;
        EXPECT_EQ(u.candidate, 1);
      }
    }
    ASSERT_GE(likely_at, missed ? 11 : 7) << "three scans in a row at the earliest";
    EXPECT_LE(likely_at, 16);
    EXPECT_EQ(switched_at, likely_at) << (missed ? "missed in two scans" : "seen in every scan");
  }
}

TEST(PersonTracker, AmongTracksThatAreNoLikelyPersonTwiceTheEvidenceLeads)
{
  // two still objects, neither a likely person: A 1 m away (candidate 0.5: track score 0.02) is
  // the person from the start; B 2 m away (candidate 0.9: 0.16) from scan 10. B's evidence is
  // not switch_margin (0.2) more than A's, but it is more than switch_ratio (2) times A's plus
  // 0.02: B becomes the person once it has led for switch_scans scans; with switch_ratio 10, A stays
  for (const float ratio : { 2.0f, 10.0f })
  {
    PersonTrackerParameters p = calibrated();
    p.switch_ratio = ratio;
    PersonTracker t(p);
    TrackUpdate u;
    std::uint32_t a = 0;
    int switched_at = -1;
    float score_a = 0.0f, score_b = 0.0f;
    for (int k = 0; k < 30; ++k)
    {
      std::vector<PersonCandidate> c = { person(1.0f, 0.0f, 0.5f) };
      if (k >= 10)
        c.push_back(person(2.0f, 0.5f, 0.9f));
      u = t.update(c, k * kDt);
      if (k == 5)
        a = u.id;
      if (u.switched)
        switched_at = k;
      for (const auto& s : u.tracks)
        (s.candidate == 0 ? score_a : score_b) = s.score;
    }
    EXPECT_NEAR(score_a, 0.02f, 0.01f) << "A: still, candidate 0.5";
    EXPECT_NEAR(score_b, 0.16f, 0.03f) << "B: still, candidate 0.9 (below person_score: no likely person)";
    ASSERT_TRUE(u.detected);
    if (ratio == 2.0f)
    {
      EXPECT_NE(u.id, a);
      EXPECT_NEAR(u.position.x(), 2.0f, 1e-4f);
      EXPECT_EQ(switched_at, 14) << "confirmed at 12, then 3 scans ahead";
    }
    else
    {
      EXPECT_EQ(u.id, a);
      EXPECT_EQ(switched_at, -1);
    }
  }
}

TEST(PersonTracker, APersonSeenIsPreferredToANearerOneUnseen)
{
  // three walkers 1.5, 2.5 and 4 m ahead (the farthest from scan 5), all likely people by scan
  // 15; the nearest is the person. From
  // scan 20 the two nearer ones are hidden (0.5 s, within lost_time): the person moves to the
  // walker who is seen, not to the nearer one coasting on its prediction
  PersonTracker t(calibrated());
  std::uint32_t far = 0;
  int switched_at = -1;
  TrackUpdate u;
  for (int k = 0; k < 25; ++k)
  {
    const float y = -1.0f + 0.1f * static_cast<float>(k);
    std::vector<PersonCandidate> c;
    if (k < 20)
    {
      c.push_back(person(1.5f, y, 0.9f));
      c.push_back(person(2.5f, y + 0.5f, 0.9f));
    }
    if (k >= 5)
      c.push_back(person(4.0f, -y, 0.9f));
    u = t.update(c, k * kDt);
    if (k == 15)
    {
      ASSERT_TRUE(u.detected);
      EXPECT_NEAR(u.position.x(), 1.5f, 1e-3f) << "the nearest";
      for (const auto& s : u.tracks)
      {
        if (std::abs(s.position.x() - 4.0f) < 0.1f)
          far = s.id;
      }
    }
    if (k >= 20 && u.switched && switched_at < 0)
      switched_at = k;
  }
  ASSERT_NE(far, 0u);
  EXPECT_EQ(u.id, far);
  EXPECT_TRUE(u.detected);
  EXPECT_EQ(switched_at, 22) << "the person unseen, the challenger ahead for switch_scans (3) scans";
}

TEST(PersonTracker, AWalkerFartherAwayIsPreferredToFurnitureOnTheBackground)
{
  // a leg-like post 1.2 m away scoring 0.7 (the score is the candidate's here), and from 2 s on a
  // person scoring 0.8 walking across 3 m away: with the scans' returns the post's cells are
  // background and the walker is the person; without them (and with no motion asked of a likely
  // person, person_moved 0: the next test), the nearer post stays the person
  for (const bool with_returns : { true, false })
  {
    PersonTrackerParameters p;
    p.person_moved = 0.0f;
    PersonTracker t(p);
    std::uint32_t post = 0;
    TrackUpdate u;
    for (int k = 0; k < 60; ++k)
    {
      std::vector<PersonCandidate> c = { person(1.2f, 0.3f, 0.7f) };
      std::vector<Eigen::Vector2f> returns = { Eigen::Vector2f(1.2f, 0.3f) };
      if (k >= 20)
      {
        const float y = -1.5f + 0.1f * static_cast<float>(k - 20);  // 1 m/s
        c.push_back(person(3.0f, y, 0.8f));
        returns.emplace_back(3.0f, y);
      }
      u = t.update(c, k * kDt, Eigen::Isometry2f::Identity(), with_returns ? &returns : nullptr);
      if (k == 10)
      {
        ASSERT_TRUE(u.detected);
        post = u.id;
        ASSERT_EQ(u.tracks.size(), 1u);
        if (with_returns)
          EXPECT_GT(u.tracks[0].background, 0.9f) << "held since the laser started";
        else
          EXPECT_EQ(u.tracks[0].background, 0.0f);
      }
    }
    ASSERT_TRUE(u.detected);
    if (with_returns)
    {
      EXPECT_NE(u.id, post);
      EXPECT_NEAR(u.position.x(), 3.0f, 1e-4f) << "the walker";
      for (const auto& s : u.tracks)
      {
        if (s.id == u.id)
        {
          EXPECT_LT(s.background, 0.1f);
        }
      }
    }
    else
    {
      EXPECT_EQ(u.id, post) << "0.8 is not switch_margin (0.2) above 0.7";
    }
  }
}

TEST(PersonTracker, AStillThingIsNoLikelyPersonAndIsReportedAtMostAtStillScore)
{
  // A leg-like thing (score 0.9; the score is the candidate's here) that the laser only brings
  // into view at 5 s (as a turning robot does: its cells are new to the background), still; from
  // 7 s a person scoring 0.8 walks across 3 m away. The thing never moves person_moved (0.1 m):
  // no likely person, and reported at still_score (0.45), not its score. The walker is seen to
  // move: a likely person, who takes over at once though farther away and is reported at its
  // score. With person_moved 0 (no motion asked for), the thing is a likely person, reported at
  // its score, and as the nearer it stays the person; with still_score 1 it is reported at its
  // score, and still given up for the walker
  for (const float moved : { 0.1f, 0.0f })
    for (const float still : { 0.45f, 1.0f })
    {
      PersonTrackerParameters p;
      p.person_moved = moved;
      p.still_score = still;
      p.switch_scans = 50;  // a likely person's takeover alone
      PersonTracker t(p);
      TrackUpdate u;
      std::uint32_t thing = 0;
      int switched_at = -1;
      for (int k = 0; k < 90; ++k)
      {
        std::vector<PersonCandidate> c;
        std::vector<Eigen::Vector2f> returns = { Eigen::Vector2f(8.0f, -2.0f) };  // a wall
        if (k >= 50)
        {
          c.push_back(person(1.0f, 0.5f, 0.9f));
          returns.emplace_back(1.0f, 0.5f);
        }
        if (k >= 70)
        {
          const float y = -1.5f + 0.1f * static_cast<float>(k - 70);  // 1 m/s
          c.push_back(person(3.0f, y, 0.8f));
          returns.emplace_back(3.0f, y);
        }
        u = t.update(c, k * kDt, Eigen::Isometry2f::Identity(), &returns);
        if (u.switched && switched_at < 0)
          switched_at = k;
        if (k == 65)
        {
          ASSERT_TRUE(u.detected);
          thing = u.id;
          ASSERT_EQ(u.tracks.size(), 1u);
          const TrackState& s = u.tracks[0];
          EXPECT_NEAR(s.score, 0.9f, 1e-4f);
          EXPECT_GT(s.background, 0.2f) << "held for 1.5 s";
          EXPECT_LT(s.background, 0.5f) << "off the background: not what keeps it from being a likely person";
          if (moved > 0.0f && still < 1.0f)
            EXPECT_NEAR(u.score, 0.45f, 1e-6f) << "still_score";
          else
            EXPECT_NEAR(u.score, 0.9f, 1e-4f) << "its score";
        }
      }
      ASSERT_TRUE(u.detected);
      if (moved > 0.0f)
      {
        EXPECT_NE(u.id, thing);
        EXPECT_NEAR(u.position.x(), 3.0f, 1e-4f) << "the walker";
        EXPECT_EQ(switched_at, 75) << "seen to move from 75 (motion_lag 0.5 s): a likely person at once";
        EXPECT_NEAR(u.score, 0.8f, 1e-4f) << "a likely person is reported at its score";
      }
      else
      {
        EXPECT_EQ(u.id, thing) << "both likely people: the nearer";
        EXPECT_EQ(switched_at, -1);
      }
    }
}

TEST(PersonTracker, AWalkerWhoStopsStaysThePerson)
{
  // A walks 2 m across 2 m ahead, then stands still for 10 s (sinking into the background); B
  // walks to and fro 4 m ahead from 3 s on. A has been a likely person: it stays one, and the
  // nearer of the two
  PersonTracker t{ PersonTrackerParameters() };
  TrackUpdate u;
  std::uint32_t a = 0;
  for (int k = 0; k < 120; ++k)
  {
    const float ay = k < 20 ? -1.0f + 0.1f * static_cast<float>(k) : 1.0f;
    std::vector<PersonCandidate> c = { person(2.0f, ay, 0.8f) };
    std::vector<Eigen::Vector2f> returns = { Eigen::Vector2f(9.0f, 0.0f), Eigen::Vector2f(2.0f, ay) };
    if (k >= 30)
    {
      const float by = 1.5f * std::sin(0.05f * static_cast<float>(k));
      c.push_back(person(4.0f, by, 0.8f));
      returns.emplace_back(4.0f, by);
    }
    u = t.update(c, k * kDt, Eigen::Isometry2f::Identity(), &returns);
    if (k == 15)
      a = u.id;
  }
  ASSERT_TRUE(u.detected);
  EXPECT_EQ(u.id, a);
  EXPECT_NEAR(u.position.y(), 1.0f, 1e-4f);
  for (const auto& s : u.tracks)
  {
    if (s.id == a)
    {
      EXPECT_GT(s.background, 0.5f) << "it is on the background by now: being a likely person is what holds";
      EXPECT_NEAR(u.score, s.score, 1e-4f) << "seen to move once: its score, not still_score (0.45)";
      EXPECT_NEAR(u.score, 0.8f, 1e-4f);
    }
  }
}

TEST(PersonTracker, ANewTrackThatTakesOverThePersonKeepsWhatTheOldOneShowed)
{
  // A walks across 2 m ahead for 2 s, is hidden for 0.2 s and reappears 0.6 m to the side, out of
  // its track's gate, where it stands still: a new track, which takes over the unseen person once
  // confirmed. It is the same person, seen walking: reported at its score (0.8), not at
  // still_score (0.45) as a track never seen to move would be
  PersonTracker t{ PersonTrackerParameters() };
  TrackUpdate u;
  std::uint32_t walker = 0;
  int switched_at = -1;
  for (int k = 0; k < 40; ++k)
  {
    std::vector<PersonCandidate> c;
    if (k < 20)
      c.push_back(person(2.0f, -1.0f + 0.1f * static_cast<float>(k), 0.8f));  // 1 m/s
    else if (k >= 22)
      c.push_back(person(2.6f, 1.2f, 0.8f));
    u = t.update(c, k * kDt);
    if (k == 19)
      walker = u.id;
    if (u.switched && switched_at < 0)
      switched_at = k;
  }
  EXPECT_EQ(switched_at, 24) << "confirmed in its third scan";
  ASSERT_TRUE(u.detected);
  EXPECT_NE(u.id, walker);
  EXPECT_NEAR(u.position.x(), 2.6f, 1e-4f);
  EXPECT_NEAR(u.score, 0.8f, 1e-4f);
}

TEST(PersonTracker, OnlyPeopleInTheFieldOfViewAreReported)
{
  PersonTrackerParameters p = calibrated();
  p.fov_min_deg = -30.0f;
  p.fov_max_deg = 30.0f;
  p.fov_range = 5.0f;
  PersonTracker t(p);
  for (int k = 0; k < 5; ++k)
  {
    const TrackUpdate u = t.update({ person(0.0f, 2.0f, 0.9f), person(6.0f, 0.0f, 0.9f) }, k * kDt);
    EXPECT_FALSE(u.has_track) << "one at 90 degrees, one beyond 5 m";
    EXPECT_EQ(u.tracks.size(), 2u) << "both tracked all the same";
  }
  // someone walks out of the field: dropped as the person at once
  PersonTracker w(p);
  bool left = false;
  for (int k = 0; k < 20; ++k)
  {
    const float y = 0.15f * k;  // at x = 2: leaves the field at y = 1.15
    const TrackUpdate u = w.update({ person(2.0f, y, 0.9f) }, k * kDt);
    if (k >= 3 && y < 1.1f)
    {
      EXPECT_TRUE(u.detected) << k;
    }
    if (y > 1.2f)
    {
      EXPECT_FALSE(u.has_track) << k;
      left = true;
    }
  }
  EXPECT_TRUE(left);
}

TEST(PersonTracker, FurnitureSeenFromADrivingRobotStandsStill)
{
  // The robot drives at 0.8 m/s towards a chair 4 m ahead: in the laser's frame the chair comes
  // 0.08 m nearer every scan. With the laser's motion the track stays put and scores low;
  // without it the chair seems to walk.
  const Eigen::Isometry2f step(Eigen::Translation2f(0.08f, 0.0f));  // current -> previous
  PersonTracker with(calibrated()), without(calibrated());
  TrackUpdate a, b;
  for (int k = 0; k < 20; ++k)
  {
    const std::vector<PersonCandidate> c = { person(4.0f - 0.08f * k, 0.2f, 0.9f) };
    a = with.update(c, k * kDt, step);
    b = without.update(c, k * kDt);
  }
  ASSERT_TRUE(a.detected && b.detected);
  EXPECT_LT(a.tracks[0].moved, 0.02f);
  EXPECT_NEAR(b.tracks[0].moved, 0.4f, 0.1f);
  EXPECT_LT(a.score, 0.3f);
  EXPECT_GT(b.score, 0.6f);
  EXPECT_NEAR(a.position.x(), 4.0f - 0.08f * 19, 1e-4f) << "positions stay in the scan's frame";
  EXPECT_NEAR(a.velocity.norm(), 0.0f, 0.05f);
}

TEST(PersonTracker, TheLasersOwnMotionIsDiscountedFromTheMotionEvidence)
{
  // The robot drives at 1 m/s and turns 20 degrees/s; the scan matching gets the turn right and
  // the travel 5% short. A chair 3 m ahead then seems to creep 0.025-0.05 m in 0.5-1 s, which
  // motion_discount (0.3 of the travel and of the turn times the range) takes off; a walker
  // crossing 2 m ahead as fast as the robot keeps 0.2 of its 0.5 m in 0.5 s (the discount is
  // 0.3 x (0.5 m + 0.17 rad x 2.5 m)).
  const float turn = 20.0f * static_cast<float>(M_PI) / 180.0f * static_cast<float>(kDt);
  const Eigen::Isometry2f step = Eigen::Translation2f(0.1f, 0.0f) * Eigen::Rotation2Df(turn);
  const Eigen::Isometry2f estimate = Eigen::Translation2f(0.095f, 0.0f) * Eigen::Rotation2Df(turn);
  auto run = [&](float discount) {
    PersonTrackerParameters p = calibrated();
    p.motion_discount = discount;
    PersonTracker t(p);
    Eigen::Isometry2f laser = Eigen::Isometry2f::Identity();
    TrackUpdate u;
    for (int k = 0; k < 15; ++k)
    {
      const Eigen::Vector2f chair = laser.inverse() * Eigen::Vector2f(3.0f, 0.5f);
      const Eigen::Vector2f walker = laser.inverse() * Eigen::Vector2f(2.0f + 0.1f * static_cast<float>(k), -1.5f);
      u = t.update({ person(chair.x(), chair.y(), 0.9f), person(walker.x(), walker.y(), 0.9f) }, k * kDt,
                   k > 0 ? estimate : Eigen::Isometry2f::Identity());
      laser = laser * step;
    }
    return u;
  };
  const TrackUpdate with = run(0.3f), without = run(0.0f);
  ASSERT_EQ(with.tracks.size(), 2u);
  ASSERT_EQ(without.tracks.size(), 2u);
  // the tracks in the order they started: the chair, then the walker
  EXPECT_GT(without.tracks[0].moved, 0.02f) << "the chair seems to creep";
  EXPECT_EQ(with.tracks[0].moved, 0.0f);
  EXPECT_NEAR(with.tracks[1].moved, 0.2f, 0.05f) << "the walker still walks";
  EXPECT_LT(with.tracks[0].score, without.tracks[0].score);
}

TEST(PersonTracker, StampsGoingBackwardsResetIt)
{
  PersonTracker t(calibrated());
  for (int k = 0; k < 5; ++k)
    t.update({ person(2.0f, 0.0f, 0.9f) }, 100.0 + k * kDt);
  const TrackUpdate u = t.update({ person(2.0f, 0.0f, 0.9f) }, 50.0);
  EXPECT_TRUE(u.time_jump);
  EXPECT_FALSE(u.has_track) << "a fresh start";
  EXPECT_EQ(u.tracks.size(), 1u);
}

TEST(PersonTracker, BadParametersAreNamed)
{
  PersonTrackerParameters p;
  p.gate = 0.0f;
  EXPECT_THROW(PersonTracker{ p }, std::invalid_argument);
  p = PersonTrackerParameters();
  p.fov_min_deg = 10.0f;
  p.fov_max_deg = 0.0f;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = PersonTrackerParameters();
  p.track_weights.pop_back();
  try
  {
    p.validate();
    ADD_FAILURE();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("track_weights"), std::string::npos);
  }
  auto named = [](const PersonTrackerParameters& bad, const char* name) {
    try
    {
      PersonTracker{ bad };
      ADD_FAILURE() << name;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  p = PersonTrackerParameters();
  p.person_score = 1.5f;
  named(p, "person_score");
  p = PersonTrackerParameters();
  p.background_level = -0.1f;
  named(p, "background_level");
  p = PersonTrackerParameters();
  p.background.time_constant = 0.0f;
  named(p, "background_time");
  p = PersonTrackerParameters();
  p.switch_ratio = 0.5f;
  named(p, "switch_ratio");
  p.switch_ratio = std::nanf("");
  named(p, "switch_ratio");
  p = PersonTrackerParameters();
  p.person_moved = -0.1f;
  named(p, "person_moved");
  p.person_moved = std::nanf("");
  named(p, "person_moved");
  p.person_moved = 2.5f;
  named(p, "person_moved");
  p = PersonTrackerParameters();
  p.still_score = 1.5f;
  named(p, "still_score");
}
