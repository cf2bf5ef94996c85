#include "reliability_fusion/ros/markers.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace reliability_fusion
{

namespace
{
void setColour(visualization_msgs::Marker& m, const std::array<float, 4>& c)
{
  m.color.r = c[0];
  m.color.g = c[1];
  m.color.b = c[2];
  m.color.a = c[3];
}

visualization_msgs::Marker base(const FusedScore& f, const MarkerStyle& style, const std::string& ns, int id)
{
  visualization_msgs::Marker m;
  m.header = f.header;
  m.ns = ns;
  m.id = id;
  m.pose.orientation.w = 1.0;
  m.lifetime = ros::Duration(style.lifetime);
  return m;
}

/// The label: "I=0.87 BRAKE | camera 0.45 | cloud 0.12 | prior 0.43".
std::string label(const FusedScore& f)
{
  static const char* levels[] = { "CLEAR", "SLOW", "BRAKE" };
  char buf[256];
  std::snprintf(buf, sizeof(buf), "I=%.2f %s", f.score, levels[std::min<unsigned>(f.level, 2)]);
  std::string text = buf;
  for (const auto& s : f.modalities)
  {
    std::snprintf(buf, sizeof(buf), " | %s %.2f", s.modality.c_str(), s.weight);
    text += buf;
  }
  std::snprintf(buf, sizeof(buf), " | prior %.2f", f.prior_weight);
  return text + buf;
}

/// The person: a body, a head and the label at the fused position, in `colour`.
void addPerson(const FusedScore& f, const MarkerStyle& style, const std::array<float, 4>& colour,
               visualization_msgs::MarkerArray& out)
{
  auto body = base(f, style, "person", 0);
  body.type = visualization_msgs::Marker::CYLINDER;
  body.action = visualization_msgs::Marker::ADD;
  body.pose.position = f.position;
  body.scale.x = body.scale.y = 2 * style.body_radius;
  body.scale.z = style.body_height;
  setColour(body, colour);
  out.markers.push_back(body);
  auto head = base(f, style, "person", 1);
  head.type = visualization_msgs::Marker::SPHERE;
  head.action = visualization_msgs::Marker::ADD;
  head.pose.position = f.position;
  head.pose.position.z += style.body_height / 2 + style.head_radius;
  head.scale.x = head.scale.y = head.scale.z = 2 * style.head_radius;
  setColour(head, colour);
  out.markers.push_back(head);
  auto text = base(f, style, "person", 2);
  text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  text.action = visualization_msgs::Marker::ADD;
  text.pose.position = head.pose.position;
  text.pose.position.z += 2 * style.head_radius + 0.15;
  text.scale.z = 0.18;
  setColour(text, { 1.0f, 1.0f, 1.0f, colour[3] });
  text.text = label(f);
  out.markers.push_back(text);
}

/// One sphere per modality at its position in its own colour; DELETE when `gone`.
void addModalities(const FusedScore& f, const MarkerStyle& style, bool robot, bool gone,
                   visualization_msgs::MarkerArray& out)
{
  for (std::size_t k = 0; k < f.modalities.size(); ++k)
  {
    const auto& s = f.modalities[k];
    auto m = base(f, style, "modalities", static_cast<int>(k));
    // A modality without a new score at this step (between two of its frames) but with fresh data
    // keeps its marker as it was: its window statistics are only reported when it is present.
    if (s.has_position && !s.present && s.age >= 0.0 && s.age <= style.timeout)
      continue;
    if (s.has_position)
    {
      m.type = visualization_msgs::Marker::SPHERE;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.position = s.position;
      m.scale.x = m.scale.y = m.scale.z = 2 * style.modality_radius;
      setColour(m, colourOf(modalityReliability(s.present, s.variance, robot, style.map), s.age, style.timeout,
                            style.map));
    }
    else if (gone)
    {
      m.action = visualization_msgs::Marker::DELETE;
    }
    else
    {
      continue;
    }
    out.markers.push_back(m);
  }
}
}  // namespace

visualization_msgs::MarkerArray toMarkers(const FusedScore& f, const MarkerStyle& style, bool gone)
{
  visualization_msgs::MarkerArray out;
  // the age of the freshest data behind this step (-1: none)
  double age = -1.0;
  for (const auto& s : f.modalities)
    if (s.age >= 0.0 && (age < 0.0 || s.age < age))
      age = s.age;
  // A step that falls between two sensor frames has no modality present, but its data is fresh:
  // only data older than ~timeout (or none) makes the person red.
  const bool fresh = age >= 0.0 && age <= style.timeout;
  const unsigned present = fresh ? std::max(1u, f.num_present) : 0u;
  // FusedScores without a mode (recorded before it existed) are thesis mode.
  const bool robot = f.mode == "robot";
  const Reliability r = fusedReliability(f.score, robot ? f.posterior_variance : f.variance, f.threshold, present,
                                         robot, style.map);
  if (f.has_position)
  {
    addPerson(f, style, colourOf(r, age, style.timeout, style.map), out);
  }
  else if (gone)
  {
    // no position for longer than ~timeout: the person is gone (a step without a new score in
    // between two sensor frames keeps the markers, which fade and expire by their lifetime)
    for (int id = 0; id < 3; ++id)
    {
      auto del = base(f, style, "person", id);
      del.action = visualization_msgs::Marker::DELETE;
      out.markers.push_back(del);
    }
  }
  addModalities(f, style, robot, gone, out);
  return out;
}

}  // namespace reliability_fusion
