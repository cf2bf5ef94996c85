// score_scans: the laser scorer on the sensor_msgs/LaserScan messages of a bag topic (no master),
// one CSV row per scan on stdout: stamp,detected,score,x,y,z (the tracked person in the scan's
// frame; empty cells when not detected). Exit 2 with a one-line message on a bad argument, an
// unreadable or damaged bag (checked before rosbag reads it: bag_input.h), a corrupt message, a
// missing topic, a topic of another type or no usable scan; malformed scans are skipped and counted.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "reliability_fusion/io/command_line.h"
#include "reliability_fusion/laser/laser_scorer.h"
#include "reliability_fusion/ros/bag_input.h"
#include "reliability_fusion/ros/laser_scorer_ros.h"

using namespace reliability_fusion;

namespace
{
struct Usage : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

void usage()
{
  std::cout
      << "usage: score_scans [options] --bag FILE --topic TOPIC\n"
         "Scores the tracked person in each sensor_msgs/LaserScan of a bag topic (the tracker runs across\n"
         "them) and writes stamp,detected,score,x,y,z per scan: the person's position in the scan's frame,\n"
         "empty cells when nobody is detected. Malformed scans are skipped (reported on stderr).\n"
         "options (the LaserScorerNodelet parameters of the same name):\n"
         "  --model FILE             leg model YAML (scripts/calibrate-laser); default: the calibrated one\n"
         "  --min-range M (0.3)  --max-range M (10)  --jump-distance M (0.13)  --max-gap-beams N (1)\n"
         "  --leg-min P (0.05)  --max-pair-distance M (0.8)\n"
         "  --fov-min DEG --fov-max DEG (-90 90)  --fov-range M (10)   the field the person must be in\n"
         "  --start-score S (0)  --track-score S (0.2)  --match-score S (0.1)  --gate M (0.3)  --lost-time S (1)\n"
         "  --confirm-scans N (3)  --switch-scans N (3)  --switch-margin S (0.2)  --switch-ratio R (2)\n"
         "  --motion-discount D (0.3)   the laser's own motion taken off the motion evidence\n"
         "  --person-score S (0.3)  --background-level B (0.5)  --person-moved M (0.1)   a likely person: score >= S,\n"
         "                           off the background, seen to move M once\n"
         "  --still-score S (0.45)   the most a person never seen to move M is reported at (1: no limit)\n"
         "  --background-time S (5)  --background-cell M (0.1)   the background map of the floor's cells\n"
         "  --ego-motion 0|1 (1)     the laser's own motion from scan matching (0: the laser stands still)\n"
         "  --hold-time S (0.25)     the person unseen for up to S is still reported, at its prediction\n"
         "  --segments FILE          also write every segment's features (scan,stamp,segment,...)\n"
         "  --people FILE            also write every person candidate (scan,stamp,x,y,leg_a,leg_b,...)\n"
         "  --tracks FILE            also write every track (scan,stamp,id,x,y,hits,candidate,...)\n"
         "  --motion FILE            also write the laser's motion from scan matching per scan\n"
         "  --help\n"
         "exit status: 0 scored, 2 bad argument or unusable bag (one line on stderr)\n";
}

double number(const std::string& option, const std::string& v)
{
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(d))
    throw Usage("option " + option + ": '" + v + "' is not a number");
  return d;
}

struct Options
{
  LaserScorerParameters p;
  std::string bag, topic, segments, people, tracks, motion;
};

void setOption(Options& o, const std::string& a, const std::string& v)
{
  LaserScorerParameters& p = o.p;
  const std::map<std::string, float*> floats = {
    { "--min-range", &p.segmentation.min_range },   { "--max-range", &p.segmentation.max_range },
    { "--jump-distance", &p.segmentation.jump_distance }, { "--leg-min", &p.pairing.leg_min },
    { "--max-pair-distance", &p.pairing.max_pair_distance }, { "--fov-min", &p.tracker.fov_min_deg },
    { "--fov-max", &p.tracker.fov_max_deg },        { "--fov-range", &p.tracker.fov_range },
    { "--start-score", &p.tracker.start_score },    { "--track-score", &p.tracker.track_score },
    { "--match-score", &p.tracker.match_score },
    { "--gate", &p.tracker.gate },                  { "--lost-time", &p.tracker.lost_time },
    { "--gate-growth", &p.tracker.gate_growth },    { "--velocity-smoothing", &p.tracker.velocity_smoothing },
    { "--motion-window", &p.tracker.motion_window }, { "--motion-lag", &p.tracker.motion_lag },
    { "--motion-discount", &p.tracker.motion_discount },
    { "--switch-margin", &p.tracker.switch_margin }, { "--switch-ratio", &p.tracker.switch_ratio },
    { "--background-level", &p.tracker.background_level },
    { "--person-score", &p.tracker.person_score }, { "--person-moved", &p.tracker.person_moved },
    { "--still-score", &p.tracker.still_score },
    { "--background-time", &p.tracker.background.time_constant }, { "--background-cell", &p.tracker.background.cell } };
  const std::map<std::string, int*> ints = { { "--max-gap-beams", &p.segmentation.max_gap_beams },
                                                    { "--confirm-scans", &p.tracker.confirm_scans },
                                                    { "--switch-scans", &p.tracker.switch_scans } };
  if (a == "--bag") o.bag = v;
  else if (a == "--topic") o.topic = v;
  else if (a == "--segments") o.segments = v;
  else if (a == "--people") o.people = v;
  else if (a == "--tracks") o.tracks = v;
  else if (a == "--motion") o.motion = v;
  else if (a == "--hold-time")
    p.hold_time = number(a, v);
  else if (a == "--ego-motion")
  {
    if (v != "0" && v != "1")
      throw Usage("option --ego-motion: '" + v + "' is not 0 or 1");
    p.ego_motion = v == "1";
  }
  else if (a == "--model")
  {
    try
    {
      requireRegularFile(v);  // a FIFO would block the reader
    }
    catch (const std::runtime_error& e)
    {
      throw Usage(std::string("cannot read the leg model ") + e.what());
    }
    try
    {
      p.model = readLegModel(v);
    }
    catch (const std::exception& e)
    {
      throw Usage(e.what());
    }
  }
  else if (floats.count(a)) *floats.at(a) = static_cast<float>(number(a, v));
  else if (ints.count(a))
  {
    const double d = number(a, v);
    if (d != std::floor(d) || std::fabs(d) > 1e6)
      throw Usage("option " + a + ": '" + v + "' is not an integer");
    *ints.at(a) = static_cast<int>(d);
  }
  else throw Usage("unknown option " + a + " (see --help)");
}

// false when --help was asked for
bool parse(int argc, char** argv, Options& o)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
      return false;
    if (a.rfind("--", 0) != 0)
      throw Usage("unexpected argument '" + a + "' (see --help)");
    if (i + 1 >= argc)
      throw Usage("option " + a + " needs a value");
    setOption(o, a, argv[++i]);
  }
  if (o.bag.empty() || o.topic.empty())
    throw Usage("give --bag FILE and --topic TOPIC (see --help)");
  try
  {
    o.p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw Usage(e.what());
  }
  return true;
}

// the leg model's terms (legFeatureVector), for scripts/calibrate-laser
std::string terms()
{
  std::string t;
  for (std::size_t i = 0; i < kLegTerms; ++i)
    t += ",term_" + std::to_string(i);
  return t;
}

FILE* openOutput(const std::string& path, const std::string& header)
{
  if (path.empty())
    return nullptr;
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    throw Usage("cannot write '" + path + "'");
  std::fprintf(f, "%s\n", header.c_str());
  return f;
}

void writeDetails(FILE* segments, FILE* people, FILE* tracks, FILE* motion, std::size_t k, double stamp,
                  const LaserScore& r)
{
  if (motion)
  {
    const ScanMotion& m = r.ego_motion;
    std::fprintf(motion, "%zu,%.9f,%d,%.4f,%.4f,%.3f,%d,%.4f\n", k, stamp, m.valid ? 1 : 0,
                 m.current_to_previous.translation().x(), m.current_to_previous.translation().y(),
                 Eigen::Rotation2Df(m.current_to_previous.linear()).angle() * 180.0 / M_PI, m.pairs, m.rms);
  }
  for (std::size_t i = 0; tracks && i < r.tracks.size(); ++i)
  {
    const TrackState& t = r.tracks[i];
    std::fprintf(tracks, "%zu,%.9f,%u,%.4f,%.4f,%d,%d,%.4f,%.4f,%.4f,%.4f,%.6f,%d,%d\n", k, stamp, t.id,
                 t.position.x(), t.position.y(), t.hits, t.candidate, t.shape_logit, t.moved, t.jitter, t.background,
                 t.score, t.id == r.track_id ? 1 : 0, r.ego_motion.valid ? 1 : 0);
  }
  for (std::size_t i = 0; segments && i < r.segments.size(); ++i)
  {
    const Eigen::Vector2f c = r.segments[i].centroid();
    const SegmentFeatures& f = r.features[i];
    const float p = r.leg_probability[i];
    std::fprintf(segments, "%zu,%.9f,%zu,%d,%d,%.4f,%.4f,%d,%.4f,%.4f,%.5f,%.5f,%.4f,%.4f,%.5f,%.4f,%.4f,%.5f,%.6f,%.4f",
                 k, stamp, i, r.segments[i].first_beam, r.segments[i].last_beam, c.x(), c.y(), f.points, f.range,
                 f.width, f.linearity, f.circularity, f.radius, f.scaled_points, f.bulge, f.occlusion_min,
                 f.occlusion_max, f.spread, p, std::log(std::max(p, 1e-9f) / std::max(1.0f - p, 1e-9f)));
    for (float t : legFeatureVector(f))
      std::fprintf(segments, ",%.6g", t);
    std::fprintf(segments, "\n");
  }
  for (std::size_t i = 0; people && i < r.people.size(); ++i)
  {
    const PersonCandidate& c = r.people[i];
    std::fprintf(people, "%zu,%.9f,%.4f,%.4f,%d,%d,%.4f,%.6f,%d,%d\n", k, stamp, c.position.x(), c.position.y(),
                 c.leg_a, c.leg_b, c.separation, c.score, c.selected ? 1 : 0, static_cast<int>(i) == r.tracked ? 1 : 0);
  }
}

int run(const Options& o)
{
  rosbag::Bag bag;
  try
  {
    openBag(bag, o.bag, o.topic);
    checkBagTopic(bag, o.bag, o.topic, "sensor_msgs/LaserScan");
  }
  catch (const std::runtime_error& e)
  {
    throw Usage(e.what());
  }
  LaserScorer scorer(o.p);
  FILE* segments = openOutput(o.segments, std::string("scan,stamp,segment,first_beam,last_beam,x,y,points,range,width,"
                                                      "linearity,circularity,radius,scaled_points,bulge,occlusion_min,"
                                                      "occlusion_max,spread,leg_probability,leg_logit") +
                                              terms());
  FILE* people = openOutput(o.people, "scan,stamp,x,y,leg_a,leg_b,separation,score,selected,tracked");
  FILE* tracks = openOutput(o.tracks, "scan,stamp,id,x,y,hits,candidate,shape_logit,moved,jitter,background,score,person,ego_motion");
  FILE* motion = openOutput(o.motion, "scan,stamp,valid,x,y,angle_deg,pairs,rms");
  std::printf("stamp,detected,score,x,y,z\n");
  std::size_t k = 0, scored = 0, skipped = 0, detected = 0;
  std::string skips, first;  // the first malformed scans: said with the summary (one line on failure)
  rosbag::View view(bag, rosbag::TopicQuery(o.topic));
  try
  {
    for (const rosbag::MessageInstance& m : view)
    {
      sensor_msgs::LaserScan::ConstPtr msg;
      try
      {
        msg = readCheckedMessage<sensor_msgs::LaserScan>(m, checkSerializedLaserScan);
      }
      catch (const std::exception& e)
      {
        throw Usage(o.bag + ": message " + std::to_string(k) + " on " + o.topic + ": " + e.what());
      }
      const PlanarScan scan = planarScanFromMessage(*msg);
      const std::string error = checkScan(scan, o.p.max_beams);
      if (!error.empty())
      {
        if (skipped++ < 5)
          skips += "score_scans: " + o.bag + ": skipped scan " + std::to_string(k) + ": " + error + "\n";
        if (first.empty())
          first = error;
        ++k;
        continue;
      }
      const LaserScore r = scorer.process(scan);
      writeDetails(segments, people, tracks, motion, k, scan.stamp, r);
      if (r.detected)
        std::printf("%.9f,1,%.6f,%.3f,%.3f,%.3f\n", scan.stamp, r.score, r.position.x(), r.position.y(), r.position.z());
      else
        std::printf("%.9f,0,,,,\n", scan.stamp);
      ++scored;
      ++k;
      detected += r.detected ? 1 : 0;
    }
  }
  catch (const rosbag::BagException& e)
  {
    throw Usage("cannot read the bag '" + o.bag + "' after " + std::to_string(k) + " scans: " + e.what());
  }
  for (FILE* f : { segments, people, tracks, motion })
    if (f)
      std::fclose(f);
  if (scored == 0)
    throw Usage(o.bag + ": no usable scan on " + o.topic + " (" + std::to_string(skipped) + " malformed" +
                (first.empty() ? "" : "; the first: " + first) + ")");
  std::cerr << skips;
  std::cerr << "score_scans: " << o.bag << " " << o.topic << ": " << scored << " scans, person detected in " << detected
            << ", " << skipped << " malformed skipped\n";
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  Options o;
  try
  {
    if (!parse(argc, argv, o))
    {
      usage();
      return 0;
    }
    return run(o);
  }
  catch (const Usage& e)
  {
    std::cerr << "score_scans: " << e.what() << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "score_scans: " << (o.bag.empty() ? "" : o.bag + ": ") << "error: " << e.what() << "\n";
  }
  catch (...)
  {
    std::cerr << "score_scans: " << (o.bag.empty() ? "" : o.bag + ": ") << "unknown error\n";
  }
  return 2;
}
