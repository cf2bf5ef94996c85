// `replay` run as a process on small CSVs (exact expected values by hand) and on a random CSV
// (every cell against the naive reference implementation to 1e-9).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "naive_fusion.h"
#include "reliability_fusion/io/replay.h"

namespace
{

struct ReplayRun
{
  int status;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path)
{
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string tempPath(const std::string& stem)
{
  return (::testing::TempDir().empty() ? std::string("/tmp/") : ::testing::TempDir()) + "rf_replay_" +
         std::to_string(::getpid()) + "_" + stem;
}

// Runs the replay executable with `args`; stdin from `stdin_path` (or /dev/null).
ReplayRun replay(const std::string& args, const std::string& stdin_path = "/dev/null")
{
  const std::string out = tempPath("out"), err = tempPath("err");
  const std::string cmd =
      std::string("'") + REPLAY_EXECUTABLE + "' " + args + " < '" + stdin_path + "' > '" + out + "' 2> '" + err + "'";
  const int raw = std::system(cmd.c_str());
  ReplayRun r{ WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err) };
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

std::string data(const std::string& name)
{
  return std::string(TEST_DATA_DIR) + "/" + name;
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text)
{
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line))
  {
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream ls(line);
    while (std::getline(ls, cell, ','))
      cells.push_back(cell);
    if (!line.empty() && line.back() == ',')
      cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

// A cell is empty where `expected` is NaN, else a number within `tol`.
void expectCell(const std::string& cell, double expected, double tol, const std::string& what)
{
  if (std::isnan(expected))
  {
    EXPECT_EQ(cell, "") << what;
    return;
  }
  ASSERT_FALSE(cell.empty()) << what;
  EXPECT_NEAR(std::stod(cell), expected, tol) << what;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

TEST(Replay, HandComputedTwoModalities)
{
  const ReplayRun r = replay("--window 2 '" + data("hand.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parseCsv(r.out);
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::string> header{ "stamp", "fused", "prior_variance", "decision", "average", "max",
                                         "weight_camera", "mean_camera", "variance_camera", "weight_cloud",
                                         "mean_cloud", "variance_cloud" };
  EXPECT_EQ(rows[0], header);
  for (const auto& row : rows)
    ASSERT_EQ(row.size(), header.size());

  // row 0: one sample each = missing; the prior alone
  EXPECT_EQ(rows[1][0], "0.0");
  expectCell(rows[1][1], 0.5, 1e-15, "fused 0");
  expectCell(rows[1][2], 0.0025, 1e-15, "prior_variance 0");
  EXPECT_EQ(rows[1][3], "0");
  expectCell(rows[1][4], 0.5, 1e-15, "average 0");
  expectCell(rows[1][5], 0.8, 1e-15, "max 0");
  for (int c = 6; c < 12; ++c)
    EXPECT_EQ(rows[1][c], "");

  // row 1: camera {0.8, 0.9}, cloud {0.2, 0.4}
  const double eps = 1e-6;
  const double pc = 1.0 / (0.005 + eps), pl = 1.0 / (0.02 + eps), pp = 400.0;
  const double d1 = pc + pl + pp;
  const double f1 = (0.85 * pc + 0.3 * pl + 0.5 * pp) / d1;
  expectCell(rows[2][1], f1, 1e-13, "fused 1");
  expectCell(rows[2][2], 0.0025, 1e-15, "prior_variance 1");
  EXPECT_EQ(rows[2][3], f1 >= 0.75 ? "1" : "0");
  expectCell(rows[2][4], 0.65, 1e-15, "average 1");
  expectCell(rows[2][5], 0.9, 1e-15, "max 1");
  expectCell(rows[2][6], pc / d1, 1e-13, "weight_camera 1");
  expectCell(rows[2][7], 0.85, 1e-14, "mean_camera 1");
  expectCell(rows[2][8], 0.005 + eps, 1e-15, "variance_camera 1");
  expectCell(rows[2][9], pl / d1, 1e-13, "weight_cloud 1");
  expectCell(rows[2][10], 0.3, 1e-14, "mean_cloud 1");
  expectCell(rows[2][11], 0.02 + eps, 1e-15, "variance_cloud 1");

  // row 2: camera missing; cloud {0.4, 0.4}: variance = eps; prior = (f1, 1/d1)
  const double v1 = 1.0 / d1;
  const double d2 = 1.0 / eps + 1.0 / v1;
  const double f2 = (0.4 / eps + f1 / v1) / d2;
  expectCell(rows[3][1], f2, 1e-13, "fused 2");
  expectCell(rows[3][2], v1, 1e-17, "prior_variance 2");
  expectCell(rows[3][4], 0.4, 1e-15, "average 2");
  expectCell(rows[3][5], 0.4, 1e-15, "max 2");
  for (int c = 6; c < 9; ++c)
    EXPECT_EQ(rows[3][c], "");
  expectCell(rows[3][9], (1.0 / eps) / d2, 1e-13, "weight_cloud 2");
  expectCell(rows[3][10], 0.4, 1e-15, "mean_cloud 2");
  expectCell(rows[3][11], eps, 1e-18, "variance_cloud 2");

  // row 3: both missing: the prior carries on; no baseline
  expectCell(rows[4][1], f2, 1e-13, "fused 3");
  expectCell(rows[4][2], 1.0 / d2, 1e-18, "prior_variance 3");
  EXPECT_EQ(rows[4][4], "");
  EXPECT_EQ(rows[4][5], "");
  EXPECT_NE(r.err.find("4 rows"), std::string::npos) << r.err;
}

TEST(Replay, RobotModeByHand)
{
  // camera 0.8 at 0 s and 0.9 at 0.05 s; the cloud sees nobody at 0 s ('-') and says nothing at 0.05 s
  const ReplayRun r = replay("--mode robot '" + data("robot.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parseCsv(r.out);
  ASSERT_EQ(rows.size(), 3u);
  ASSERT_EQ(rows[0].size(), 14u);
  EXPECT_EQ(rows[0][12], "level");
  EXPECT_EQ(rows[0][13], "upper_bound");
  // t = 0: camera first (one sample: R = 1/12), then the cloud's 0 (one sample: R = 1/12), same time
  const double r0 = 1.0 / 12.0;
  double mu = 0.5, p = 0.25, k = p / (p + r0);
  mu += k * (0.8 - mu);
  p *= 1 - k;
  k = p / (p + r0);
  mu += k * (0.0 - mu);
  p *= 1 - k;
  expectCell(rows[1][1], mu, 1e-12, "fused 0");
  expectCell(rows[1][2], 0.25, 1e-15, "the estimate entering step 0");
  const double d0 = 1.0 / 0.25 + 2.0 / r0;
  expectCell(rows[1][6], (1.0 / r0) / d0, 1e-12, "weight_camera 0");
  expectCell(rows[1][9], (1.0 / r0) / d0, 1e-12, "weight_cloud 0");
  expectCell(rows[1][13], mu + 2.0 * std::sqrt(1.0 / d0), 1e-12, "upper_bound 0");
  EXPECT_EQ(rows[1][12], "1") << "SLOW: the scorers disagree";
  // t = 0.05: predict 0.5 (the default rate) * 0.05, then the camera's 0.9 with its window {0.8, 0.9}
  // (inside the jump gate: 0.49 from the estimate, 2.5 innovation stds are 0.64)
  const double prior = p + 0.025;
  const double r1 = 0.005 + 1e-6;
  k = prior / (prior + r1);
  mu += k * (0.9 - mu);
  expectCell(rows[2][1], mu, 1e-12, "fused 1");
  expectCell(rows[2][2], prior, 1e-12, "prior 1");
  expectCell(rows[2][8], r1, 1e-15, "variance_camera 1");
  EXPECT_EQ(rows[2][12], mu >= 0.7 ? "2" : "1");
  EXPECT_NE(r.err.find("not detected: camera 0, cloud 1"), std::string::npos) << r.err;
}

TEST(Replay, StampsAreValidatedAndABackwardsStampResets)
{
  const std::string bad = tempPath("bad_stamp.csv");
  std::ofstream(bad) << "stamp,camera\n0.0,0.5\nnoon,0.6\n";
  ReplayRun r = replay("'" + bad + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 3: stamp 'noon' is not a finite number"), std::string::npos) << r.err;
  std::ofstream(bad) << "stamp,camera\n5.0,0.5\n5.1,0.6\n1.0,0.7\n1.1,0.7\n";
  r = replay("'" + bad + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("stamps went backwards 1 time(s)"), std::string::npos) << r.err;
  const auto rows = parseCsv(r.out);
  ASSERT_EQ(rows.size(), 5u);
  expectCell(rows[3][2], 0.0025, 1e-15, "the prior restarts at the jump");
  std::ofstream(bad) << "stamp,camera\r0.0,0.5\r0.1,0.6\r";
  r = replay("'" + bad + "'");
  EXPECT_EQ(r.status, 0) << "CR-only line ends: " << r.err;
  EXPECT_NE(r.err.find("2 rows"), std::string::npos) << r.err;
  std::ofstream(bad) << std::string("stamp,cam\0era\n0.0,0.5\n", 24);
  r = replay("'" + bad + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("column 2: a modality name must be non-empty printable text"), std::string::npos) << r.err;
  r = replay("/tmp");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  std::remove(bad.c_str());
}

TEST(Replay, NumbersHaveAtLeastTwelveSignificantDigits)
{
  const ReplayRun r = replay("--window 2 '" + data("hand.csv") + "'");
  const auto rows = parseCsv(r.out);
  // f1 is not a short decimal: it must be printed with >= 12 significant digits
  const std::string f1 = rows[2][1];
  std::size_t digits = 0;
  for (char c : f1)
    digits += std::isdigit(static_cast<unsigned char>(c)) ? 1 : 0;
  EXPECT_GE(digits, 13u) << f1;  // "0." plus >= 12 digits
}

TEST(Replay, ReadsStandardInput)
{
  const ReplayRun file = replay("--window 2 '" + data("hand.csv") + "'");
  const ReplayRun in = replay("--window 2", data("hand.csv"));
  ASSERT_EQ(in.status, 0) << in.err;
  EXPECT_EQ(in.out, file.out);
  const ReplayRun dash = replay("--window=2 -", data("hand.csv"));
  EXPECT_EQ(dash.out, file.out);
}

TEST(Replay, BadCellsAreRejectedOrClampedAndCounted)
{
  const ReplayRun r = replay("--window 2 '" + data("bad_cells.csv") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("rejected (nan, inf, unparsable): camera 0, cloud 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("clamped to [0, 1]: camera 1, cloud 1"), std::string::npos) << r.err;
  const auto rows = parseCsv(r.out);
  ASSERT_EQ(rows.size(), 5u);
  // row 2: camera 7.5 clamped to 1 -> window {0.6, 1.0}: mean 0.8, variance 0.08 + eps
  expectCell(rows[3][7], 0.8, 1e-15, "mean_camera 2");
  expectCell(rows[3][8], 0.08 + 1e-6, 1e-15, "variance_camera 2");
  expectCell(rows[3][5], 1.0, 0, "max 2");
  // row 3: cloud -0.5 clamped to 0 enters the baselines; one sample: missing in the fusion
  expectCell(rows[4][4], 0.3, 1e-15, "average 3");
  expectCell(rows[4][5], 0.6, 1e-15, "max 3");
  EXPECT_EQ(rows[4][9], "");
}

TEST(Replay, MalformedInputFailsWithTheLineNumber)
{
  ReplayRun r = replay("'" + data("short_row.csv") + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 3"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  r = replay("'" + data("no_header.csv") + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stamp"), std::string::npos) << r.err;

  r = replay("", "/dev/null");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no header"), std::string::npos) << r.err;

  r = replay("/nonexistent/file.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
}

TEST(Replay, BadOptionsFailWithAOneLineMessage)
{
  const std::vector<std::pair<std::string, std::string>> cases{
    { "--bogus 1", "unknown option --bogus" },   { "--window", "is not a non-negative integer" },
    { "--window 1", "window = 1" },              { "--window -3", "not a non-negative integer" },
    { "--window 2.5", "not a non-negative integer" }, { "--prior-std 0", "prior_std = 0" },
    { "--prior-mean 2", "prior_mean = 2" },      { "--epsilon -1", "epsilon = -1" },
    { "--process-noise -0.1", "process_noise = -0.1" }, { "--threshold 1.5", "threshold = 1.5" },
    { "--threshold abc", "not a finite number" },       { "a.csv b.csv", "more than one input" },
    { "--window 100000000000", "window = 100000000000" }, { "--prior-std 1e-170", "prior_std = 1e-170" },
    { "--epsilon 1e-320", "epsilon = " },         { "--process-noise 1e308", "process_noise = 1e+308" },
  };
  for (const auto& c : cases)
  {
    const ReplayRun r = replay(c.first + " '" + data("hand.csv") + "'");
    EXPECT_EQ(r.status, 2) << c.first;
    EXPECT_NE(r.err.find(c.second), std::string::npos) << c.first << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.first << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.first;
  }
  const ReplayRun r = replay("--window");  // nothing after the option
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("option --window needs a value"), std::string::npos) << r.err;
}

TEST(Replay, HelpDescribesTheInterface)
{
  const ReplayRun r = replay("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* s : { "--window N", "--prior-mean M", "--prior-std S", "--epsilon E", "--process-noise Q",
                         "--threshold T", "stamp,fused,prior_variance,decision,average,max" })
  {
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  }
}

// Every output cell of a long random CSV equals the naive implementation of the equations.
TEST(Replay, AgreesWithTheNaiveReferenceOnARandomCsv)
{
  const std::string in = tempPath("random.csv");
  const std::size_t rows = 3000, n = 3;
  std::vector<std::vector<double>> values(rows, std::vector<double>(n, kNaN));
  {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::ofstream f(in);
    f << "stamp,camera,cloud,radar\n";
    char buf[64];
    for (std::size_t t = 0; t < rows; ++t)
    {
      f << t * 0.05;
      for (std::size_t m = 0; m < n; ++m)
      {
        f << ',';
        if (u(rng) < 0.8)
        {
          values[t][m] = m == 0 ? 0.8 + 0.1 * (u(rng) - 0.5) : u(rng);
          std::snprintf(buf, sizeof(buf), "%.17g", values[t][m]);
          f << buf;
        }
      }
      f << '\n';
    }
  }
  struct Config
  {
    std::string args;
    std::size_t window;
    double prior_mean, prior_std, eps, q;
  };
  for (const Config& c : { Config{ "", 5, 0.5, 0.05, 1e-6, 0.0 },
                           Config{ "--window 10 --prior-mean 0.2 --process-noise 1e-4", 10, 0.2, 0.05, 1e-6, 1e-4 },
                           Config{ "--window 10000 --epsilon 1e-3 --prior-std 0.1", 10000, 0.5, 0.1, 1e-3, 0.0 } })
  {
    const ReplayRun r = replay(c.args + " '" + in + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto out = parseCsv(r.out);
    ASSERT_EQ(out.size(), rows + 1);
    naive::NaiveFusion ref(n, c.window, c.prior_mean, c.prior_std, c.eps, c.q);
    for (std::size_t t = 0; t < rows; ++t)
    {
      for (std::size_t m = 0; m < n; ++m)
        if (!std::isnan(values[t][m]))
          ref.add(m, values[t][m]);
      const naive::Step s = ref.step();
      const auto& row = out[t + 1];
      ASSERT_EQ(row.size(), 6 + 3 * n);
      expectCell(row[1], s.fused, 1e-9, "fused");
      expectCell(row[2], s.prior_variance, 1e-9, "prior_variance");
      EXPECT_EQ(row[3], s.fused >= 0.75 ? "1" : "0");
      expectCell(row[4], s.average, 1e-9, "average");
      expectCell(row[5], s.maximum, 1e-9, "max");
      for (std::size_t m = 0; m < n; ++m)
      {
        expectCell(row[6 + 3 * m], s.present[m] ? s.weight[m] : kNaN, 1e-9, "weight");
        expectCell(row[7 + 3 * m], s.mean[m], 1e-9, "mean");
        expectCell(row[8 + 3 * m], s.var[m], 1e-9, "variance");
      }
      if (::testing::Test::HasFailure())
        FAIL() << c.args << ": first difference at row " << t;
    }
  }
  std::remove(in.c_str());
}

TEST(Replay, InProcessParsingOfOptions)
{
  const auto o = reliability_fusion::parseReplayArguments({ "--window", "7", "--threshold=0.5", "x.csv" });
  EXPECT_EQ(o.parameters.window, 7u);
  EXPECT_DOUBLE_EQ(o.parameters.threshold, 0.5);
  EXPECT_EQ(o.input, "x.csv");
  EXPECT_EQ(reliability_fusion::formatNumber(kNaN), "");
  EXPECT_EQ(reliability_fusion::formatNumber(0.25), "0.25");
}
