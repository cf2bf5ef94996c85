// The thesis' numbers as data (evaluation/thesis_table.h): the package's data/thesis_table2.csv and
// data/thesis_claims.csv as read, the reader on hand-made files (quoting, garbled cells, errors), and
// the consistency check of four printed metrics on hand-made matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "reliability_fusion/evaluation/thesis_table.h"

using namespace reliability_fusion;

namespace
{
const char* const kHeader =
    "row,pattern,mu_s,sigma_s,theta,prior_mean,prior_std,window,raw_mu_s,raw_window,ours_acc,ours_prec,ours_rec,"
    "ours_spec,average_acc,average_prec,average_rec,average_spec,max_acc,max_prec,max_rec,max_spec,garbled,reading\n";

std::string tableError(const std::string& body)
{
  std::istringstream in(std::string(kHeader) + body);
  try
  {
    readThesisTable(in);
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(ThesisTable, ThePackagesTableAsRead)
{
  const ThesisData data = loadThesisData(defaultDataDirectory());
  const ThesisTable& rows = data.table;
  ASSERT_EQ(rows.size(), 20u);
  std::size_t readable = 0;
  for (const ThesisRow& r : rows)
  {
    readable += r.readable;
  }
  EXPECT_EQ(readable, 16u);
  for (int n : { 3, 4, 6, 11 })
  {
    EXPECT_FALSE(rows[n - 1].readable) << n;
    EXPECT_EQ(rows[n - 1].condition.pattern, 0) << n;
    EXPECT_TRUE(rows[n - 1].condition.means.empty()) << n;
  }
  const ThesisRow& headline = rows[6];
  EXPECT_EQ(headline.number, 7);
  EXPECT_EQ(headline.condition.label(), "p1 llll/hhhh");
  EXPECT_EQ(headline.window, 5u);
  EXPECT_EQ(headline.raw_window, "\u0CAC");
  EXPECT_DOUBLE_EQ(headline.cells[1].value, 1.00);   // the method's precision
  EXPECT_DOUBLE_EQ(headline.cells[5].value, 0.00);   // average precision
  EXPECT_DOUBLE_EQ(headline.cells[11].value, 0.89);  // max specificity
  EXPECT_TRUE(rows[1].cells[0].garbled());
  EXPECT_EQ(rows[1].cells[0].raw, "06.0");
  EXPECT_DOUBLE_EQ(rows[1].cells[0].value, 0.90);
  EXPECT_EQ(rows[16].cells[2].raw, "89.0");  // row 17, Ours Rec
  EXPECT_EQ(rows[16].cells[9].raw, "06.0");  // row 17, Max Prec
  EXPECT_EQ(rows[13].raw_means, "$\\lim_{n \\to \\infty} \\frac{1}{n}$");
  EXPECT_DOUBLE_EQ(rows[11].prior_mean, 0.2);
  EXPECT_DOUBLE_EQ(rows[11].threshold, 0.85);
  EXPECT_EQ(rows[0].reading.substr(0, 26), "mu_s cell garbled ('='); p");

  ASSERT_EQ(data.claims.size(), 3u);
  const ThesisClaim& c = data.claims[2];
  EXPECT_EQ(c.claim, "More variance mlll -> mmmm lowers recall, raises specificity (p = 1, mhhh, theta 0.75)");
  EXPECT_EQ(c.rule, ClaimRule::RecallFallsSpecificityRises);
  EXPECT_EQ(c.a.label(), "p1 mhhh/mlll");
  EXPECT_EQ(c.b.label(), "p1 mhhh/mmmm");
  EXPECT_TRUE(std::isnan(c.quoted_a[0]));
  EXPECT_DOUBLE_EQ(c.quoted_b[1], 0.80);  // the text's recall; the table prints 0.87
  EXPECT_DOUBLE_EQ(c.quoted_b[2], 0.95);
  EXPECT_DOUBLE_EQ(data.claims[0].threshold_b, 0.85);
}

TEST(ThesisTable, ReadsQuotedCellsAndGarbledValues)
{
  std::istringstream in(std::string("# comment\n") + kHeader +
                        "1,2,lmhh,hmll,0.85,0.20,0.05,10,\"a, \"\"quoted\"\" cell\",5,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,"
                        "0.9,1.0,0.0,0.5,ours_acc=01.0;max_spec=5.0,\"read, as 0.10\"\n"
                        "2,?,,hmml,0.75,0.50,0.05,5,,5,0,0,0,0,0,0,0,0,0,0,0,0,,not reproduced\n");
  const ThesisTable t = readThesisTable(in);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_TRUE(t[0].readable);
  EXPECT_EQ(t[0].condition.label(), "p2 lmhh/hmll");
  EXPECT_EQ(t[0].window, 10u);
  EXPECT_EQ(t[0].raw_means, "a, \"quoted\" cell");
  EXPECT_EQ(t[0].reading, "read, as 0.10");
  EXPECT_DOUBLE_EQ(t[0].cells[0].value, 0.1);
  EXPECT_EQ(t[0].cells[0].raw, "01.0");
  EXPECT_EQ(t[0].cells[11].raw, "5.0");
  EXPECT_FALSE(t[0].cells[5].garbled());
  EXPECT_FALSE(t[1].readable);
  EXPECT_EQ(t[1].condition.stds, "hmml");
}

TEST(ThesisTable, MalformedTablesGiveTheLine)
{
  const std::string good = "0.75,0.50,0.05,5,,5,0,0,0,0,0,0,0,0,0,0,0,0,,r\n";
  EXPECT_EQ(tableError("1,3,llll,hhhh," + good),
            "line 2: pattern '3' is not an integer in [1, 2]");
  EXPECT_EQ(tableError("1,1,llx,hhhh," + good).substr(0, 18), "line 2: condition ");
  EXPECT_EQ(tableError("1,1,llll,hhhh,0.75,0.50,0.05,5,,5,1.5,0,0,0,0,0,0,0,0,0,0,0,,r\n"),
            "line 2: ours_acc '1.5' is not a number in [0, 1]");
  EXPECT_EQ(tableError("1,1,llll,hhhh,0.75,0.50,0.05,1,,5,0,0,0,0,0,0,0,0,0,0,0,0,,r\n"),
            "line 2: window '1' is not an integer in [2, 1000000]");
  EXPECT_EQ(tableError("1,1,llll,hhhh,0.75,0.50,0.05,5,,5,0,0,0,0,0,0,0,0,0,0,0,0,acc=1,r\n"),
            "line 2: garbled 'acc=1' is not CELL=TEXT with a cell name such as ours_acc");
  EXPECT_EQ(tableError("1,1,llll,hhhh," + good + "1,1,llll,hhhh," + good),
            "line 3: row 1 does not follow row 1 (rows top to bottom)");
  EXPECT_EQ(tableError("1,1,llll\n"), "line 2: expected 24 columns like the header, found 3");
  EXPECT_EQ(tableError("1,1,\"llll,hhhh\n"), "line 2: a quoted cell is not closed");
  std::istringstream no_header("# only a comment\n");
  EXPECT_THROW(readThesisTable(no_header), std::runtime_error);
  std::istringstream missing_column("row,pattern\n");
  try
  {
    readThesisTable(missing_column);
    ADD_FAILURE() << "no error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), "line 1: the header has no column 'mu_s'");
  }
}

TEST(ThesisTable, ClaimsAndTheirErrors)
{
  const std::string header = "claim,pattern,window,prior_mean,prior_std,mu_s_a,sigma_s_a,theta_a,mu_s_b,sigma_s_b,"
                             "theta_b,rule,precision_a,precision_b,recall_a,recall_b,specificity_a,specificity_b\n";
  std::istringstream in(header + "\"x, y\",2,5,0.5,0.05,llmm,mmmm,0.75,llmm,mmmm,0.65,recall_rises_specificity_kept,"
                                 ",,0.81,0.85,1.00,1.00\n");
  const std::vector<ThesisClaim> claims = readThesisClaims(in);
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_EQ(claims[0].claim, "x, y");
  EXPECT_EQ(claims[0].rule, ClaimRule::RecallRisesSpecificityKept);
  EXPECT_DOUBLE_EQ(claims[0].threshold_b, 0.65);
  EXPECT_DOUBLE_EQ(claims[0].quoted_a[1], 0.81);
  EXPECT_TRUE(std::isnan(claims[0].quoted_b[0]));
  std::istringstream bad_rule(header + "x,2,5,0.5,0.05,llmm,mmmm,0.75,llmm,mmmm,0.65,falls,,,,,,\n");
  EXPECT_THROW(readThesisClaims(bad_rule), std::runtime_error);
  std::istringstream half(header + "x,2,5,0.5,0.05,llmm,mmmm,0.75,llmm,mmmm,0.65,recall_falls_precision_kept,1,,,,,\n");
  try
  {
    readThesisClaims(half);
    ADD_FAILURE() << "no error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), "line 2: precision_a and precision_b must both be given or both empty");
  }
  try
  {
    loadThesisData("/nonexistent");
    ADD_FAILURE() << "no error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), "cannot open '/nonexistent/thesis_table2.csv' (the thesis' data; see --data-dir)");
  }
}

TEST(ThesisTable, ConsistencyCheckOnHandMadeMatrices)
{
  // TP 3, FP 1, FN 2, TN 4 printed as 0.70, 0.75, 0.60, 0.80: only P = 5 of 10 frames fits.
  ConsistencyCheck c = checkConsistency({ 0.70, 0.75, 0.60, 0.80 }, 10, 5, 0.0075);
  EXPECT_TRUE(c.consistent);
  EXPECT_TRUE(c.consistent_with_truth);
  EXPECT_EQ(c.min_positives, 5u);
  EXPECT_EQ(c.max_positives, 5u);
  EXPECT_FALSE(checkConsistency({ 0.70, 0.75, 0.60, 0.80 }, 10, 4, 0.0075).consistent_with_truth);
  // Row 1 of Table 2, Ours (0.93, 0.94, 0.87, 0.95) with the specification's 260 positives of 560:
  // recall 0.87 gives TP ~ 226, specificity 0.95 gives TN ~ 285, so accuracy ~ 0.91, not 0.93.
  c = checkConsistency({ 0.93, 0.94, 0.87, 0.95 }, 560, 260, 0.0075);
  EXPECT_FALSE(c.consistent_with_truth);
  // Row 7, Average (0.54, 0.00, 0.00, 1.00): nothing detected, 260 positives: 300 / 560 = 0.536.
  EXPECT_TRUE(checkConsistency({ 0.54, 0.00, 0.00, 1.00 }, 560, 260, 0.0075).consistent_with_truth);
  // Four numbers no matrix gives: accuracy 1 with recall 0.
  EXPECT_FALSE(checkConsistency({ 1.00, 1.00, 0.00, 1.00 }, 10, 5, 0.0075).consistent);
}
