#include "reliability_fusion/csv.h"

#include <cstdlib>
#include <sstream>

namespace reliability_fusion
{

std::string trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
  {
    return "";
  }
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ','))
  {
    cells.push_back(trim(cell));
  }
  if (line.empty() || line.back() == ',')
  {
    cells.emplace_back();  // getline drops a trailing empty cell
  }
  return cells;
}

bool parseDouble(const std::string& text, double& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

}  // namespace reliability_fusion
