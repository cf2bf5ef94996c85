// The command line of the package's offline tools (replay, evaluate, score_video, score_clouds,
// score_scans, make_demo_bag): `--name VALUE` or `--name=VALUE`, flags, positional arguments, and
// one top-level guard that turns every exception into "TOOL: message" and exit status 2.
// ROS-free: standard library only.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace reliability_fusion
{

class CommandLine
{
public:
  /// Parses `args` (without the program name). `with_value`: options that take a value; `flags`:
  /// options without one (--help and -h are always flags). Throws std::invalid_argument with a
  /// one-line message on an unknown option or a missing value.
  CommandLine(const std::vector<std::string>& args, const std::set<std::string>& with_value,
              const std::set<std::string>& flags = {});

  bool help() const { return help_; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  /// The last value given for `name`, if any.
  std::optional<std::string> value(const std::string& name) const;
  /// Every (option, value) in the order given.
  const std::vector<std::pair<std::string, std::string>>& options() const { return options_; }
  const std::vector<std::string>& positionals() const { return positionals_; }

  /// Typed values: `fallback` when the option is absent; std::invalid_argument naming the option
  /// when the text is not a finite number / a non-negative integer.
  double number(const std::string& name, double fallback) const;
  std::size_t count(const std::string& name, std::size_t fallback) const;

private:
  bool help_ = false;
  std::set<std::string> flags_;
  std::vector<std::pair<std::string, std::string>> options_;
  std::vector<std::string> positionals_;
};

/// "option NAME: 'TEXT' is not a finite number" unless TEXT is one.
double optionNumber(const std::string& name, const std::string& text);
/// "option NAME: 'TEXT' is not a non-negative integer" unless TEXT is one (<= 2^53).
std::size_t optionCount(const std::string& name, const std::string& text);

/// Throws std::runtime_error "'PATH': ..." unless PATH names an existing regular file (not a
/// directory, a device or a FIFO, which would make a reader hang or loop).
void requireRegularFile(const std::string& path);

/// Runs `body` and returns its exit status; any exception becomes "TOOL: what" on `err` and 2.
int guardedMain(const std::string& tool, std::ostream& err, const std::function<int()>& body);

}  // namespace reliability_fusion
