// The only translation unit of the project that includes PCL (builds with PCL are slow).
#include "reliability_fusion/cloud/cloud_scorer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "reliability_fusion/common/parameter_error.h"

namespace reliability_fusion
{

void CloudScorerParameters::validate() const
{
  auto positive = [](const char* name, float v) {
    if (!(v > 0.0f) || !std::isfinite(v))
      throw std::invalid_argument(parameterError(name, v, "finite and > 0"));
  };
  positive("max_range", max_range);
  if (!(min_range >= 0.0f && min_range < max_range))
    throw std::invalid_argument(parameterError("min_range", min_range, "in [0, max_range)"));
  positive("max_height", max_height);
  if (!(voxel_size >= 0.0f && voxel_size <= 1.0f))
    throw std::invalid_argument(parameterError("voxel_size", voxel_size, "in [0, 1] m (0: no downsampling)"));
  if (up_axis != "z" && up_axis != "-y")
    throw std::invalid_argument(parameterError("up_axis", "'" + up_axis + "'", "'z' (body, LiDAR frames) or '-y' (optical frames)"));
  if (clustering != "grid" && clustering != "euclidean")
    throw std::invalid_argument(parameterError("clustering", "'" + clustering + "'", "'grid' or 'euclidean'"));
  if (ground_method != "ransac" && ground_method != "height_band")
    throw std::invalid_argument(parameterError("ground_method", "'" + ground_method + "'", "'ransac' or 'height_band'"));
  positive("ground_band", ground_band);
  if (!(ground_fallback_percentile >= 0.0f && ground_fallback_percentile <= 50.0f))
    throw std::invalid_argument(parameterError("ground_fallback_percentile", ground_fallback_percentile, "in [0, 50] (0: off)"));
  positive("ground_tolerance", ground_tolerance);
  if (ground_sample < 100)
    throw std::invalid_argument(parameterError("ground_sample", std::to_string(ground_sample), "an integer >= 100"));
  if (!(ground_max_tilt_deg > 0.0f && ground_max_tilt_deg < 90.0f))
    throw std::invalid_argument(parameterError("ground_max_tilt_deg", ground_max_tilt_deg, "in (0, 90)"));
  positive("cluster_tolerance", cluster_tolerance);
  if (!(split_extent >= 0.0f) || !(split_peak_distance > 0.0f) || !(split_dip >= 0.0f))
    throw std::invalid_argument(parameterError("split_extent", split_extent, ">= 0 (with split_peak_distance > 0, split_dip >= 0)"));
  if (min_cluster_points < 1 || max_cluster_points < min_cluster_points)
    throw std::invalid_argument(parameterError("min_cluster_points", std::to_string(min_cluster_points),
                                               "an integer in [1, max_cluster_points]"));
  if (!(top_min > 0.0f && top_max > top_min))
    throw std::invalid_argument(parameterError("top_min", top_min, "in (0, top_max)"));
  positive("bottom_max", bottom_max);
  positive("width_max", width_max);
  positive("extent_max", extent_max);
  positive("soft", soft);
  positive("density_reference", density_reference);
  positive("coverage_bin", coverage_bin);
  if (!(width_min >= 0.0f && width_min < width_max))
    throw std::invalid_argument(parameterError("width_min", width_min, "in [0, width_max)"));
  positive("head_ratio_max", head_ratio_max);
  positive("support_points", support_points);
  for (float w : { weight_top, weight_bottom, weight_width, weight_extent, weight_density, weight_coverage, weight_head,
                  weight_support })
    if (!(w >= 0.0f) || !std::isfinite(w))
      throw std::invalid_argument(parameterError("weight_*", w, ">= 0"));
  if (weight_top + weight_bottom + weight_width + weight_extent + weight_density + weight_coverage + weight_head +
          weight_support <= 0.0f)
    throw std::invalid_argument(parameterError("weight_*", 0.0, "not all 0"));
  if (!(fov_min_deg >= -180.0f && fov_max_deg <= 180.0f && fov_min_deg < fov_max_deg))
    throw std::invalid_argument(parameterError("fov_min_deg", fov_min_deg, "in [-180, fov_max_deg) with fov_max_deg <= 180"));
  if (!(start_score >= 0.0f && start_score <= 1.0f))
    throw std::invalid_argument(parameterError("start_score", start_score, "in [0, 1]"));
  if (!(match_score >= 0.0f && match_score <= 1.0f))
    throw std::invalid_argument(parameterError("match_score", match_score, "in [0, 1]"));
  positive("gate", gate);
  if (lost_clouds < 0)
    throw std::invalid_argument(parameterError("lost_clouds", std::to_string(lost_clouds), "an integer >= 0"));
}

namespace
{
// 1 inside [lo, hi], falling linearly to 0 over `soft` outside.
float band(float v, float lo, float hi, float soft)
{
  if (v < lo)
    return std::max(0.0f, 1.0f - (lo - v) / soft);
  if (v > hi)
    return std::max(0.0f, 1.0f - (v - hi) / soft);
  return 1.0f;
}

// Largest extent of 2-D points along their principal axes.
float principalExtent(const std::vector<Eigen::Vector2f>& uv)
{
  if (uv.size() < 2)
    return 0.0f;
  Eigen::Vector2f mean = Eigen::Vector2f::Zero();
  for (const auto& p : uv)
    mean += p;
  mean /= static_cast<float>(uv.size());
  Eigen::Matrix2f cov = Eigen::Matrix2f::Zero();
  for (const auto& p : uv)
    cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> es(cov);
  float extent = 0.0f;
  for (int k = 0; k < 2; ++k)
  {
    const Eigen::Vector2f axis = es.eigenvectors().col(k);
    float lo = 1e9f, hi = -1e9f;
    for (const auto& p : uv)
    {
      const float s = axis.dot(p - mean);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    extent = std::max(extent, hi - lo);
  }
  return extent;
}
}  // namespace

float personLikeness(const ClusterScore& c, const CloudScorerParameters& p)
{
  const float s_top = band(c.top, p.top_min, p.top_max, p.soft);
  const float s_bottom = band(c.bottom, -1e3f, p.bottom_max, p.soft);
  // a person is at least width_min across even from the side: thinner (a pole) falls off fast
  const float s_width = c.width < p.width_min ? std::max(0.0f, 1.0f - (p.width_min - c.width) / 0.08f)
                                              : band(c.width, p.width_min, p.width_max, p.soft);
  const float s_extent = band(c.extent, 0.0f, p.extent_max, p.soft);
  const float ratio = c.expected_points > 0.0f ? c.points / c.expected_points : 1.0f;
  const float s_density = std::clamp(ratio / 0.5f, 0.0f, 1.0f);  // half the expected count scores 1
  const float s_coverage = std::clamp((c.coverage - 0.3f) / 0.5f, 0.0f, 1.0f);
  // too few points to see the head: neither for nor against
  const float s_head = c.head_ratio < 0.0f ? 0.7f : band(c.head_ratio, 0.0f, p.head_ratio_max, 0.25f);
  const float s_support = std::min(1.0f, static_cast<float>(c.points) / p.support_points);
  const float f[] = { s_top, s_bottom, s_width, s_extent, s_density, s_coverage, s_head, s_support };
  const float w[] = { p.weight_top,      p.weight_bottom,   p.weight_width, p.weight_extent,
                      p.weight_density,  p.weight_coverage, p.weight_head,  p.weight_support };
  // product of feature^(weight / 2): a feature far from a person's pulls the score down hard
  float log_sum = 0.0f;
  for (int i = 0; i < 8; ++i)
    log_sum += 0.5f * w[i] * std::log(std::max(f[i], 1e-3f));
  return std::clamp(std::exp(log_sum), 0.0f, 1.0f);
}

struct CloudScorer::Impl
{
  bool has_track = false;
  std::uint32_t next_id = 1, id = 0;
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // work frame
  Eigen::Vector3f velocity = Eigen::Vector3f::Zero();
  int missed = 0;
};

CloudScorer::CloudScorer(const CloudScorerParameters& parameters) : parameters_(parameters), impl_(new Impl)
{
  parameters_.validate();
}

CloudScorer::~CloudScorer() = default;

void CloudScorer::reset()
{
  impl_->has_track = false;
  impl_->missed = 0;
  impl_->velocity.setZero();
}

CloudScore CloudScorer::process(const std::vector<Eigen::Vector3f>& input,
                                const std::optional<Eigen::Isometry3f>& sensor_to_base)
{
  const CloudScorerParameters& p = parameters_;
  CloudScore result;
  const Eigen::Isometry3f to_work = sensor_to_base ? *sensor_to_base : Eigen::Isometry3f::Identity();
  const Eigen::Vector3f origin = to_work.translation();

  // 1. finite points in the region of interest, in the work frame
  pcl::PointCloud<pcl::PointXYZ>::Ptr roi(new pcl::PointCloud<pcl::PointXYZ>);
  roi->reserve(input.size());
  for (const auto& q : input)
  {
    if (!q.allFinite())
      continue;
    ++result.valid_points;
    const float r = q.norm();
    if (r < p.min_range || r > p.max_range)
      continue;
    const Eigen::Vector3f w = to_work * q;
    roi->push_back(pcl::PointXYZ(w.x(), w.y(), w.z()));
  }
  if (roi->size() < 10)
    return result;

  // 2. voxel grid
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  if (p.voxel_size > 0.0f)
  {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(roi);
    grid.setLeafSize(p.voxel_size, p.voxel_size, p.voxel_size);
    grid.filter(*cloud);
  }
  else
  {
    cloud = roi;
  }

  // 3. ground: the plane that defines "up" and the heights
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  float offset = -p.ground_z;  // height = up.p + offset
  bool ground = false;
  if (sensor_to_base && p.ground_method == "height_band")
  {
    ground = true;
  }
  else
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr sample(new pcl::PointCloud<pcl::PointXYZ>);
    const std::size_t step = std::max<std::size_t>(1, cloud->size() / static_cast<std::size_t>(p.ground_sample));
    for (std::size_t i = 0; i < cloud->size(); i += step)
      sample->push_back((*cloud)[i]);
    std::vector<Eigen::Vector3f> axes;
    if (sensor_to_base || p.up_axis == "z")
      axes = { Eigen::Vector3f::UnitZ() };
    else
      axes = { -Eigen::Vector3f::UnitY() };  // an optical frame: y points down
    std::size_t best_inliers = 0;
    for (const auto& axis : axes)
    {
      // The best plane near the axis may be a table or a bench: drop its points and try again,
      // up to three planes; the ground is a plausible plane with (almost) nothing below it.
      pcl::PointCloud<pcl::PointXYZ>::Ptr remaining(new pcl::PointCloud<pcl::PointXYZ>(*sample));
      for (int attempt = 0; attempt < 3 && remaining->size() >= 30; ++attempt)
      {
        pcl::SACSegmentation<pcl::PointXYZ> seg;
        seg.setOptimizeCoefficients(true);
        seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
        seg.setMethodType(pcl::SAC_RANSAC);
        seg.setAxis(axis);
        seg.setEpsAngle(p.ground_max_tilt_deg * static_cast<float>(M_PI) / 180.0f);
        seg.setDistanceThreshold(p.ground_tolerance);
        seg.setMaxIterations(1000);
        seg.setInputCloud(remaining);
        pcl::PointIndices inliers;
        pcl::ModelCoefficients coefficients;
        seg.segment(inliers, coefficients);
        if (coefficients.values.size() != 4 || inliers.indices.size() < std::max<std::size_t>(20, sample->size() / 200))
          break;
        Eigen::Vector3f n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
        float d = coefficients.values[3];
        const float norm = n.norm();
        bool plausible = norm > 1e-6f;
        if (plausible)
        {
          n /= norm;
          d /= norm;
          float sensor_height = n.dot(origin) + d;
          if (sensor_height < 0.0f)
          {
            n = -n;
            d = -d;
            sensor_height = -sensor_height;
          }
          std::size_t below = 0;
          for (const auto& q : *sample)
            below += n.dot(q.getVector3fMap()) + d < -3.0f * p.ground_tolerance ? 1 : 0;
          // the ground is below the sensor, and (almost) nothing is below the ground
          plausible = sensor_height >= 0.05f && sensor_height <= 5.0f && below <= sample->size() / 20;
        }
        if (plausible && inliers.indices.size() > best_inliers)
        {
          best_inliers = inliers.indices.size();
          up = n;
          offset = d;
          ground = true;
          break;
        }
        // drop this plane's points and look for another
        std::vector<char> drop(remaining->size(), 0);
        for (int i : inliers.indices)
          drop[static_cast<std::size_t>(i)] = 1;
        pcl::PointCloud<pcl::PointXYZ>::Ptr next(new pcl::PointCloud<pcl::PointXYZ>);
        for (std::size_t i = 0; i < remaining->size(); ++i)
          if (!drop[i])
            next->push_back((*remaining)[i]);
        remaining = next;
      }
    }
  }
  if (!ground && !sensor_to_base && p.ground_fallback_percentile > 0.0f)
  {
    // No plane found (the floor is a sliver of the view: a person right in front of the camera):
    // take the lowest points along the assumed up axis as the floor, if the sensor then sits at a
    // plausible height above it.
    const Eigen::Vector3f axis = p.up_axis == "z" ? Eigen::Vector3f(Eigen::Vector3f::UnitZ()) : Eigen::Vector3f(-Eigen::Vector3f::UnitY());
    std::vector<float> h;
    h.reserve(cloud->size());
    for (const auto& q : *cloud)
      h.push_back(axis.dot(q.getVector3fMap()));
    if (h.size() >= 100)
    {
      const std::size_t k = static_cast<std::size_t>(p.ground_fallback_percentile / 100.0f * h.size());
      std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(k), h.end());
      const float floor_level = h[k];
      const float sensor_height = axis.dot(origin) - floor_level;
      if (sensor_height >= 0.3f && sensor_height <= 3.0f)
      {
        up = axis;
        offset = -floor_level;
        ground = true;
        result.ground_fallback = true;
      }
    }
  }
  result.ground_found = ground;
  if (!ground)
    return result;
  // the ground in the input frame: height = up.(T q) + offset = (T^-1 ... ) -> n_in = R^T up
  {
    const Eigen::Vector3f n_in = to_work.linear().transpose() * up;
    const float d_in = up.dot(to_work.translation()) + offset;
    result.ground = Eigen::Vector4f(n_in.x(), n_in.y(), n_in.z(), d_in);
  }

  // plane coordinates: forward (the sensor's forward axis projected on the ground), left
  Eigen::Vector3f forward_axis = to_work.linear() * Eigen::Vector3f::UnitX();
  if (!sensor_to_base && p.up_axis == "-y")
    forward_axis = Eigen::Vector3f::UnitZ();  // an optical frame looks along z
  Eigen::Vector3f forward = (forward_axis - up * up.dot(forward_axis)).normalized();
  if (!forward.allFinite())
    forward = up.unitOrthogonal();
  const Eigen::Vector3f left = up.cross(forward);

  // 4. off-ground points below max_height
  pcl::PointCloud<pcl::PointXYZ>::Ptr objects(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<float> heights;
  for (const auto& q : *cloud)
  {
    const float h = up.dot(q.getVector3fMap()) + offset;
    if (h > p.ground_band && h < p.max_height)
    {
      objects->push_back(q);
      heights.push_back(h);
    }
  }
  if (objects->size() < static_cast<std::size_t>(p.min_cluster_points))
  {
    // nothing off the ground: the track coasts
  }

  // 5. clusters
  std::vector<pcl::PointIndices> clusters;
  if (!objects->empty() && p.clustering == "euclidean")
  {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(objects);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(p.cluster_tolerance);
    ec.setMinClusterSize(p.min_cluster_points);
    ec.setMaxClusterSize(p.max_cluster_points);
    ec.setSearchMethod(tree);
    ec.setInputCloud(objects);
    ec.extract(clusters);
  }
  else if (!objects->empty())
  {
    // ground-plane grid: cell of each point, then 8-connected components of occupied cells
    const float cell = p.cluster_tolerance;
    const int half = static_cast<int>(std::ceil(p.max_range / cell)) + 1;
    const int side = 2 * half + 1;
    std::vector<int> cell_of(objects->size());
    std::vector<int> head(static_cast<std::size_t>(side) * side, -1), next(objects->size(), -1);
    for (std::size_t i = 0; i < objects->size(); ++i)
    {
      const Eigen::Vector3f rel = (*objects)[i].getVector3fMap() - origin;
      const int cx = std::clamp(static_cast<int>(std::floor(forward.dot(rel) / cell)) + half, 0, side - 1);
      const int cy = std::clamp(static_cast<int>(std::floor(left.dot(rel) / cell)) + half, 0, side - 1);
      const int c = cy * side + cx;
      cell_of[i] = c;
      next[i] = head[static_cast<std::size_t>(c)];
      head[static_cast<std::size_t>(c)] = static_cast<int>(i);
    }
    std::vector<char> visited(head.size(), 0);
    std::vector<int> stack;
    for (std::size_t i = 0; i < objects->size(); ++i)
    {
      const int start = cell_of[i];
      if (visited[static_cast<std::size_t>(start)])
        continue;
      pcl::PointIndices component;
      visited[static_cast<std::size_t>(start)] = 1;
      stack.assign(1, start);
      while (!stack.empty())
      {
        const int c = stack.back();
        stack.pop_back();
        for (int j = head[static_cast<std::size_t>(c)]; j >= 0; j = next[static_cast<std::size_t>(j)])
          component.indices.push_back(j);
        const int x = c % side, y = c / side;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= side || ny >= side)
              continue;
            const int n = ny * side + nx;
            if (!visited[static_cast<std::size_t>(n)] && head[static_cast<std::size_t>(n)] >= 0)
            {
              visited[static_cast<std::size_t>(n)] = 1;
              stack.push_back(n);
            }
          }
      }
      const int size = static_cast<int>(component.indices.size());
      if (size >= p.min_cluster_points && size <= p.max_cluster_points)
        clusters.push_back(std::move(component));
    }
  }

  // 5b. split clusters of people side by side at their head peaks
  if (p.split_extent > 0.0f)
  {
    std::vector<pcl::PointIndices> split;
    for (auto& idx : clusters)
    {
      // principal axis of the cluster on the ground plane
      Eigen::Vector2f mean = Eigen::Vector2f::Zero();
      std::vector<Eigen::Vector2f> uv;
      uv.reserve(idx.indices.size());
      for (int i : idx.indices)
      {
        const Eigen::Vector3f q = (*objects)[static_cast<std::size_t>(i)].getVector3fMap();
        uv.emplace_back(forward.dot(q), left.dot(q));
        mean += uv.back();
      }
      mean /= static_cast<float>(uv.size());
      Eigen::Matrix2f cov = Eigen::Matrix2f::Zero();
      for (const auto& a : uv)
        cov += (a - mean) * (a - mean).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> es(cov);
      const Eigen::Vector2f axis = es.eigenvectors().col(1);  // largest eigenvalue
      float lo = 1e9f, hi = -1e9f;
      for (const auto& a : uv)
      {
        lo = std::min(lo, axis.dot(a - mean));
        hi = std::max(hi, axis.dot(a - mean));
      }
      if (hi - lo <= p.split_extent)
      {
        split.push_back(std::move(idx));
        continue;
      }
      // height profile: the highest point per 0.1 m bin along the axis
      const float bin = 0.1f;
      const int bins = static_cast<int>(std::ceil((hi - lo) / bin)) + 1;
      std::vector<float> top(static_cast<std::size_t>(bins), -1e9f);
      for (std::size_t k = 0; k < uv.size(); ++k)
      {
        const int b = static_cast<int>((axis.dot(uv[k] - mean) - lo) / bin);
        top[static_cast<std::size_t>(b)] = std::max(top[static_cast<std::size_t>(b)],
                                                    heights[static_cast<std::size_t>(idx.indices[k])]);
      }
      // peaks: local maxima high enough to be heads, far enough apart, with a dip between
      std::vector<int> peaks;
      for (int b = 0; b < bins; ++b)
      {
        const float t = top[static_cast<std::size_t>(b)];
        if (t < p.top_min)
          continue;
        bool is_max = true;
        const int reach = static_cast<int>(std::round(p.split_peak_distance / bin));
        for (int d = -reach; d <= reach && is_max; ++d)
        {
          const int c = b + d;
          if (d != 0 && c >= 0 && c < bins && top[static_cast<std::size_t>(c)] > t)
            is_max = false;
        }
        if (!is_max)
          continue;
        if (!peaks.empty())
        {
          const int prev = peaks.back();
          if ((b - prev) * bin < p.split_peak_distance)
            continue;
          float dip = 1e9f;
          for (int c = prev; c <= b; ++c)
            dip = std::min(dip, top[static_cast<std::size_t>(c)]);
          const float lower_peak = std::min(t, top[static_cast<std::size_t>(prev)]);
          if (lower_peak - dip < p.split_dip)
            continue;
        }
        peaks.push_back(b);
      }
      if (peaks.size() < 2)
      {
        split.push_back(std::move(idx));
        continue;
      }
      // each point goes to the nearest peak along the axis
      std::vector<pcl::PointIndices> parts(peaks.size());
      for (std::size_t k = 0; k < uv.size(); ++k)
      {
        const float s_axis = axis.dot(uv[k] - mean) - lo;
        std::size_t best = 0;
        float best_d = 1e9f;
        for (std::size_t j = 0; j < peaks.size(); ++j)
        {
          const float d = std::fabs(s_axis - (peaks[j] + 0.5f) * bin);
          if (d < best_d)
          {
            best_d = d;
            best = j;
          }
        }
        parts[best].indices.push_back(idx.indices[k]);
      }
      for (auto& part : parts)
        if (static_cast<int>(part.indices.size()) >= p.min_cluster_points)
          split.push_back(std::move(part));
    }
    clusters = std::move(split);
  }

  // 6. features and scores
  const Eigen::Isometry3f to_input = to_work.inverse();
  const float saturation = p.voxel_size > 0.0f ? (1.8f / p.voxel_size) * (0.5f / p.voxel_size) : 1e9f;
  for (const auto& idx : clusters)
  {
    ClusterScore c;
    Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
    float top = -1e9f, bottom = 1e9f;
    for (int i : idx.indices)
    {
      centroid += (*objects)[static_cast<std::size_t>(i)].getVector3fMap();
      top = std::max(top, heights[static_cast<std::size_t>(i)]);
      bottom = std::min(bottom, heights[static_cast<std::size_t>(i)]);
    }
    centroid /= static_cast<float>(idx.indices.size());
    std::vector<Eigen::Vector2f> uv, uv_top, uv_head, uv_shoulders;
    float head_lo = 1e9f, head_hi = -1e9f, shoulders_lo = 1e9f, shoulders_hi = -1e9f;
    std::vector<bool> bins(static_cast<std::size_t>(std::ceil((top - bottom) / p.coverage_bin)) + 1, false);
    for (int i : idx.indices)
    {
      const Eigen::Vector3f q = (*objects)[static_cast<std::size_t>(i)].getVector3fMap();
      const Eigen::Vector2f a(forward.dot(q), left.dot(q));
      uv.push_back(a);
      const float h = heights[static_cast<std::size_t>(i)];
      if (h > top - 0.5f)
        uv_top.push_back(a);
      if (h > top - 0.2f)
      {
        uv_head.push_back(a);
        head_lo = std::min(head_lo, h);
        head_hi = std::max(head_hi, h);
      }
      else if (h > top - 0.5f && h < top - 0.3f)
      {
        uv_shoulders.push_back(a);
        shoulders_lo = std::min(shoulders_lo, h);
        shoulders_hi = std::max(shoulders_hi, h);
      }
      bins[static_cast<std::size_t>((h - bottom) / p.coverage_bin)] = true;
      c.cloud.push_back(to_input * q);
    }
    c.top = top;
    c.bottom = bottom;
    c.extent = principalExtent(uv);
    c.width = principalExtent(uv_top);
    // enough points, over more than one scan line in each band, to see a head narrowing
    if (uv_head.size() >= 5 && uv_shoulders.size() >= 5 && head_hi - head_lo >= 0.05f &&
        shoulders_hi - shoulders_lo >= 0.05f)
    {
      const float shoulders = principalExtent(uv_shoulders);
      c.head_ratio = shoulders > 1e-3f ? principalExtent(uv_head) / shoulders : 1.0f;
    }
    c.points = static_cast<int>(idx.indices.size());
    c.coverage = static_cast<float>(std::count(bins.begin(), bins.end(), true)) / static_cast<float>(bins.size());
    const Eigen::Vector3f rel = centroid - origin;
    c.range = std::hypot(forward.dot(rel), left.dot(rel));
    c.azimuth_deg = std::atan2(left.dot(rel), forward.dot(rel)) * 180.0f / static_cast<float>(M_PI);
    c.in_fov = c.azimuth_deg >= p.fov_min_deg && c.azimuth_deg <= p.fov_max_deg;
    c.expected_points = std::min(saturation, p.density_reference / std::max(c.range * c.range, 0.25f));
    c.centroid = to_input * centroid;
    c.score = personLikeness(c, p);
    result.clusters.push_back(std::move(c));
  }

  // 7. tracking: nearest neighbour with gating around a constant-velocity prediction
  Impl& t = *impl_;
  auto work = [&](const ClusterScore& c) { return Eigen::Vector3f(to_work * c.centroid); };
  auto horizontal = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    const Eigen::Vector3f d = a - b;
    return std::hypot(forward.dot(d), left.dot(d));
  };
  int chosen = -1;
  if (t.has_track)
  {
    const Eigen::Vector3f prediction = t.position + t.velocity;
    float best = p.gate;
    for (std::size_t i = 0; i < result.clusters.size(); ++i)
    {
      if (result.clusters[i].score < p.match_score)
        continue;
      const float d = horizontal(work(result.clusters[i]), prediction);
      if (d <= best)
      {
        best = d;
        chosen = static_cast<int>(i);
      }
    }
    if (chosen >= 0)
    {
      const Eigen::Vector3f now = work(result.clusters[static_cast<std::size_t>(chosen)]);
      t.velocity = 0.5f * (now - t.position) + 0.5f * t.velocity;
      t.position = now;
      t.missed = 0;
    }
    else
    {
      t.position = prediction;
      if (++t.missed > p.lost_clouds)
        reset();
    }
  }
  if (!t.has_track)
  {
    float nearest = 1e9f;
    for (std::size_t i = 0; i < result.clusters.size(); ++i)
    {
      const ClusterScore& c = result.clusters[i];
      if (c.score >= p.start_score && c.in_fov && c.range < nearest)
      {
        nearest = c.range;
        chosen = static_cast<int>(i);
      }
    }
    if (chosen >= 0)
    {
      t.has_track = true;
      t.id = t.next_id++;
      t.position = work(result.clusters[static_cast<std::size_t>(chosen)]);
      t.velocity.setZero();
      t.missed = 0;
    }
  }
  result.track_id = t.has_track ? t.id : 0;
  if (chosen >= 0)
  {
    const ClusterScore& c = result.clusters[static_cast<std::size_t>(chosen)];
    result.detected = true;
    result.score = c.score;
    result.position = c.centroid;
    result.points = c.points;
    result.tracked = chosen;
  }
  else if (t.has_track)
  {
    result.position = to_input * t.position;
  }
  return result;
}

}  // namespace reliability_fusion
