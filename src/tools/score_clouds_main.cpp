// score_clouds: the point-cloud scorer on cloud files taken as consecutive frames of one sequence
// (the tracker runs across them; --each: independent snapshots), or on a bag topic; one CSV row per
// cloud:
//   stamp,detected,score,x,y,z,points   (the tracked person's centroid in the cloud's own frame)
// Reads PCD (the header checked, then PCL's reader: cloud_files.h), KITTI velodyne .bin and
// nuScenes .pcd.bin. Any input is scored or ends in exit status 2 with one line on stderr naming the
// file and what is wrong (the limits are cloud_files.h's and bag_input.h's; docs/tools.md).
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>

#include "reliability_fusion/cloud/cloud_files.h"
#include "reliability_fusion/cloud/cloud_scorer.h"
#include "reliability_fusion/ros/bag_input.h"
#include "reliability_fusion/ros/conversions.h"

using namespace reliability_fusion;

namespace
{
void usage()
{
  std::cout << "usage: score_clouds [options] CLOUD...\n"
               "       score_clouds [options] --bag FILE.bag --topic TOPIC\n"
               "Scores the tracked person in each cloud file (consecutive frames of one sequence), or in each\n"
               "sensor_msgs/PointCloud2 of a bag topic, and writes stamp,detected,score,x,y,z,points per cloud\n"
               "(centroid in the cloud's frame; stamp = the message stamp, or the file index for files).\n"
               "Files: PCD (.pcd), KITTI velodyne (.bin: float32 x y z intensity), nuScenes (.pcd.bin: float32\n"
               "x y z intensity ring); --format pcd|kitti|nuscenes overrides the file name.\n"
               "With a bag, --up-axis auto (the default there) takes -y for optical frames, else z.\n"
               "options (the CloudScorerNodelet parameters, defaults in brackets):\n"
               "  --up-axis z|-y|auto     roughly-up axis of the cloud's frame (z: LiDAR/body, -y: optical)\n"
               "                          (z for files; auto = from the frame name with --bag)\n"
               "  --fov-min DEG --fov-max DEG   the safety field of view, azimuth from the sensor's forward axis\n"
               "  --each                  score files as independent snapshots (the tracker is reset)\n"
               "  --clusters FILE         also write every cluster: cloud,x,y,z,top,bottom,width,extent,points,\n"
               "                          score,range,azimuth,head_ratio,likeness,tracked,hidden_below,top_cut,torso\n"
               "  --transform X,Y,Z,YAW,PITCH,ROLL  the sensor's pose in a z-up base frame (m, degrees): heights\n"
               "                          and the field of view's forward axis are then the base frame's\n"
               "  --clustering grid|euclidean  --ground-method ransac|height_band\n"
               "  --NAME VALUE            any numeric parameter, NAME with '-' for '_' (e.g. --max-range 30,\n"
               "                          --ground-max-tilt-deg 30, --start-score 0.5, --lost-clouds 5)\n"
               "  --help\n"
               "Exit status: 0 scored, 2 a bad argument or an unusable input (one line on stderr). Clouds of\n"
               "more than 10^7 points or 1 GiB are refused; malformed bag clouds are skipped and counted.\n";
}

struct Usage : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Options
{
  CloudScorerParameters p;
  std::vector<std::string> files;
  std::string clusters_file, bag_file, topic, format;
  std::optional<Eigen::Isometry3f> sensor_to_base;
  bool up_auto = true, each = false;
};

// Numeric parameters by option name (--max-range for max_range).
std::map<std::string, float*> floatOptions(CloudScorerParameters& p)
{
  return { { "min-range", &p.min_range }, { "max-range", &p.max_range }, { "max-height", &p.max_height },
           { "voxel-size", &p.voxel_size }, { "ground-band", &p.ground_band }, { "ground-z", &p.ground_z },
           { "ground-tolerance", &p.ground_tolerance }, { "ground-max-tilt-deg", &p.ground_max_tilt_deg },
           { "ground-max-tilt", &p.ground_max_tilt_deg }, { "ground-fallback-percentile", &p.ground_fallback_percentile },
           { "ground-cell", &p.ground_cell }, { "ground-max-step", &p.ground_max_step },
           { "cluster-tolerance", &p.cluster_tolerance }, { "split-extent", &p.split_extent },
           { "split-peak-distance", &p.split_peak_distance }, { "split-dip", &p.split_dip },
           { "top-min", &p.top_min }, { "top-max", &p.top_max }, { "bottom-max", &p.bottom_max },
           { "width-min", &p.width_min }, { "width-max", &p.width_max }, { "head-ratio-max", &p.head_ratio_max },
           { "extent-max", &p.extent_max }, { "soft", &p.soft }, { "density-reference", &p.density_reference },
           { "support-points", &p.support_points }, { "fov-min", &p.fov_min_deg }, { "fov-max", &p.fov_max_deg },
           { "fov-min-deg", &p.fov_min_deg }, { "fov-max-deg", &p.fov_max_deg }, { "start-score", &p.start_score },
           { "gate", &p.gate }, { "start-gate", &p.start_gate }, { "match-score", &p.match_score }, { "weight-top", &p.weight_top },
           { "weight-bottom", &p.weight_bottom }, { "weight-width", &p.weight_width },
           { "weight-extent", &p.weight_extent }, { "weight-density", &p.weight_density },
           { "weight-coverage", &p.weight_coverage }, { "weight-head", &p.weight_head },
           { "weight-support", &p.weight_support }, { "calibration-offset", &p.calibration_offset },
           { "weight-visible", &p.weight_visible }, { "weight-torso", &p.weight_torso }, { "torso-min", &p.torso_min }, { "switch-margin", &p.switch_margin }, { "visible-min", &p.visible_min },
           { "calibration-slope", &p.calibration_slope } };
}

std::map<std::string, int*> intOptions(CloudScorerParameters& p)
{
  return { { "min-cluster-points", &p.min_cluster_points }, { "max-cluster-points", &p.max_cluster_points },
           { "ground-sample", &p.ground_sample }, { "lost-clouds", &p.lost_clouds },
           { "switch-clouds", &p.switch_clouds } };
}

// "x,y,z,yaw,pitch,roll" (metres, degrees: static_transform_publisher's order): the sensor's pose
// in a z-up base frame.
bool parseTransform(const std::string& v, std::optional<Eigen::Isometry3f>& out)
{
  std::vector<float> a;
  std::size_t start = 0;
  while (start <= v.size())
  {
    const std::size_t end = std::min(v.find(',', start), v.size());
    const std::string item = v.substr(start, end - start);
    char* stop = nullptr;
    const double d = std::strtod(item.c_str(), &stop);
    if (item.empty() || *stop != '\0' || !std::isfinite(d) || std::fabs(d) > 1e6)  // metres, degrees
      return false;
    a.push_back(static_cast<float>(d));
    start = end + 1;
  }
  if (a.size() != 6)
    return false;
  const float k = static_cast<float>(M_PI) / 180.0f;
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.translation() = Eigen::Vector3f(a[0], a[1], a[2]);
  t.linear() = (Eigen::AngleAxisf(a[3] * k, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(a[4] * k, Eigen::Vector3f::UnitY()) *
                Eigen::AngleAxisf(a[5] * k, Eigen::Vector3f::UnitX()))
                   .toRotationMatrix();
  out = t;
  return true;
}

// "--NAME VALUE" of a numeric parameter, range-checked before the cast.
void setNumber(const std::string& option, const std::string& v, float* f, int* i)
{
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(d))
    throw Usage("option " + option + ": '" + v + "' is not a finite number");
  if (f)
  {
    if (std::fabs(d) > FLT_MAX)
      throw Usage("option " + option + ": '" + v + "' is out of range");
    *f = static_cast<float>(d);
  }
  else
  {
    if (d != std::floor(d) || std::fabs(d) > 1e9)
      throw Usage("option " + option + ": '" + v + "' is not an integer");
    *i = static_cast<int>(d);
  }
}

// Parses the command line into `o`; false after --help. Throws Usage.
bool parseArguments(int argc, char** argv, Options& o)
{
  auto floats = floatOptions(o.p);
  auto ints = intOptions(o.p);
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
      return false;
    if (a == "--each")
    {
      o.each = true;
      continue;
    }
    if (a.rfind("--", 0) != 0)
    {
      o.files.push_back(a);
      continue;
    }
    if (i + 1 >= argc)
      throw Usage("option " + a + " needs a value");
    const std::string name = a.substr(2), v = argv[++i];
    if (name == "up-axis")
    {
      o.up_auto = v == "auto";
      if (!o.up_auto)
        o.p.up_axis = v;
    }
    else if (name == "bag") o.bag_file = v;
    else if (name == "topic") o.topic = v;
    else if (name == "format") o.format = v;
    else if (name == "clustering") o.p.clustering = v;
    else if (name == "ground-method") o.p.ground_method = v;
    else if (name == "clusters") o.clusters_file = v;
    else if (name == "transform")
    {
      if (!parseTransform(v, o.sensor_to_base))
        throw Usage("--transform wants x,y,z,yaw,pitch,roll (m, degrees), not '" + v + "'");
    }
    else if (floats.count(name)) setNumber(a, v, floats[name], nullptr);
    else if (ints.count(name)) setNumber(a, v, nullptr, ints[name]);
    else throw Usage("unknown option " + a + " (see --help)");
  }
  if (o.files.empty() == o.bag_file.empty() || (!o.bag_file.empty() && o.topic.empty()))
    throw Usage("give cloud files, or --bag FILE --topic TOPIC");
  if (!o.format.empty() && o.format != "pcd" && o.format != "kitti" && o.format != "nuscenes")
    throw Usage("unknown --format '" + o.format + "' (pcd, kitti or nuscenes)");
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

// One CSV row per cloud on stdout, one per cluster in the clusters file.
class Reporter
{
public:
  explicit Reporter(const std::string& clusters_file)
    : cf_(clusters_file.empty() ? nullptr : std::fopen(clusters_file.c_str(), "w"), &closeFile)
  {
    if (!clusters_file.empty() && !cf_)
      throw Usage("cannot write '" + clusters_file + "'");
    if (cf_)
      std::fprintf(cf_.get(), "cloud,x,y,z,top,bottom,width,extent,points,score,range,azimuth,head_ratio,likeness,tracked,hidden_below,top_cut,torso\n");
    std::printf("stamp,detected,score,x,y,z,points\n");
  }
  std::size_t scored() const { return scored_; }
  void summary(const std::string& extra) const
  {
    std::cerr << "score_clouds: " << scored_ << " clouds, ground found in " << grounded_ << extra << "\n";
  }
  void report(const std::string& stamp, std::size_t k, const CloudScore& r)
  {
    ++scored_;
    grounded_ += r.ground_found ? 1 : 0;
    if (r.detected)
      std::printf("%s,1,%.6f,%.3f,%.3f,%.3f,%d\n", stamp.c_str(), r.score, r.position.x(), r.position.y(),
                  r.position.z(), r.points);
    else
      std::printf("%s,0,0,,,,0\n", stamp.c_str());
    if (!cf_)
      return;
    for (std::size_t i = 0; i < r.clusters.size(); ++i)
    {
      const ClusterScore& c = r.clusters[i];
      std::fprintf(cf_.get(), "%zu,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f,%.2f,%d,%.4f,%.2f,%.1f,%.2f,%.4f,%d,%.2f,%d,%.2f\n", k,
                   c.centroid.x(), c.centroid.y(), c.centroid.z(), c.top, c.bottom, c.width, c.extent, c.points, c.score,
                   c.range, c.azimuth_deg, c.head_ratio, c.likeness, static_cast<int>(i) == r.tracked ? 1 : 0,
                   c.hidden_below, c.top_cut ? 1 : 0, c.torso);
    }
  }

private:
  static void closeFile(FILE* f)
  {
    if (f)
      std::fclose(f);
  }
  std::unique_ptr<FILE, void (*)(FILE*)> cf_;
  std::size_t scored_ = 0, grounded_ = 0;
};

std::vector<Eigen::Vector3f> readCloudFile(const std::string& path, const std::string& forced_format)
{
  const std::string format = forced_format.empty() ? cloudFormatFromName(path) : forced_format;
  if (format == "kitti" || format == "nuscenes")
    return readBinaryCloud(path, floatsPerPoint(format));
  return readPcdFile(path);  // .pcd, or a name that says nothing
}

int scoreFiles(const Options& o, Reporter& out)
{
  CloudScorer scorer(o.p);
  for (std::size_t k = 0; k < o.files.size(); ++k)
  {
    const std::vector<Eigen::Vector3f> points = readCloudFile(o.files[k], o.format);
    if (o.each)
      scorer.reset();
    CloudScore r;
    try
    {
      r = scorer.process(points, o.sensor_to_base);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error("'" + o.files[k] + "': " + e.what());
    }
    out.report(std::to_string(k), k, r);
  }
  out.summary("");
  return 0;
}

int scoreBag(Options o, Reporter& out)
{
  rosbag::Bag bag;
  openBag(bag, o.bag_file, o.topic);
  checkBagTopic(bag, o.bag_file, o.topic, "sensor_msgs/PointCloud2");
  auto scorer = std::make_unique<CloudScorer>(o.p);
  std::size_t k = 0, skipped = 0;
  std::string skips, first;  // the first malformed clouds: said with the summary (one line on failure)
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(o.topic)))
  {
    sensor_msgs::PointCloud2::ConstPtr cloud;
    try
    {
      cloud = readCheckedMessage<sensor_msgs::PointCloud2>(m, checkSerializedPointCloud2);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error(o.bag_file + ": message " + std::to_string(k + skipped) + " on " + o.topic + ": " +
                               e.what());
    }
    std::vector<Eigen::Vector3f> points;
    try
    {
      points = cloudToPoints(*cloud);
    }
    catch (const std::invalid_argument& e)
    {
      if (skipped++ < 5)
        skips += "score_clouds: " + o.bag_file + ": skipped cloud " + std::to_string(k + skipped - 1) + ": " + e.what() + "\n";
      if (first.empty())
        first = e.what();
      continue;
    }
    if (o.up_auto)
    {
      const std::string axis = cloud->header.frame_id.find("optical") != std::string::npos ? "-y" : "z";
      if (axis != o.p.up_axis)
      {
        o.p.up_axis = axis;
        scorer = std::make_unique<CloudScorer>(o.p);
      }
    }
    char stamp[64];
    std::snprintf(stamp, sizeof(stamp), "%.9f", cloud->header.stamp.toSec());
    out.report(stamp, k++, scorer->process(points, o.sensor_to_base));
  }
  if (k == 0)
    throw std::runtime_error(o.bag_file + ": no usable sensor_msgs/PointCloud2 on " + o.topic + " (" +
                             std::to_string(skipped) + " malformed" + (first.empty() ? "" : "; the first: " + first) + ")");
  std::cerr << skips;
  out.summary(", " + std::to_string(skipped) + " malformed skipped");
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  Options o;
  try
  {
    if (!parseArguments(argc, argv, o))
    {
      usage();
      return 0;
    }
    Reporter out(o.clusters_file);
    return o.bag_file.empty() ? scoreFiles(o, out) : scoreBag(o, out);
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "score_clouds: out of memory (an input beyond the documented limits?)\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "score_clouds: " << e.what() << "\n";
  }
  catch (...)
  {
    std::cerr << "score_clouds: unknown error\n";
  }
  return 2;
}
