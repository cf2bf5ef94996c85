// Modality 1 from a score CSV (docs/method.md section 7).
#include "reliability_fusion/evaluation/modality1_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <stdexcept>
#include <vector>

#include "reliability_fusion/io/csv.h"

namespace reliability_fusion
{

namespace
{
bool parseSize(const std::string& text, std::size_t& value)
{
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
  {
    return false;
  }
  value = static_cast<std::size_t>(std::strtoull(text.c_str(), nullptr, 10));
  return true;
}

/// The columns frame, detected and score of the header (the first line that is neither empty nor a
/// comment); `header_size` is its number of cells.
struct Columns
{
  std::size_t frame = 0, detected = 0, score = 0, header_size = 0;
};

Columns readHeader(std::istream& in, std::size_t& line_number)
{
  std::string line;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line))
  {
    ++line_number;
    const std::string t = trim(line);
    if (!t.empty() && t[0] != '#')
    {
      header = splitCsv(t);
    }
  }
  if (header.empty())
  {
    throw std::runtime_error("line " + std::to_string(line_number + 1) +
                             ": no header (expected frame,detected,score,x,y,width,height)");
  }
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
    {
      throw std::runtime_error("line " + std::to_string(line_number) + ": the header has no column '" + name +
                               "' (expected frame,detected,score,x,y,width,height)");
    }
    return static_cast<std::size_t>(it - header.begin());
  };
  Columns c;
  c.frame = column("frame");
  c.detected = column("detected");
  c.score = column("score");
  c.header_size = header.size();
  return c;
}

/// One data row: its frame, whether it was detected and its score (0 when not detected).
struct Row
{
  std::size_t frame = 0;
  bool detected = false;
  double score = 0.0;
};

Row parseRow(const std::vector<std::string>& cells, const Columns& c, const std::string& where)
{
  if (cells.size() != c.header_size)
  {
    throw std::runtime_error(where + "expected " + std::to_string(c.header_size) + " columns like the header, found " +
                             std::to_string(cells.size()));
  }
  Row row;
  if (!parseSize(cells[c.frame], row.frame))
  {
    throw std::runtime_error(where + "frame '" + cells[c.frame] + "' is not a non-negative integer");
  }
  const std::string& detected = cells[c.detected];
  if (detected != "0" && detected != "1")
  {
    throw std::runtime_error(where + "detected '" + detected + "' must be 0 or 1");
  }
  row.detected = detected == "1";
  if (row.detected && (!parseDouble(cells[c.score], row.score) || !std::isfinite(row.score)))
  {
    throw std::runtime_error(where + "score '" + cells[c.score] + "' of a detected frame is not a finite number");
  }
  return row;
}
}  // namespace

Modality1Trace readModality1Csv(std::istream& in, std::size_t stable_from, std::size_t frames, std::size_t* ignored)
{
  Modality1Trace trace;
  trace.stable_from = stable_from;
  trace.scores.assign(frames, kMissing);
  std::vector<bool> seen(frames, false);
  std::size_t ignored_rows = 0;
  std::size_t line_number = 0;
  const Columns columns = readHeader(in, line_number);
  std::string line;
  while (std::getline(in, line))
  {
    ++line_number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#')
    {
      continue;
    }
    const std::string where = "line " + std::to_string(line_number) + ": ";
    const Row row = parseRow(splitCsv(t), columns, where);
    if (row.frame >= frames)
    {
      ++ignored_rows;
      continue;
    }
    if (seen[row.frame])
    {
      throw std::runtime_error(where + "frame " + std::to_string(row.frame) + " appears twice");
    }
    seen[row.frame] = true;
    if (row.detected)
    {
      trace.scores[row.frame] = row.score;
    }
  }
  if (ignored)
  {
    *ignored = ignored_rows;
  }
  return trace;
}

Modality1Trace loadModality1Csv(const std::string& path, std::size_t stable_from, std::size_t* ignored)
{
  std::ifstream file(path);
  if (!file)
  {
    throw std::runtime_error("cannot open '" + path + "'");
  }
  try
  {
    Modality1Trace t = readModality1Csv(file, stable_from, kExperimentFrames, ignored);
    t.source = path;
    return t;
  }
  catch (const std::runtime_error& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace reliability_fusion
