// The `replay` tool: per-frame score CSV in, fused result CSV out, on the fusion core with the
// row stamps as its clock. ROS-free.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "reliability_fusion/fusion/fusion_parameters.h"

namespace reliability_fusion
{

/// Most modalities (columns after the stamp) a replay CSV may have.
constexpr std::size_t kMaxReplayModalities = 256;

/// Command-line options of `replay`.
struct ReplayOptions
{
  FusionParameters parameters;  ///< thesis defaults unless --mode robot
  std::string input;            ///< empty or "-": standard input
  bool help = false;
};

/// Parses `replay [options] [IN.csv]`. Throws std::invalid_argument with a one-line message on
/// an unknown option, a missing or unparsable value, or an out-of-range parameter.
ReplayOptions parseReplayArguments(const std::vector<std::string>& args);

/// The usage text printed by --help.
std::string replayUsage();

/// Counts reported in the stderr summary.
struct ReplaySummary
{
  std::size_t rows = 0;
  std::vector<std::string> names;
  std::vector<std::size_t> rejected;      ///< per modality: NaN, infinite or unparsable cells
  std::vector<std::size_t> clamped;       ///< per modality: values outside [0, 1]
  std::vector<std::size_t> not_detected;  ///< per modality: '-' cells
  std::size_t time_jumps = 0;             ///< rows whose stamp went backwards (everything reset)
};

/// Reads the CSV from `in`, writes the fused CSV to `out`. Throws std::runtime_error with
/// "line N: ..." on malformed input (nothing more is written after the error).
ReplaySummary runReplay(std::istream& in, std::ostream& out, const FusionParameters& parameters);

/// Formats a number as replay prints it (15 significant digits; empty for NaN).
std::string formatNumber(double value);

/// The `replay` program: returns the exit status (0 ok, 2 bad usage or malformed input).
int replayMain(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace reliability_fusion
