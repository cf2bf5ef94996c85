// The leg model's defaults, checks and file reading (segment_features.h).
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "reliability_fusion/io/csv.h"
#include "reliability_fusion/common/parameter_error.h"
#include "reliability_fusion/laser/leg_model_defaults.h"
#include "reliability_fusion/laser/segment_features.h"

namespace reliability_fusion
{

namespace
{
void checkList(const char* name, const std::vector<float>& w, std::size_t size)
{
  if (w.size() != size)
    throw std::invalid_argument(parameterError(name, "a list of " + std::to_string(w.size()) + " numbers",
                                               "a list of " + std::to_string(size) + " numbers"));
  for (float v : w)
    if (!std::isfinite(v) || std::fabs(v) > 1e4f)
      throw std::invalid_argument(parameterError(name, v, "a list of finite numbers in [-1e4, 1e4]"));
}

template <std::size_t N>
std::vector<float> list(const float (&a)[N])
{
  return std::vector<float>(a, a + N);
}

// "[1, -2.5, 3e-2]" -> numbers; false when it is not such a list.
bool parseList(std::string text, std::vector<float>& out)
{
  text = trim(text);
  if (text.size() < 2 || text.front() != '[' || text.back() != ']')
    return false;
  out.clear();
  const std::string inner = trim(text.substr(1, text.size() - 2));
  if (inner.empty())
    return true;
  for (const auto& cell : splitCsv(inner))
  {
    double v = 0.0;
    if (!parseDouble(cell, v))
      return false;
    out.push_back(static_cast<float>(v));
  }
  return true;
}
}  // namespace

void LegModel::validate() const
{
  checkList("leg_weights", leg_weights, kLegTerms);
  checkList("pair_weights", pair_weights, 5);
  checkList("single_weights", single_weights, 2);
  checkList("track_weights", track_weights, 4);
}

LegModel defaultLegModel()
{
  LegModel m;
  m.leg_weights = list(leg_model_defaults::kLegWeights);
  m.pair_weights = list(leg_model_defaults::kPairWeights);
  m.single_weights = list(leg_model_defaults::kSingleWeights);
  m.track_weights = list(leg_model_defaults::kTrackWeights);
  return m;
}

LegModel readLegModel(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read the leg model '" + path + "'");
  LegModel m;
  const char* keys[] = { "leg_weights", "pair_weights", "single_weights", "track_weights" };
  std::vector<float>* lists[] = { &m.leg_weights, &m.pair_weights, &m.single_weights, &m.track_weights };
  bool found[] = { false, false, false, false };
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
      line.resize(hash);
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos)
      continue;
    const std::string key = trim(line.substr(0, colon));
    for (int k = 0; k < 4; ++k)
    {
      if (key != keys[k])
        continue;
      if (!parseList(line.substr(colon + 1), *lists[k]))
        throw std::runtime_error("leg model '" + path + "' line " + std::to_string(number) + ": " + key +
                                 " is not a [list] of numbers on one line");
      found[k] = true;
    }
  }
  for (int k = 0; k < 4; ++k)
    if (!found[k])
      throw std::runtime_error("leg model '" + path + "' has no " + keys[k]);
  try
  {
    m.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error("leg model '" + path + "': " + e.what());
  }
  return m;
}

}  // namespace reliability_fusion
