#include "reliability_fusion/io/csv.h"

#include <cstdlib>
#include <istream>
#include <sstream>
#include <stdexcept>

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

bool readLine(std::istream& in, std::string& line)
{
  line.clear();
  std::istream::int_type c = in.get();
  if (c == std::istream::traits_type::eof())
  {
    return false;
  }
  for (; c != std::istream::traits_type::eof(); c = in.get())
  {
    if (c == '\n')
    {
      break;
    }
    if (c == '\r')
    {
      if (in.peek() == '\n')
      {
        in.get();
      }
      break;
    }
    if (line.size() >= kMaxLineLength)
    {
      throw std::runtime_error("a line is longer than 1 MiB");
    }
    line.push_back(static_cast<char>(c));
  }
  return true;
}

bool readCsvRow(std::istream& in, std::size_t& line_number, std::vector<std::string>& cells)
{
  std::string line;
  while (readLine(in, line))
  {
    ++line_number;
    const std::string t = trim(line);
    if (!t.empty() && t[0] != '#')
    {
      cells = splitCsv(t);
      return true;
    }
  }
  return false;
}

}  // namespace reliability_fusion
