#include "reliability_fusion/cloud/cloud_parameters.h"

#include <cmath>
#include <stdexcept>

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
  if (!(ground_cell >= 0.0f && ground_cell <= 10.0f))
    throw std::invalid_argument(parameterError("ground_cell", ground_cell, "in [0, 10] m (0: the plane alone)"));
  positive("ground_max_step", ground_max_step);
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
  positive("visible_min", visible_min);
  if (!(torso_min >= 0.0f && torso_min < 2.0f))
    throw std::invalid_argument(parameterError("torso_min", torso_min, "in [0, 2) m"));
  for (float w : { weight_top, weight_bottom, weight_width, weight_extent, weight_density, weight_coverage, weight_head,
                  weight_support, weight_visible, weight_torso })
    if (!(w >= 0.0f) || !std::isfinite(w))
      throw std::invalid_argument(parameterError("weight_*", w, ">= 0"));
  if (weight_top + weight_bottom + weight_width + weight_extent + weight_density + weight_coverage + weight_head +
          weight_support + weight_visible + weight_torso <= 0.0f)
    throw std::invalid_argument(parameterError("weight_*", 0.0, "not all 0"));
  if (!(fov_min_deg >= -180.0f && fov_max_deg <= 180.0f && fov_min_deg < fov_max_deg))
    throw std::invalid_argument(parameterError("fov_min_deg", fov_min_deg, "in [-180, fov_max_deg) with fov_max_deg <= 180"));
  if (!std::isfinite(calibration_offset))
    throw std::invalid_argument(parameterError("calibration_offset", calibration_offset, "finite"));
  positive("calibration_slope", calibration_slope);
  if (!(start_score >= 0.0f && start_score <= 1.0f))
    throw std::invalid_argument(parameterError("start_score", start_score, "in [0, 1]"));
  if (!(match_score >= 0.0f && match_score <= 1.0f))
    throw std::invalid_argument(parameterError("match_score", match_score, "in [0, 1]"));
  positive("gate", gate);
  if (!(start_gate >= 0.0f && start_gate <= 10.0f))
    throw std::invalid_argument(parameterError("start_gate", start_gate, "in [0, 10] m (below gate: gate)"));
  if (switch_clouds < 1)
    throw std::invalid_argument(parameterError("switch_clouds", std::to_string(switch_clouds), "an integer >= 1"));
  if (!(switch_margin >= 0.0f) || !std::isfinite(switch_margin))
    throw std::invalid_argument(parameterError("switch_margin", switch_margin, "finite and >= 0"));
  if (lost_clouds < 0)
    throw std::invalid_argument(parameterError("lost_clouds", std::to_string(lost_clouds), "an integer >= 0"));
}

CloudParameterFields cloudParameterFields(CloudScorerParameters& p)
{
  CloudParameterFields f;
  f.numbers = { { "min_range", &p.min_range }, { "max_range", &p.max_range }, { "max_height", &p.max_height },
                { "voxel_size", &p.voxel_size }, { "ground_band", &p.ground_band }, { "ground_z", &p.ground_z },
                { "ground_tolerance", &p.ground_tolerance }, { "ground_max_tilt_deg", &p.ground_max_tilt_deg },
                { "ground_fallback_percentile", &p.ground_fallback_percentile }, { "ground_cell", &p.ground_cell },
                { "ground_max_step", &p.ground_max_step }, { "cluster_tolerance", &p.cluster_tolerance },
                { "split_extent", &p.split_extent }, { "split_peak_distance", &p.split_peak_distance },
                { "split_dip", &p.split_dip }, { "top_min", &p.top_min }, { "top_max", &p.top_max },
                { "bottom_max", &p.bottom_max }, { "width_min", &p.width_min }, { "width_max", &p.width_max },
                { "head_ratio_max", &p.head_ratio_max }, { "extent_max", &p.extent_max }, { "soft", &p.soft },
                { "density_reference", &p.density_reference }, { "coverage_bin", &p.coverage_bin },
                { "support_points", &p.support_points }, { "weight_top", &p.weight_top },
                { "weight_bottom", &p.weight_bottom }, { "weight_width", &p.weight_width },
                { "weight_extent", &p.weight_extent }, { "weight_density", &p.weight_density },
                { "weight_coverage", &p.weight_coverage }, { "weight_head", &p.weight_head },
                { "weight_support", &p.weight_support }, { "weight_visible", &p.weight_visible },
                { "weight_torso", &p.weight_torso }, { "torso_min", &p.torso_min }, { "visible_min", &p.visible_min },
                { "fov_min_deg", &p.fov_min_deg }, { "fov_max_deg", &p.fov_max_deg },
                { "calibration_offset", &p.calibration_offset }, { "calibration_slope", &p.calibration_slope },
                { "start_score", &p.start_score }, { "gate", &p.gate }, { "start_gate", &p.start_gate },
                { "match_score", &p.match_score },
                { "switch_margin", &p.switch_margin } };
  f.integers = { { "ground_sample", &p.ground_sample }, { "min_cluster_points", &p.min_cluster_points },
                 { "max_cluster_points", &p.max_cluster_points }, { "lost_clouds", &p.lost_clouds },
                 { "switch_clouds", &p.switch_clouds } };
  f.words = { { "ground_method", &p.ground_method }, { "clustering", &p.clustering } };
  return f;
}

}  // namespace reliability_fusion
