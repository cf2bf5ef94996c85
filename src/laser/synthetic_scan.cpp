#include "reliability_fusion/laser/synthetic_scan.h"

#include <cmath>
#include <limits>

namespace reliability_fusion
{

void PlanarScene::addPerson(float x, float y, float heading, float stride, float leg_radius, float stance)
{
  const Eigen::Vector2f forward(std::cos(heading), std::sin(heading)), left(-forward.y(), forward.x());
  const Eigen::Vector2f c(x, y);
  circles.push_back({ c + 0.5f * stance * left + 0.5f * stride * forward, leg_radius });
  circles.push_back({ c - 0.5f * stance * left - 0.5f * stride * forward, leg_radius });
}

void PlanarScene::addChair(float x, float y, float size, float leg_radius)
{
  addTable(x, y, size, size, leg_radius);
}

void PlanarScene::addTable(float x, float y, float size_x, float size_y, float leg_radius)
{
  for (float sx : { -0.5f, 0.5f })
    for (float sy : { -0.5f, 0.5f })
      circles.push_back({ Eigen::Vector2f(x + sx * size_x, y + sy * size_y), leg_radius });
}

void PlanarScene::addWall(const Eigen::Vector2f& a, const Eigen::Vector2f& b)
{
  walls.push_back({ a, b });
}

void PlanarScene::addBox(float x, float y, float size_x, float size_y)
{
  const float hx = size_x / 2, hy = size_y / 2;
  const Eigen::Vector2f p[4] = { { x - hx, y - hy }, { x + hx, y - hy }, { x + hx, y + hy }, { x - hx, y + hy } };
  for (int i = 0; i < 4; ++i)
    addWall(p[i], p[(i + 1) % 4]);
}

namespace
{
constexpr float kInf = std::numeric_limits<float>::infinity();

float hitCircle(const Eigen::Vector2f& d, const PlanarScene::Circle& c)
{
  // |t d - c|^2 = r^2 with |d| = 1
  const float b = d.dot(c.centre);
  const float disc = b * b - (c.centre.squaredNorm() - c.radius * c.radius);
  if (disc < 0.0f)
    return kInf;
  const float t = b - std::sqrt(disc);
  return t > 1e-4f ? t : kInf;
}

float hitWall(const Eigen::Vector2f& d, const PlanarScene::Wall& w)
{
  // t d = a + s (b - a), s in [0, 1]
  const Eigen::Vector2f e = w.b - w.a;
  const float det = d.x() * (-e.y()) - d.y() * (-e.x());
  if (std::fabs(det) < 1e-9f)
    return kInf;
  const float t = (w.a.x() * (-e.y()) - w.a.y() * (-e.x())) / det;
  const float s = (d.x() * w.a.y() - d.y() * w.a.x()) / det;
  return t > 1e-4f && s >= 0.0f && s <= 1.0f ? t : kInf;
}
}  // namespace

PlanarScan scanPlanarScene(const PlanarScene& scene, const LaserModel& laser, std::mt19937& rng, double stamp)
{
  PlanarScan s;
  s.stamp = stamp;
  const float fov = laser.fov_deg * static_cast<float>(M_PI) / 180.0f;
  s.angle_min = -fov / 2;
  s.angle_increment = laser.beams > 1 ? fov / static_cast<float>(laser.beams - 1) : 1e-3f;
  s.angle_max = s.angle_min + s.angle_increment * static_cast<float>(laser.beams - 1);
  s.range_min = laser.range_min;
  s.range_max = laser.range_max;
  s.ranges.resize(static_cast<std::size_t>(laser.beams));
  std::normal_distribution<float> noise(0.0f, laser.range_noise);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < laser.beams; ++i)
  {
    const float a = s.angle(static_cast<std::size_t>(i));
    const Eigen::Vector2f d(std::cos(a), std::sin(a));
    float t = kInf;
    for (const auto& c : scene.circles)
      t = std::min(t, hitCircle(d, c));
    for (const auto& w : scene.walls)
      t = std::min(t, hitWall(d, w));
    if (std::isfinite(t) && laser.range_noise > 0.0f)
      t += noise(rng);
    if (!(t < laser.range_max))
      t = kInf;
    if (laser.dropout > 0.0f && unit(rng) < laser.dropout)
      t = std::numeric_limits<float>::quiet_NaN();
    s.ranges[static_cast<std::size_t>(i)] = t;
  }
  return s;
}

}  // namespace reliability_fusion
