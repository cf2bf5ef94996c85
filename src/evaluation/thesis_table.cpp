// The thesis' Table 2 and the comparisons of its text, read from the package's data files
// (docs/method.md section 7).
#include "reliability_fusion/evaluation/thesis_table.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <map>
#include <stdexcept>

#include "reliability_fusion/evaluation/metrics.h"
#include "reliability_fusion/fusion/fusion_parameters.h"
#include "reliability_fusion/io/csv.h"

#ifndef RF_SOURCE_DATA_DIR
#define RF_SOURCE_DATA_DIR "data"
#endif
#ifndef RF_INSTALL_DATA_DIR
#define RF_INSTALL_DATA_DIR RF_SOURCE_DATA_DIR
#endif

namespace reliability_fusion
{

namespace
{
/// The cells of one CSV line with RFC 4180 quoting ("a, b" is one cell, "" inside quotes is a quote);
/// unquoted cells are trimmed.
std::vector<std::string> splitQuoted(const std::string& line)
{
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i)
  {
    const char c = line[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        cell += line[++i];
      else if (c == '"')
        quoted = false;
      else
        cell += c;
    }
    else if (c == '"' && trim(cell).empty())
    {
      quoted = was_quoted = true;
      cell.clear();
    }
    else if (c == ',')
    {
      cells.push_back(was_quoted ? cell : trim(cell));
      cell.clear();
      was_quoted = false;
    }
    else if (!was_quoted || c != ' ')
    {
      cell += c;
    }
  }
  if (quoted)
  {
    throw std::runtime_error("a quoted cell is not closed");
  }
  cells.push_back(was_quoted ? cell : trim(cell));
  return cells;
}

/// The data lines of a CSV file as column name -> cell, with their line numbers.
struct Record
{
  std::size_t line = 0;
  std::map<std::string, std::string> cells;
  const std::string& at(const std::string& name) const { return cells.at(name); }
  std::string where() const { return "line " + std::to_string(line) + ": "; }
};

std::vector<Record> readRecords(std::istream& in, const std::vector<std::string>& required)
{
  std::vector<std::string> header;
  std::vector<Record> records;
  std::string line;
  std::size_t number = 0;
  while (readLine(in, line))
  {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#')
      continue;
    std::vector<std::string> cells;
    try
    {
      cells = splitQuoted(t);
    }
    catch (const std::runtime_error& e)
    {
      throw std::runtime_error("line " + std::to_string(number) + ": " + e.what());
    }
    if (header.empty())
    {
      header = cells;
      for (const std::string& name : required)
      {
        if (std::find(header.begin(), header.end(), name) == header.end())
          throw std::runtime_error("line " + std::to_string(number) + ": the header has no column '" + name + "'");
      }
      continue;
    }
    if (cells.size() != header.size())
    {
      throw std::runtime_error("line " + std::to_string(number) + ": expected " + std::to_string(header.size()) +
                               " columns like the header, found " + std::to_string(cells.size()));
    }
    Record r;
    r.line = number;
    for (std::size_t i = 0; i < header.size(); ++i)
      r.cells[header[i]] = cells[i];
    records.push_back(r);
  }
  if (header.empty())
  {
    throw std::runtime_error("line " + std::to_string(number + 1) + ": no header");
  }
  return records;
}

/// A number in [low, high]; NaN for an empty cell when `optional`.
double numberIn(const Record& r, const std::string& name, double low, double high, const char* range,
                bool optional = false)
{
  const std::string& text = r.at(name);
  if (optional && text.empty())
    return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  if (!parseDouble(text, v) || !(v >= low && v <= high))
  {
    throw std::runtime_error(r.where() + name + " '" + text + "' is not a number in " + range);
  }
  return v;
}

std::size_t integerIn(const Record& r, const std::string& name, std::size_t low, std::size_t high)
{
  const std::string& text = r.at(name);
  const bool digits = !text.empty() && text.size() < 10 && text.find_first_not_of("0123456789") == std::string::npos;
  const std::size_t v = digits ? static_cast<std::size_t>(std::strtoul(text.c_str(), nullptr, 10)) : 0;
  if (!digits || v < low || v > high)
  {
    throw std::runtime_error(r.where() + name + " '" + text + "' is not an integer in [" + std::to_string(low) + ", " +
                             std::to_string(high) + "]");
  }
  return v;
}

Condition conditionOf(const Record& r, int pattern, const std::string& means, const std::string& stds)
{
  Condition c{ pattern, r.at(means), r.at(stds) };
  try
  {
    validateCondition(c);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(r.where() + e.what());
  }
  return c;
}

/// The garbled cells "ours_acc=06.0;max_prec=92.0" into the row's cells.
void readGarbled(const Record& r, ThesisRow& row)
{
  const std::string& text = r.at("garbled");
  std::size_t start = 0;
  while (start < text.size())
  {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string item = trim(text.substr(start, end - start));
    const std::size_t eq = item.find('=');
    const auto& names = thesisCellNames();
    const auto it = std::find(names.begin(), names.end(), item.substr(0, eq == std::string::npos ? 0 : eq));
    if (eq == std::string::npos || eq + 1 == item.size() || it == names.end())
    {
      throw std::runtime_error(r.where() + "garbled '" + item + "' is not CELL=TEXT with a cell name such as ours_acc");
    }
    row.cells[static_cast<std::size_t>(it - names.begin())].raw = item.substr(eq + 1);
    start = end + 1;
  }
}

ThesisRow thesisRowOf(const Record& r)
{
  ThesisRow row;
  row.number = static_cast<int>(integerIn(r, "row", 1, 1000));
  const std::string& pattern = r.at("pattern");
  row.readable = pattern != "?";
  if (row.readable)
  {
    row.condition = conditionOf(r, static_cast<int>(integerIn(r, "pattern", 1, 2)), "mu_s", "sigma_s");
  }
  else
  {
    row.condition = conditionOf(r, 1, "sigma_s", "sigma_s");  // sigma_s must be readable
    row.condition.pattern = 0;
    row.condition.means.clear();
  }
  row.threshold = numberIn(r, "theta", 0.0, 1.0, "[0, 1]");
  row.prior_mean = numberIn(r, "prior_mean", 0.0, 1.0, "[0, 1]");
  row.prior_std = numberIn(r, "prior_std", 1e-6, 10.0, "[1e-6, 10]");
  row.window = integerIn(r, "window", 2, kMaxWindow);
  row.raw_means = r.at("raw_mu_s");
  row.raw_window = r.at("raw_window");
  row.reading = r.at("reading");
  for (std::size_t i = 0; i < kThesisCells; ++i)
  {
    row.cells[i].value = numberIn(r, thesisCellNames()[i], 0.0, 1.0, "[0, 1]");
  }
  readGarbled(r, row);
  return row;
}
}  // namespace

const std::array<const char*, kThesisCells>& thesisCellNames()
{
  static const std::array<const char*, kThesisCells> names = {
    "ours_acc",    "ours_prec",    "ours_rec",    "ours_spec", "average_acc", "average_prec",
    "average_rec", "average_spec", "max_acc",     "max_prec",  "max_rec",     "max_spec"
  };
  return names;
}

ThesisTable readThesisTable(std::istream& in)
{
  std::vector<std::string> required = { "row",      "pattern",  "mu_s",       "sigma_s", "theta",   "prior_mean",
                                        "prior_std", "window",  "raw_mu_s",   "raw_window", "garbled", "reading" };
  required.insert(required.end(), thesisCellNames().begin(), thesisCellNames().end());
  ThesisTable table;
  for (const Record& r : readRecords(in, required))
  {
    table.push_back(thesisRowOf(r));
    if (table.size() > 1 && table.back().number <= table[table.size() - 2].number)
    {
      throw std::runtime_error(r.where() + "row " + r.at("row") + " does not follow row " +
                               std::to_string(table[table.size() - 2].number) + " (rows top to bottom)");
    }
  }
  return table;
}

namespace
{
ClaimRule ruleOf(const Record& r)
{
  const std::string& text = r.at("rule");
  if (text == "recall_falls_precision_kept")
    return ClaimRule::RecallFallsPrecisionKept;
  if (text == "recall_rises_specificity_kept")
    return ClaimRule::RecallRisesSpecificityKept;
  if (text == "recall_falls_specificity_rises")
    return ClaimRule::RecallFallsSpecificityRises;
  throw std::runtime_error(r.where() + "rule '" + text +
                           "' is not recall_falls_precision_kept, recall_rises_specificity_kept or "
                           "recall_falls_specificity_rises");
}

ThesisClaim thesisClaimOf(const Record& r)
{
  ThesisClaim c;
  c.claim = r.at("claim");
  if (c.claim.empty())
    throw std::runtime_error(r.where() + "claim is empty");
  c.pattern = static_cast<int>(integerIn(r, "pattern", 1, 2));
  c.window = integerIn(r, "window", 2, kMaxWindow);
  c.prior_mean = numberIn(r, "prior_mean", 0.0, 1.0, "[0, 1]");
  c.prior_std = numberIn(r, "prior_std", 1e-6, 10.0, "[1e-6, 10]");
  c.a = conditionOf(r, c.pattern, "mu_s_a", "sigma_s_a");
  c.b = conditionOf(r, c.pattern, "mu_s_b", "sigma_s_b");
  c.threshold_a = numberIn(r, "theta_a", 0.0, 1.0, "[0, 1]");
  c.threshold_b = numberIn(r, "theta_b", 0.0, 1.0, "[0, 1]");
  c.rule = ruleOf(r);
  const char* metrics[3] = { "precision", "recall", "specificity" };
  for (std::size_t i = 0; i < 3; ++i)
  {
    c.quoted_a[i] = numberIn(r, std::string(metrics[i]) + "_a", 0.0, 1.0, "[0, 1] or empty", true);
    c.quoted_b[i] = numberIn(r, std::string(metrics[i]) + "_b", 0.0, 1.0, "[0, 1] or empty", true);
    if (std::isnan(c.quoted_a[i]) != std::isnan(c.quoted_b[i]))
      throw std::runtime_error(r.where() + metrics[i] + "_a and " + metrics[i] + "_b must both be given or both empty");
  }
  return c;
}

template <typename T>
T readFile(const std::string& path, T (*reader)(std::istream&))
{
  std::ifstream file(path);
  if (!file)
  {
    throw std::runtime_error("cannot open '" + path + "' (the thesis' data; see --data-dir)");
  }
  try
  {
    return reader(file);
  }
  catch (const std::runtime_error& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
}

bool readable(const std::string& path)
{
  std::ifstream f(path);
  return static_cast<bool>(f);
}
}  // namespace

std::vector<ThesisClaim> readThesisClaims(std::istream& in)
{
  const std::vector<std::string> required = { "claim",   "pattern",     "window",    "prior_mean",  "prior_std",
                                              "mu_s_a",  "sigma_s_a",   "theta_a",   "mu_s_b",      "sigma_s_b",
                                              "theta_b", "rule",        "precision_a", "precision_b", "recall_a",
                                              "recall_b", "specificity_a", "specificity_b" };
  std::vector<ThesisClaim> claims;
  for (const Record& r : readRecords(in, required))
  {
    claims.push_back(thesisClaimOf(r));
  }
  return claims;
}

ThesisData loadThesisData(const std::string& directory)
{
  ThesisData data;
  data.directory = directory;
  data.table = readFile<ThesisTable>(directory + "/thesis_table2.csv", &readThesisTable);
  data.claims = readFile<std::vector<ThesisClaim>>(directory + "/thesis_claims.csv", &readThesisClaims);
  return data;
}

std::string defaultDataDirectory()
{
  const std::string source = RF_SOURCE_DATA_DIR;
  if (readable(source + "/thesis_table2.csv"))
  {
    return source;
  }
  return RF_INSTALL_DATA_DIR;
}

ConsistencyCheck checkConsistency(const std::array<double, 4>& printed, std::size_t frames,
                                  std::size_t truth_positives, double tolerance)
{
  ConsistencyCheck check;
  auto close = [&](std::size_t num, std::size_t den, double value) {
    return std::fabs(ratioOrZero(num, den) - value) <= tolerance;
  };
  for (std::size_t positives = 0; positives <= frames; ++positives)
  {
    const std::size_t negatives = frames - positives;
    bool found = false;
    for (std::size_t tp = 0; tp <= positives && !found; ++tp)
    {
      if (!close(tp, positives, printed[2]))
      {
        continue;
      }
      for (std::size_t tn = 0; tn <= negatives && !found; ++tn)
      {
        const std::size_t fp = negatives - tn;
        found = close(tn, negatives, printed[3]) && close(tp + tn, frames, printed[0]) && close(tp, tp + fp, printed[1]);
      }
    }
    if (found)
    {
      if (!check.consistent)
      {
        check.min_positives = positives;
      }
      check.consistent = true;
      check.max_positives = positives;
      if (positives == truth_positives)
      {
        check.consistent_with_truth = true;
      }
    }
  }
  return check;
}

}  // namespace reliability_fusion
