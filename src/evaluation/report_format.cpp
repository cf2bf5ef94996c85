// Formatting shared by the report writers.
#include "report_format.h"

#include <cstdio>
#include <ostream>

namespace reliability_fusion
{
namespace report
{

const char* const kMetricNames[4] = { "Acc", "Prec", "Rec", "Spec" };
const char* const kMethodNames[3] = { "Ours", "Average", "Max" };

std::string number(double v, int decimals)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

std::string shortNumber(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

std::string m2(double v)
{
  return number(v, 2);
}

std::array<double, 4> asArray(const Metrics& m)
{
  return { m.accuracy, m.precision, m.recall, m.specificity };
}

std::string meanStd(const Summary& s, std::size_t metric)
{
  return number(asArray(s.mean)[metric], 2) + "±" + number(asArray(s.std)[metric], 2);
}

std::string priorText(double mean, double std)
{
  return number(mean, 1) + ", " + number(std, 2);
}

std::string seedsText(std::size_t seeds, std::uint64_t first_seed)
{
  return std::to_string(seeds) + " (" + std::to_string(first_seed) + "-" + std::to_string(first_seed + seeds - 1) + ")";
}

void begin(std::ostream& out, const char* name)
{
  out << "<!-- begin " << name << " -->\n";
}

void end(std::ostream& out, const char* name)
{
  out << "<!-- end " << name << " -->\n\n";
}

std::size_t truthPositives(const ThesisRow& r, std::size_t stable_from)
{
  return countTrue(groundTruth(r.condition, r.threshold, stable_from));
}

const ConfigurationResult* resultOf(const Evaluation& ev, const ThesisRow& r)
{
  const std::size_t i = r.readable ? ev.find(configurationOf(r)) : ev.results.size();
  return i == ev.results.size() ? nullptr : &ev.results[i];
}

}  // namespace report
}  // namespace reliability_fusion
