// The thesis' own numbers as data: its Table 2 as read from thesis.txt and the comparisons its text
// makes (thesis section 4.2.1), read at run time from data/thesis_table2.csv and
// data/thesis_claims.csv (docs/method.md section 7). Every thesis number the report quotes comes
// from these files. ROS-free: standard library only.
#pragma once

#include <array>
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "reliability_fusion/simulation/simulated_modality.h"

namespace reliability_fusion
{

/// A cell of the thesis' table: the value as read; `raw` is the text of thesis.txt when it is
/// garbled (empty otherwise).
struct ThesisCell
{
  double value = 0.0;
  std::string raw;
  bool garbled() const { return !raw.empty(); }
};

/// The twelve metric cells of a row, in this order: Ours (the method) Acc, Prec, Rec, Spec, then
/// Average and Max the same (eqs. 13-16).
constexpr std::size_t kThesisCells = 12;
/// The CSV column names of the cells: ours_acc ... max_spec.
const std::array<const char*, kThesisCells>& thesisCellNames();

struct ThesisRow
{
  int number = 0;              ///< 1..20, top to bottom
  bool readable = false;       ///< every parameter known: the row is reproduced
  Condition condition;         ///< pattern 0 and means empty when not readable
  double threshold = 0.75;
  double prior_mean = 0.5, prior_std = 0.05;
  std::size_t window = 5;
  std::string raw_means;       ///< the mu_s cell of thesis.txt ("" when empty)
  std::string raw_window;      ///< the W cell of thesis.txt
  std::string reading;         ///< how p, mu_s and W were read
  std::array<ThesisCell, kThesisCells> cells;  ///< Ours Acc Prec Rec Spec, Average (4), Max (4)
};
using ThesisTable = std::vector<ThesisRow>;

/// What a comparison of the thesis' text says happens from configuration a to configuration b.
enum class ClaimRule
{
  RecallFallsPrecisionKept,     ///< recall lower, precision not lower
  RecallRisesSpecificityKept,   ///< recall higher, specificity not lower (by more than 0.01)
  RecallFallsSpecificityRises   ///< recall lower, specificity higher
};

/// One comparison of the thesis' text with the numbers it quotes.
struct ThesisClaim
{
  std::string claim;           ///< what it says, e.g. "Raising theta 0.75 -> 0.85 keeps precision, ..."
  int pattern = 1;
  std::size_t window = 5;
  double prior_mean = 0.5, prior_std = 0.05;
  Condition a, b;
  double threshold_a = 0.75, threshold_b = 0.75;
  ClaimRule rule = ClaimRule::RecallFallsPrecisionKept;
  /// Precision, recall, specificity as the text quotes them for a and b (NaN: not quoted).
  std::array<double, 3> quoted_a{}, quoted_b{};
};

/// Reads data/thesis_table2.csv: '#' comment lines, a header with the columns row, pattern, mu_s,
/// sigma_s, theta, prior_mean, prior_std, window, raw_mu_s, raw_window, the twelve cell names,
/// garbled and reading (any order), then one line per row; cells with a comma or a quote are quoted
/// ("" for a quote). Throws std::runtime_error "line N: ..." on anything malformed or out of range.
ThesisTable readThesisTable(std::istream& in);
/// Reads data/thesis_claims.csv (the columns of ThesisClaim; see the file's comment).
std::vector<ThesisClaim> readThesisClaims(std::istream& in);

/// The thesis' numbers of a run and where they were read.
struct ThesisData
{
  std::string directory;
  ThesisTable table;
  std::vector<ThesisClaim> claims;
};
/// Reads DIRECTORY/thesis_table2.csv and DIRECTORY/thesis_claims.csv; std::runtime_error
/// "cannot open 'PATH' ..." or "PATH: line N: ..." otherwise.
ThesisData loadThesisData(const std::string& directory);
/// The package's data directory: the source tree's data/ when it holds thesis_table2.csv (a devel
/// build), else the installed share/reliability_fusion/data.
std::string defaultDataDirectory();

/// Whether four printed metrics (Acc, Prec, Rec, Spec, rounded) can come from one confusion matrix
/// of `frames` frames: searched over every number of positive frames P and integer TP, TN, with each
/// ratio (conventions of metricsOf) within `tolerance` of the printed value.
struct ConsistencyCheck
{
  bool consistent = false;           ///< some P works
  std::size_t min_positives = 0;     ///< the smallest and largest such P (valid when consistent)
  std::size_t max_positives = 0;
  bool consistent_with_truth = false;  ///< P = the positives of the specification's ground truth works
};
ConsistencyCheck checkConsistency(const std::array<double, 4>& printed, std::size_t frames,
                                  std::size_t truth_positives, double tolerance);

}  // namespace reliability_fusion
