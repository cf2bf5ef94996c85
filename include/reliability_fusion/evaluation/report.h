// The evaluation's outputs (docs/evaluation.md is generated from them by scripts/evaluate-report):
// Markdown sections, one long-format CSV, per-frame traces of the first seed and the scenario suite's
// steps of one seed. ROS-free: standard library only.
#pragma once

#include <iosfwd>
#include <string>

#include "reliability_fusion/evaluation/experiment.h"

namespace reliability_fusion
{

/// Markdown on `out`: sections delimited by "<!-- begin NAME -->" / "<!-- end NAME -->" with NAME
/// configuration, thesis_reading, table2, table2_q, claims, sweep, grid (the thesis' experiment),
/// robot_configuration, robot_table2, robot_grid (the robot mode on it) and, when the scenario suite
/// ran, scenario_configuration and scenarios_N for each noise variant N = 0, 1, ...
void writeMarkdown(const Evaluation& evaluation, std::ostream& out);
/// One CSV with every result of the thesis' experiment (long format, one row per configuration and
/// method: fused per q, average, max, robot).
void writeCsv(const Evaluation& evaluation, std::ostream& out);
/// The scenario suite's verdicts: one row per noise variant, method and seed.
void writeScenarioCsv(const Evaluation& evaluation, std::ostream& out);
/// Writes to `directory`: one trace CSV per configuration (first seed) and index.csv; and, when the
/// scenario suite ran, scenario_steps.csv, scenario_inputs.csv and scenario_phases.csv of its first
/// seed with the default noise. std::runtime_error when a file cannot be written.
void writeTraces(const Evaluation& evaluation, const std::string& directory);

}  // namespace reliability_fusion
