// The `evaluate` command line (evaluation/evaluate_cli.h): options, their errors, a run on a real
// score CSV with trace files, and the exit status.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "reliability_fusion/evaluation/evaluate_cli.h"

using namespace reliability_fusion;

namespace
{
std::string parseError(const std::vector<std::string>& args)
{
  try
  {
    parseEvaluateArguments(args);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(EvaluateCli, ParsesOptions)
{
  EvaluationOptions o = parseEvaluateArguments({ "--seeds", "3", "--first-seed=7", "--process-noise", "2e-6",
                                                  "--sweep", "0,1e-5", "--table2-only", "--scenario-seeds", "4",
                                                  "--data-dir", "/d", "--scenario-csv", "s.csv" });
  EXPECT_EQ(o.seeds, 3u);
  EXPECT_EQ(o.first_seed, 7u);
  EXPECT_DOUBLE_EQ(o.process_noise, 2e-6);
  EXPECT_EQ(o.sweep, (std::vector<double>{ 0.0, 1e-5 }));
  EXPECT_FALSE(o.grid);
  EXPECT_EQ(o.scenario_seeds, 4u);
  EXPECT_EQ(o.data_dir, "/d");
  EXPECT_EQ(o.scenario_csv, "s.csv");
  EXPECT_TRUE(parseEvaluateArguments({ "--sweep", "none" }).sweep.empty());
  EXPECT_EQ(parseEvaluateArguments({ "--scenario-seeds", "0" }).scenario_seeds, 0u);
  o = parseEvaluateArguments({ "--modality1", "x.csv", "--modality1-stable-from", "250" });
  EXPECT_EQ(o.stable_from, 250u);
  EXPECT_TRUE(parseEvaluateArguments({ "--help" }).help);
}

TEST(EvaluateCli, BadOptionsGiveOneLineMessages)
{
  EXPECT_EQ(parseError({ "--modality1", "x.csv" }),
            "--modality1 x.csv needs --modality1-stable-from FRAME (the first frame of its stable part)");
  EXPECT_EQ(parseError({ "--modality1-stable-from", "250" }),
            "--modality1-stable-from is for a CSV trace; the synthetic trace is stable from frame 300");
  EXPECT_EQ(parseError({ "--seeds", "0" }), "--seeds = 0 is out of range: --seeds must be an integer >= 1");
  EXPECT_EQ(parseError({ "--process-noise", "-1" }),
            "--process-noise = -1 is out of range: --process-noise must be finite and >= 0");
  EXPECT_EQ(parseError({ "--epsilon", "x" }), "option --epsilon: 'x' is not a finite number");
  EXPECT_EQ(parseError({ "--sweep", "0,-1" }),
            "--sweep = -1 is out of range: --sweep must be a list of finite values >= 0, or none");
  EXPECT_EQ(parseError({ "--bogus" }), "unknown option --bogus (see --help)");
  EXPECT_EQ(parseError({ "--seeds" }), "option --seeds needs a value");
  EXPECT_EQ(parseError({ "stray" }), "unexpected argument 'stray' (see --help)");
  EXPECT_EQ(parseError({ "--table2-only=1" }), "option --table2-only takes no value");
  EXPECT_EQ(parseError({ "--modality1", "x.csv", "--modality1-stable-from", "1", "--synthetic-stable-std", "0.1" }),
            "--synthetic-stable-std is for the synthetic modality 1, not for a CSV trace");
  EXPECT_EQ(parseError({ "--modality1-stable-from", "561", "--modality1", "x" }),
            "--modality1-stable-from = 561 is out of range: --modality1-stable-from must be a frame in [0, 560]");
}

TEST(EvaluateCli, RealTraceAndTraceFiles)
{
  const auto dir = std::filesystem::temp_directory_path() / ("rf_test_cli_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "scores.csv");
    f << "frame,detected,score,x,y,width,height\n";
    for (int t = 0; t < 560; ++t)
    {
      f << t << ',' << (t >= 100 ? 1 : 0) << ',' << (t >= 250 ? 0.92 : 0.5 + 0.001 * (t % 100)) << ",1,2,3,4\n";
    }
  }
  std::ostringstream out, err;
  const int status = evaluateMain({ "--modality1", (dir / "scores.csv").string(), "--modality1-stable-from", "250",
                                    "--seeds", "1", "--table2-only", "--sweep", "none", "--scenario-seeds", "1",
                                    "--traces", (dir / "traces").string(), "--csv", (dir / "r.csv").string() },
                                  out, err);
  ASSERT_EQ(status, 0) << err.str();
  EXPECT_NE(out.str().find("real trace"), std::string::npos);
  EXPECT_NE(out.str().find("frames >= 250"), std::string::npos);
  EXPECT_NE(err.str().find("evaluate: 16 configurations x 1 seeds x 2 values of q (+ robot, average, max)"),
            std::string::npos)
      << err.str();
  std::ifstream trace(dir / "traces" / "p1_llll_hhhh_theta0.75_W5_prior0.50-0.05.csv");
  std::string line;
  std::getline(trace, line);
  EXPECT_EQ(line, "frame,modality1,simulated,truth,fused,fused_q,average,max,robot");
  std::getline(trace, line);
  EXPECT_EQ(line.rfind("0,,", 0), 0u);  // frame 0: modality 1 missing
  int rows = 1;
  while (std::getline(trace, line))
  {
    ++rows;
    if (rows == 251)
    {
      EXPECT_EQ(line.rfind("250,0.920000,", 0), 0u);
      EXPECT_NE(line.find(",1,"), std::string::npos);  // truth: stable part
    }
  }
  EXPECT_EQ(rows, 560);
  EXPECT_TRUE(std::filesystem::exists(dir / "traces" / "scenario_steps.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "r.csv"));
  std::filesystem::remove_all(dir);
}

TEST(EvaluateCli, ExitStatusAndMessages)
{
  std::ostringstream out, err;
  EXPECT_EQ(evaluateMain({ "--modality1", "/nonexistent.csv", "--modality1-stable-from", "1" }, out, err), 2);
  EXPECT_EQ(err.str(), "evaluate: cannot open '/nonexistent.csv'\n");
  std::ostringstream out2, err2;
  EXPECT_EQ(evaluateMain({ "--seeds", "x" }, out2, err2), 2);
  EXPECT_EQ(err2.str(), "evaluate: option --seeds: 'x' is not a non-negative integer\n");
  std::ostringstream out3, err3;
  EXPECT_EQ(evaluateMain({ "--help" }, out3, err3), 0);
  EXPECT_EQ(out3.str(), evaluateUsage());
  EXPECT_TRUE(err3.str().empty());
  std::ostringstream out4, err4;
  EXPECT_EQ(evaluateMain({ "--table2-only", "--seeds", "1", "--data-dir", "/nonexistent" }, out4, err4), 2);
  EXPECT_EQ(err4.str(), "evaluate: cannot open '/nonexistent/thesis_table2.csv' (the thesis' data; see --data-dir)\n");
}
