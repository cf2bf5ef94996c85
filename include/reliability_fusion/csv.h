// Small CSV helpers shared by replay and evaluate. ROS-free.
#pragma once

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

}  // namespace reliability_fusion
