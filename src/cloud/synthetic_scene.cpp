#include "reliability_fusion/cloud/synthetic_scene.h"

#include <cmath>
#include <limits>

namespace reliability_fusion
{

void SyntheticScene::addPerson(float x, float y, float height)
{
  const float k = height / 1.75f;
  cylinders.push_back({ { x, y - 0.1f * k }, 0.07f * k, 0.0f, 0.85f * k });   // legs
  cylinders.push_back({ { x, y + 0.1f * k }, 0.07f * k, 0.0f, 0.85f * k });
  cylinders.push_back({ { x, y }, 0.19f * k, 0.85f * k, 1.45f * k });          // torso
  cylinders.push_back({ { x, y - 0.25f * k }, 0.045f * k, 0.9f * k, 1.45f * k });  // arms
  cylinders.push_back({ { x, y + 0.25f * k }, 0.045f * k, 0.9f * k, 1.45f * k });
  cylinders.push_back({ { x, y }, 0.06f * k, 1.45f * k, 1.55f * k });          // neck
  spheres.push_back({ { x, y, 1.64f * k }, 0.11f * k });                       // head
}

void SyntheticScene::addPole(float x, float y, float height, float radius)
{
  cylinders.push_back({ { x, y }, radius, 0.0f, height });
}

void SyntheticScene::addBox(float x, float y, float size_x, float size_y, float height)
{
  boxes.push_back({ { x - size_x / 2, y - size_y / 2, 0.0f }, { x + size_x / 2, y + size_y / 2, height } });
}

void SyntheticScene::addBlob(float x, float y)
{
  spheres.push_back({ { x, y, 0.45f }, 0.35f });
}

namespace
{
constexpr float kInf = std::numeric_limits<float>::infinity();

float hitPlaneZ(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float z)
{
  if (std::fabs(d.z()) < 1e-9f)
    return kInf;
  const float t = (z - o.z()) / d.z();
  return t > 1e-4f ? t : kInf;
}

float hitPlaneY(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float y)
{
  if (std::fabs(d.y()) < 1e-9f)
    return kInf;
  const float t = (y - o.y()) / d.y();
  return t > 1e-4f ? t : kInf;
}

float hitCylinder(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const SyntheticScene::Cylinder& c)
{
  const float ox = o.x() - c.centre.x(), oy = o.y() - c.centre.y();
  const float a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-12f)
    return kInf;
  const float b = 2 * (ox * d.x() + oy * d.y());
  const float cc = ox * ox + oy * oy - c.radius * c.radius;
  const float disc = b * b - 4 * a * cc;
  if (disc < 0)
    return kInf;
  const float s = std::sqrt(disc);
  for (float t : { (-b - s) / (2 * a), (-b + s) / (2 * a) })
  {
    if (t <= 1e-4f)
      continue;
    const float z = o.z() + t * d.z();
    if (z >= c.z0 && z <= c.z1)
      return t;
  }
  // the top cap
  const float t = hitPlaneZ(o, d, c.z1);
  if (t < kInf)
  {
    const Eigen::Vector3f p = o + t * d;
    if ((p.head<2>() - c.centre).squaredNorm() <= c.radius * c.radius)
      return t;
  }
  return kInf;
}

float hitSphere(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const SyntheticScene::Sphere& s)
{
  const Eigen::Vector3f oc = o - s.centre;
  const float b = oc.dot(d);
  const float c = oc.squaredNorm() - s.radius * s.radius;
  const float disc = b * b - c;
  if (disc < 0)
    return kInf;
  const float t = -b - std::sqrt(disc);
  return t > 1e-4f ? t : kInf;
}

float hitBox(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const SyntheticScene::Box& box)
{
  float t0 = 0.0f, t1 = kInf;
  for (int i = 0; i < 3; ++i)
  {
    if (std::fabs(d[i]) < 1e-9f)
    {
      if (o[i] < box.min[i] || o[i] > box.max[i])
        return kInf;
      continue;
    }
    float a = (box.min[i] - o[i]) / d[i], b = (box.max[i] - o[i]) / d[i];
    if (a > b)
      std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1)
      return kInf;
  }
  return t0 > 1e-4f ? t0 : kInf;
}
}  // namespace

std::vector<Eigen::Vector3f> scanScene(const SyntheticScene& scene, const LidarModel& lidar,
                                       const Eigen::Vector3f& sensor, std::mt19937& rng, bool keep_misses)
{
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<std::size_t>(lidar.beams) * static_cast<std::size_t>(lidar.azimuth_steps) / 2);
  std::normal_distribution<float> noise(0.0f, lidar.range_noise);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  const float deg = static_cast<float>(M_PI) / 180.0f;
  const Eigen::Vector3f nan = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  for (int b = 0; b < lidar.beams; ++b)
  {
    const float el = (lidar.min_elevation_deg +
                      (lidar.max_elevation_deg - lidar.min_elevation_deg) * b / std::max(1, lidar.beams - 1)) * deg;
    for (int a = 0; a < lidar.azimuth_steps; ++a)
    {
      const float az = (lidar.min_azimuth_deg +
                        (lidar.max_azimuth_deg - lidar.min_azimuth_deg) * a / lidar.azimuth_steps) * deg;
      const Eigen::Vector3f d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      float t = kInf;
      if (scene.floor)
        t = std::min(t, hitPlaneZ(sensor, d, 0.0f));
      if (scene.wall_y > 0)
      {
        t = std::min(t, hitPlaneY(sensor, d, scene.wall_y));
        t = std::min(t, hitPlaneY(sensor, d, -scene.wall_y));
      }
      for (const auto& c : scene.cylinders)
        t = std::min(t, hitCylinder(sensor, d, c));
      for (const auto& s : scene.spheres)
        t = std::min(t, hitSphere(sensor, d, s));
      for (const auto& box : scene.boxes)
        t = std::min(t, hitBox(sensor, d, box));
      const bool lost = lidar.dropout > 0.0f && uniform(rng) < lidar.dropout;
      if (t > lidar.max_range || lost)
      {
        if (keep_misses)
          points.push_back(nan);
        continue;
      }
      const float r = t + (lidar.range_noise > 0.0f ? noise(rng) : 0.0f);
      points.push_back(d * r);  // sensor frame: origin at the sensor, axes of the scene
    }
  }
  return points;
}

}  // namespace reliability_fusion
