// score_clouds: the point-cloud scorer on PCD files taken as consecutive frames of one sequence
// (the tracker runs across them); one CSV row per cloud:
//   stamp,detected,score,x,y,z,points   (the tracked person's centroid in the cloud's own frame)
// The second translation unit with PCL (pcl_io), kept apart from the nodelet.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "reliability_fusion/cloud/cloud_scorer.h"
#include "reliability_fusion/ros/cloud_scorer_ros.h"

using namespace reliability_fusion;

namespace
{
void usage()
{
  std::cout << "usage: score_clouds [options] CLOUD.pcd...\n"
               "       score_clouds [options] --bag FILE.bag --topic TOPIC\n"
               "Scores the tracked person in each PCD file (consecutive frames of one sequence), or in each\n"
               "sensor_msgs/PointCloud2 of a bag topic, and writes stamp,detected,score,x,y,z,points per cloud\n"
               "(centroid in the cloud's frame; stamp = the message stamp, or the file index for PCD files).\n"
               "With a bag, --up-axis auto (the default there) takes -y for optical frames, else z.\n"
               "options (the CloudScorerNodelet parameters):\n"
               "  --up-axis z|-y|auto     roughly-up axis of the cloud's frame (z: LiDAR/body, -y: optical)\n"
               "                          (z for PCD files; auto = from the frame name with --bag)\n"
               "  --voxel-size M (0.1)  --max-range M (15)  --min-range M (0.3)  --cluster-tolerance M (0.2)\n"
               "  --clustering grid|euclidean (grid)  --ground-method ransac|height_band (ransac)\n"
               "  --fov-min DEG --fov-max DEG (-180 180)  --start-score S (0.5)  --lost-clouds N (5)\n"
               "  --ground-max-tilt DEG    the floor's normal within this of the up axis (30)\n"
               "  --clusters FILE          also write every cluster: cloud,x,y,z,top,bottom,width,extent,points,score\n"
               "  --help\n";
}
}  // namespace

int main(int argc, char** argv)
{
  CloudScorerParameters p;
  std::vector<std::string> files;
  std::string clusters_file, bag_file, topic;
  bool up_auto = true;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
    {
      usage();
      return 0;
    }
    if (a.rfind("--", 0) != 0)
    {
      files.push_back(a);
      continue;
    }
    if (i + 1 >= argc)
    {
      std::cerr << "score_clouds: option " << a << " needs a value\n";
      return 2;
    }
    const std::string v = argv[++i];
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    const bool number = !v.empty() && *end == '\0';
    if (a == "--up-axis")
    {
      up_auto = v == "auto";
      if (!up_auto)
        p.up_axis = v;
    }
    else if (a == "--bag") bag_file = v;
    else if (a == "--topic") topic = v;
    else if (a == "--clustering") p.clustering = v;
    else if (a == "--ground-method") p.ground_method = v;
    else if (a == "--clusters") clusters_file = v;
    else if (!number)
    {
      std::cerr << "score_clouds: option " << a << ": '" << v << "' is not a number\n";
      return 2;
    }
    else if (a == "--voxel-size") p.voxel_size = static_cast<float>(d);
    else if (a == "--max-range") p.max_range = static_cast<float>(d);
    else if (a == "--min-range") p.min_range = static_cast<float>(d);
    else if (a == "--cluster-tolerance") p.cluster_tolerance = static_cast<float>(d);
    else if (a == "--fov-min") p.fov_min_deg = static_cast<float>(d);
    else if (a == "--fov-max") p.fov_max_deg = static_cast<float>(d);
    else if (a == "--start-score") p.start_score = static_cast<float>(d);
    else if (a == "--lost-clouds") p.lost_clouds = static_cast<int>(d);
    else if (a == "--ground-max-tilt") p.ground_max_tilt_deg = static_cast<float>(d);
    else
    {
      std::cerr << "score_clouds: unknown option " << a << " (see --help)\n";
      return 2;
    }
  }
  if (files.empty() == bag_file.empty() || (!bag_file.empty() && topic.empty()))
  {
    std::cerr << "score_clouds: give PCD files, or --bag FILE --topic TOPIC\n";
    return 2;
  }
  std::unique_ptr<CloudScorer> scorer;
  try
  {
    scorer = std::make_unique<CloudScorer>(p);
  }
  catch (const std::exception& e)
  {
    std::cerr << "score_clouds: " << e.what() << "\n";
    return 2;
  }
  FILE* cf = clusters_file.empty() ? nullptr : std::fopen(clusters_file.c_str(), "w");
  if (cf)
    std::fprintf(cf, "cloud,x,y,z,top,bottom,width,extent,points,score\n");
  std::printf("stamp,detected,score,x,y,z,points\n");
  std::size_t scored = 0, grounded = 0;
  auto report = [&](const std::string& stamp, std::size_t k, const CloudScore& r) {
    ++scored;
    grounded += r.ground_found ? 1 : 0;
    if (r.detected)
      std::printf("%s,1,%.6f,%.3f,%.3f,%.3f,%d\n", stamp.c_str(), r.score, r.position.x(), r.position.y(),
                  r.position.z(), r.points);
    else
      std::printf("%s,0,0,,,,0\n", stamp.c_str());
    if (cf)
      for (const auto& c : r.clusters)
        std::fprintf(cf, "%zu,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f,%.2f,%d,%.3f\n", k, c.centroid.x(), c.centroid.y(),
                     c.centroid.z(), c.top, c.bottom, c.width, c.extent, c.points, c.score);
  };
  if (!bag_file.empty())
  {
    try
    {
      rosbag::Bag bag(bag_file, rosbag::bagmode::Read);
      rosbag::View view(bag, rosbag::TopicQuery(topic));
      std::size_t k = 0, skipped = 0;
      for (const rosbag::MessageInstance& m : view)
      {
        const auto cloud = m.instantiate<sensor_msgs::PointCloud2>();
        if (!cloud)
          continue;
        std::vector<Eigen::Vector3f> points;
        try
        {
          points = cloudToPoints(*cloud);
        }
        catch (const std::invalid_argument& e)
        {
          std::cerr << "score_clouds: skipped a cloud: " << e.what() << "\n";
          ++skipped;
          continue;
        }
        if (up_auto)
        {
          const std::string axis = cloud->header.frame_id.find("optical") != std::string::npos ? "-y" : "z";
          if (axis != p.up_axis)
          {
            p.up_axis = axis;
            scorer = std::make_unique<CloudScorer>(p);
          }
        }
        char stamp[64];
        std::snprintf(stamp, sizeof(stamp), "%.9f", cloud->header.stamp.toSec());
        report(stamp, k++, scorer->process(points));
      }
      if (k == 0)
        std::cerr << "score_clouds: no sensor_msgs/PointCloud2 on " << topic << " in " << bag_file << "\n";
    }
    catch (const rosbag::BagException& e)
    {
      std::cerr << "score_clouds: " << e.what() << "\n";
      return 2;
    }
    if (cf)
      std::fclose(cf);
    std::cerr << "score_clouds: " << scored << " clouds, ground found in " << grounded << "\n";
    return 0;
  }
  for (std::size_t k = 0; k < files.size(); ++k)
  {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    if (pcl::io::loadPCDFile(files[k], cloud) < 0)
    {
      std::cerr << "score_clouds: cannot read '" << files[k] << "'\n";
      return 2;
    }
    std::vector<Eigen::Vector3f> points;
    points.reserve(cloud.size());
    for (const auto& q : cloud)
      points.emplace_back(q.x, q.y, q.z);
    report(std::to_string(k), k, scorer->process(points));
  }
  if (cf)
    std::fclose(cf);
  std::cerr << "score_clouds: " << scored << " clouds, ground found in " << grounded << "\n";
  return 0;
}
