// Small CSV helpers shared by replay, evaluate and the offline tools. ROS-free.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace reliability_fusion
{

/// The text without leading and trailing spaces, tabs and line ends.
std::string trim(const std::string& s);
/// The cells of one CSV line, trimmed; a trailing comma (or an empty line) gives an empty last cell.
std::vector<std::string> splitCsv(const std::string& line);
/// Parses a whole cell as a double; false when it is empty or anything is left over.
bool parseDouble(const std::string& text, double& value);

/// Longest line the readers accept (1 MiB).
constexpr std::size_t kMaxLineLength = 1 << 20;
/// Reads one line ending in LF, CR LF or a lone CR (the end is not stored). False at the end of the
/// input. Throws std::runtime_error on a line longer than kMaxLineLength.
bool readLine(std::istream& in, std::string& line);
/// Reads the next row that is neither blank nor a comment (first non-blank character '#') and splits
/// it (splitCsv); `line_number` counts every line read. False at the end of the input.
bool readCsvRow(std::istream& in, std::size_t& line_number, std::vector<std::string>& cells);

}  // namespace reliability_fusion
