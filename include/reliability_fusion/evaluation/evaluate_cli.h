// The command line of `evaluate` (src/tools/evaluate_main.cpp): options, usage and the program.
// ROS-free: standard library only.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "reliability_fusion/evaluation/experiment.h"

namespace reliability_fusion
{

/// Parses `evaluate [options]`; std::invalid_argument with a one-line message on a bad option.
EvaluationOptions parseEvaluateArguments(const std::vector<std::string>& args);
std::string evaluateUsage();
/// The `evaluate` program: returns the exit status (0 ok, 2 bad usage or input, with "evaluate:
/// MESSAGE" on `err`).
int evaluateMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace reliability_fusion
