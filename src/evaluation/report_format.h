// Formatting shared by the writers of the evaluation report (report_*.cpp); not installed.
#pragma once

#include <array>
#include <cstddef>
#include <iosfwd>
#include <string>

#include "reliability_fusion/evaluation/experiment.h"

namespace reliability_fusion
{
namespace report
{

extern const char* const kMetricNames[4];  ///< "Acc", "Prec", "Rec", "Spec" (eqs. 13-16)
extern const char* const kMethodNames[3];  ///< "Ours", "Average", "Max" (the thesis' Table 2)

/// %.*f
std::string number(double v, int decimals);
/// %g: 1e-06, 0.75
std::string shortNumber(double v);
/// %.2f
std::string m2(double v);
std::array<double, 4> asArray(const Metrics& m);
/// "0.93±0.02": mean and sample std of one metric (0..3) over the seeds.
std::string meanStd(const Summary& s, std::size_t metric);
/// "0.5, 0.05"
std::string priorText(double mean, double std);
/// "20 (1-20)"
std::string seedsText(std::size_t seeds, std::uint64_t first_seed);

/// "<!-- begin NAME -->" and "<!-- end NAME -->" plus an empty line: the sections scripts/evaluate-report
/// cuts out of the Markdown.
void begin(std::ostream& out, const char* name);
void end(std::ostream& out, const char* name);

/// Ground-truth positives of a Table 2 row with modality 1 stable from `stable_from`.
std::size_t truthPositives(const ThesisRow& r, std::size_t stable_from);
/// The result of a readable Table 2 row, or nullptr.
const ConfigurationResult* resultOf(const Evaluation& ev, const ThesisRow& r);

// The sections (report_tables.cpp, report_claims.cpp, report_robot.cpp).
void writeConfiguration(const Evaluation& ev, std::ostream& out);
void writeThesisReading(const Evaluation& ev, std::ostream& out);
void writeTable2(const Evaluation& ev, std::ostream& out);
void writeTable2Q(const Evaluation& ev, std::ostream& out);
void writeClaims(const Evaluation& ev, std::ostream& out);
void writeSweep(const Evaluation& ev, std::ostream& out);
void writeGrid(const Evaluation& ev, std::ostream& out);
void writeRobotSections(const Evaluation& ev, std::ostream& out);

}  // namespace report
}  // namespace reliability_fusion
