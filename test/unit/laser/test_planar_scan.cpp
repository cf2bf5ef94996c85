// PlanarScan and checkScan: the scans the laser scorer accepts, and a clear reason for those it
// does not (the ROS wrapper and score_scans skip them with that reason).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "reliability_fusion/laser/planar_scan.h"

using namespace reliability_fusion;

namespace
{
// A 270-degree, 0.5-degree scan of 541 beams, every range 2 m.
PlanarScan goodScan()
{
  PlanarScan s;
  s.angle_increment = static_cast<float>(0.5 * M_PI / 180.0);
  s.angle_min = static_cast<float>(-135.0 * M_PI / 180.0);
  s.angle_max = s.angle_min + 540 * s.angle_increment;
  s.range_min = 0.05f;
  s.range_max = 30.0f;
  s.ranges.assign(541, 2.0f);
  return s;
}
}  // namespace

TEST(PlanarScan, BeamsPointAlongTheirAngles)
{
  const PlanarScan s = goodScan();
  EXPECT_NEAR(s.angle(270), 0.0f, 1e-5f);  // the middle beam looks along x
  const Eigen::Vector2f ahead = s.point(270), left = s.point(450);
  EXPECT_NEAR(ahead.x(), 2.0f, 1e-4f);
  EXPECT_NEAR(ahead.y(), 0.0f, 1e-4f);
  EXPECT_NEAR(left.x(), 0.0f, 1e-4f);  // +90 degrees: y, to the left (REP 103)
  EXPECT_NEAR(left.y(), 2.0f, 1e-4f);
}

TEST(PlanarScan, ReturnsOutsideTheLimitsOrNotFiniteAreNotValid)
{
  PlanarScan s = goodScan();
  s.ranges[0] = std::numeric_limits<float>::quiet_NaN();
  s.ranges[1] = std::numeric_limits<float>::infinity();
  s.ranges[2] = -std::numeric_limits<float>::infinity();
  s.ranges[3] = 0.01f;   // below range_min
  s.ranges[4] = 30.0f;   // range_max itself: "no return" for many drivers
  s.ranges[5] = 29.9f;
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_FALSE(s.valid(i)) << i;
  EXPECT_TRUE(s.valid(5));
  EXPECT_EQ(checkScan(s), "") << "single NaN and infinite ranges are REP 117's 'no return', not malformed";
}

TEST(PlanarScan, MalformedScansAreNamed)
{
  EXPECT_EQ(checkScan(goodScan()), "");
  struct Case
  {
    const char* what;
    void (*spoil)(PlanarScan&);
    const char* message;
  };
  const Case cases[] = {
    { "no ranges", [](PlanarScan& s) { s.ranges.clear(); }, "no ranges" },
    { "intensities", [](PlanarScan& s) { s.intensities.assign(540, 1.0f); }, "540 intensities for 541 ranges" },
    { "zero increment", [](PlanarScan& s) { s.angle_increment = 0.0f; }, "angle_increment 0 <= 0" },
    { "negative increment", [](PlanarScan& s) { s.angle_increment = -0.01f; }, "angle_increment -0.01 <= 0" },
    { "NaN increment", [](PlanarScan& s) { s.angle_increment = std::nanf(""); },
      "non-finite angle_min, angle_max or angle_increment" },
    { "limits", [](PlanarScan& s) { s.range_min = 40.0f; }, "range_min 40 and range_max 30 (need 0 <= range_min <= range_max)" },
    { "infinite range_max", [](PlanarScan& s) { s.range_max = std::numeric_limits<float>::infinity(); },
      "non-finite range_min or range_max" },
    { "too few ranges", [](PlanarScan& s) { s.ranges.resize(500); },
      "500 ranges where angle_min, angle_max and angle_increment give 541" },
    { "more than a turn", [](PlanarScan& s) { s.angle_increment = 0.02f; s.angle_max = s.angle_min + 540 * 0.02f; },
      "541 beams of 0.02 rad cover more than a turn" },
  };
  for (const Case& c : cases)
  {
    PlanarScan s = goodScan();
    c.spoil(s);
    EXPECT_EQ(checkScan(s), c.message) << c.what;
  }
  PlanarScan huge = goodScan();
  EXPECT_EQ(checkScan(huge, 100), "541 ranges (at most 100)") << "absurd sizes";
}

TEST(PlanarScan, OneBeamOfSlackForDriversThatDifferOnAngleMax)
{
  PlanarScan s = goodScan();
  s.angle_max += s.angle_increment;  // angle_max = angle_min + n * increment (some drivers)
  EXPECT_EQ(checkScan(s), "");
  s.angle_max += s.angle_increment;
  EXPECT_NE(checkScan(s), "");
}
