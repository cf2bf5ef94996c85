#include "reliability_fusion/laser/background_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "reliability_fusion/common/parameter_error.h"

namespace reliability_fusion
{

void BackgroundParameters::validate() const
{
  if (!(cell >= 0.02f && cell <= 1.0f))
    throw std::invalid_argument(parameterError("background_cell", cell, "in [0.02, 1] m"));
  if (!(time_constant > 0.0f && time_constant <= 3600.0f))
    throw std::invalid_argument(parameterError("background_time", time_constant, "in (0, 3600] s"));
  if (max_cells < 1000 || max_cells > 100000000)
    throw std::invalid_argument(
        parameterError("background max_cells", std::to_string(max_cells), "an integer in [1000, 1e8]"));
}

BackgroundMap::BackgroundMap(const BackgroundParameters& parameters) : p_(parameters)
{
  p_.validate();
}

void BackgroundMap::reset()
{
  cells_.clear();
  has_stamp_ = false;
}

float BackgroundMap::share(float faded_value, double stamp) const
{
  // the rate a cell hit in every scan the map has had would have at `stamp`: what the others are
  // measured against (the map's first scan counted as 0.1 s)
  if (!has_stamp_)
    return 0.0f;
  const double age = last_stamp_ - first_stamp_ + 0.1;
  const double all_along = (1.0 - std::exp(-age / p_.time_constant)) *
                           std::exp(-std::max(0.0, stamp - last_stamp_) / p_.time_constant);
  return std::min(0.999f, static_cast<float>(faded_value / all_along));
}

bool BackgroundMap::cellOf(float v, long& index) const
{
  if (!(std::fabs(v) <= 1e6f))
    return false;
  index = std::lround(v / p_.cell);
  return true;
}

float BackgroundMap::faded(const Cell& c, double stamp) const
{
  return c.value * static_cast<float>(std::exp(-std::max(0.0, stamp - c.stamp) / p_.time_constant));
}

void BackgroundMap::add(const std::vector<Eigen::Vector2f>& returns, double stamp)
{
  if (has_stamp_ && stamp < last_stamp_)
    reset();
  if (!has_stamp_)
    first_stamp_ = stamp;
  // the weight of one scan: the share of the time constant since the last scan (the first scan,
  // or one after a long gap, counts as a typical 0.1 s)
  const double dt = has_stamp_ && stamp - last_stamp_ > 0.0 && stamp - last_stamp_ < 1.0 ? stamp - last_stamp_ : 0.1;
  const float gain = static_cast<float>(1.0 - std::exp(-dt / p_.time_constant));
  for (const Eigen::Vector2f& q : returns)
  {
    long ix = 0, iy = 0;
    if (!cellOf(q.x(), ix) || !cellOf(q.y(), iy))
      continue;
    Cell& c = cells_[key(ix, iy)];
    if (c.stamp == stamp && c.value > 0.0f)
      continue;  // hit already in this scan
    c.value = std::min(0.999f, faded(c, stamp) + gain);  // the faded rate plus this scan's hit
    c.stamp = stamp;
  }
  has_stamp_ = true;
  last_stamp_ = stamp;
  if (cells_.size() > p_.max_cells)
    prune(stamp);
}

void BackgroundMap::prune(double stamp)
{
  // the most faded first, until a quarter of the room is free again
  std::vector<std::pair<float, std::uint64_t>> order;
  order.reserve(cells_.size());
  for (const auto& [k, c] : cells_)
    order.emplace_back(faded(c, stamp), k);
  const std::size_t drop = cells_.size() - p_.max_cells * 3 / 4;
  std::nth_element(order.begin(), order.begin() + static_cast<long>(drop), order.end());
  for (std::size_t i = 0; i < drop; ++i)
    cells_.erase(order[i].second);
}

float BackgroundMap::level(const Eigen::Vector2f& point, double stamp) const
{
  long ix = 0, iy = 0;
  if (!cellOf(point.x(), ix) || !cellOf(point.y(), iy))
    return 0.0f;
  float best = 0.0f;
  for (long dx = -1; dx <= 1; ++dx)
    for (long dy = -1; dy <= 1; ++dy)
    {
      const auto it = cells_.find(key(ix + dx, iy + dy));
      if (it != cells_.end())
        best = std::max(best, faded(it->second, stamp));
    }
  return share(best, stamp);
}

}  // namespace reliability_fusion
