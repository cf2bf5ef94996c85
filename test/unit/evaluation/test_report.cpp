// The report writers (evaluation/report.h): byte-identical output for the same options, the sections,
// the claims' thesis numbers read from the data files (a changed file changes the report), the robot
// sections and the CSVs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "reliability_fusion/evaluation/report.h"

using namespace reliability_fusion;

namespace
{
EvaluationOptions small()
{
  EvaluationOptions o;
  o.grid = false;
  o.seeds = 2;
  o.sweep = { 0.0, 1e-5 };
  o.scenario_seeds = 2;
  return o;
}

std::string section(const std::string& md, const std::string& name)
{
  const std::string b = "<!-- begin " + name + " -->\n", e = "<!-- end " + name + " -->";
  const auto i = md.find(b), j = md.find(e);
  return i == std::string::npos || j == std::string::npos ? "" : md.substr(i + b.size(), j - i - b.size());
}

std::string markdown(const Evaluation& ev)
{
  std::ostringstream md;
  writeMarkdown(ev, md);
  return md.str();
}

std::string slurp(const std::filesystem::path& path)
{
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}
}  // namespace

TEST(Report, SameSeedGivesByteIdenticalOutput)
{
  EvaluationOptions o = small();
  auto render = [](const EvaluationOptions& options) {
    const Evaluation ev = evaluate(options);
    std::ostringstream csv, scenario;
    writeCsv(ev, csv);
    writeScenarioCsv(ev, scenario);
    return markdown(ev) + csv.str() + scenario.str();
  };
  const std::string first = render(o);
  EXPECT_EQ(first, render(o));
  o.first_seed = 3;
  EXPECT_NE(first, render(o));
}

TEST(Report, SectionsInOrder)
{
  const std::string md = markdown(evaluate(small()));
  std::size_t at = 0;
  for (const char* name : { "configuration", "thesis_reading", "table2", "table2_q", "claims", "sweep", "grid",
                            "robot_configuration", "robot_table2", "robot_grid", "scenarios_0", "scenarios_1" })
  {
    const std::size_t i = md.find(std::string("<!-- begin ") + name + " -->", at);
    ASSERT_NE(i, std::string::npos) << name;
    at = i;
  }
  const std::string t2 = section(md, "robot_table2");
  EXPECT_NE(t2.find("| 7 | 1 | llll | hhhh | 0.75 | 0.5, 0.05 | 5 | 260 | "), std::string::npos) << t2;
  EXPECT_EQ(std::count(t2.begin(), t2.end(), '\n'), 2 + 16 + 2);  // header, rows, note
  const std::string s0 = section(md, "scenarios_0");
  EXPECT_NE(s0.find("| default noise (the suite's ScenarioOptions) | target | robot mode |"), std::string::npos) << s0;
  EXPECT_NE(s0.find("| every target met (seeds) | all | 2 of 2 |"), std::string::npos) << s0;
  EXPECT_NE(s0.find("- (no weights)"), std::string::npos);
  EXPECT_NE(section(md, "scenarios_1").find("camera_detect 0.92"), std::string::npos);
  EXPECT_NE(section(md, "robot_grid").find("| Robot against | Acc: higher / lower / within 0.005 |"), std::string::npos);
}

TEST(Report, ClaimsQuoteTheDataFiles)
{
  const std::string md = markdown(evaluate(small()));
  const std::string claims = section(md, "claims");
  EXPECT_NE(claims.find("| Precision against average, p = 1, llll/hhhh, theta 0.75, W 5, prior (0.5, 0.05) | average "
                        "0.00 -> ours 1.00 |"),
            std::string::npos)
      << claims;
  EXPECT_NE(claims.find("| max 0.89 -> ours 1.00 |"), std::string::npos);
  EXPECT_NE(claims.find("recall 0.94 -> 0.80 (table: 0.87), specificity 0.82 -> 0.95"), std::string::npos);
  // The other two comparisons of the text need configurations of the grid (not evaluated here).
  EXPECT_EQ(claims.find("Raising theta"), std::string::npos);
  EXPECT_NE(claims.find("| mean recall 0.85 -> 0.58 |"), std::string::npos) << "rows 15-20 against their W = 5 rows";

  // Another reading of the data: the report follows the files, not the code.
  const auto dir = std::filesystem::temp_directory_path() / ("rf_test_report_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string table = slurp(std::filesystem::path(defaultDataDirectory()) / "thesis_table2.csv");
  const std::string row7 = "7,1,llll,hhhh,0.75,0.50,0.05,5,,\u0CAC,0.92,1.00,0.83,1.00,0.54,0.00,0.00,1.00,0.94,0.89,";
  ASSERT_NE(table.find(row7), std::string::npos);
  table.replace(table.find(row7), row7.size(),
                "7,1,llll,hhhh,0.75,0.50,0.05,5,,\u0CAC,0.92,0.97,0.83,1.00,0.54,0.03,0.00,1.00,0.94,0.89,");
  std::ofstream(dir / "thesis_table2.csv") << table;
  std::string text = slurp(std::filesystem::path(defaultDataDirectory()) / "thesis_claims.csv");
  text.replace(text.find(",0.94,0.80,0.82,0.95"), 20, ",0.93,0.80,0.82,0.95");
  std::ofstream(dir / "thesis_claims.csv") << text;
  EvaluationOptions o = small();
  o.data_dir = dir.string();
  const std::string changed = section(markdown(evaluate(o)), "claims");
  EXPECT_NE(changed.find("| average 0.03 -> ours 0.97 |"), std::string::npos) << changed;
  EXPECT_NE(changed.find("recall 0.93 (table: 0.94) -> 0.80 (table: 0.87)"), std::string::npos) << changed;
  std::filesystem::remove_all(dir);
}

TEST(Report, CsvHasTheRobotRowsAndTheScenarioVerdicts)
{
  const Evaluation ev = evaluate(small());
  std::ostringstream csv, scenario;
  writeCsv(ev, csv);
  writeScenarioCsv(ev, scenario);
  const std::string c = csv.str();
  EXPECT_EQ(c.substr(0, 32), "section,row,pattern,mu_s,sigma_s");
  EXPECT_EQ(std::count(c.begin(), c.end(), '\n'), 1 + 16 * 5);  // table2 only: fused q = 0, q, average, max, robot
  EXPECT_NE(c.find("\ntable2,7,1,llll,hhhh,0.75,0.50,0.05,5,260,robot,,2,"), std::string::npos);
  const std::string s = scenario.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1 + 2 * 6 * 2);  // variants x methods x seeds
  EXPECT_NE(s.find("\ndefault noise,robot,1,1.0000,"), std::string::npos) << s;
  EXPECT_NE(s.find("\ndefault noise,thesis,2,0.0000,"), std::string::npos) << s;
}

TEST(Report, TracesOfTheFirstSeedAndTheScenario)
{
  EvaluationOptions o = small();
  o.seeds = 1;
  const Evaluation ev = evaluate(o);
  const auto dir = std::filesystem::temp_directory_path() / ("rf_test_traces_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  writeTraces(ev, dir.string());
  const std::string index = slurp(dir / "index.csv");
  EXPECT_EQ(std::count(index.begin(), index.end(), '\n'), 17);  // header + 16 readable rows
  const std::string trace = slurp(dir / "p1_llll_hhhh_theta0.75_W5_prior0.50-0.05.csv");
  EXPECT_EQ(trace.substr(0, trace.find('\n')), "frame,modality1,simulated,truth,fused,fused_q,average,max,robot");
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 561);
  const std::string steps = slurp(dir / "scenario_steps.csv");
  EXPECT_EQ(steps.substr(0, 60), "stamp,phase,robot,robot_level,robot_weight_camera,robot_weig");
  EXPECT_EQ(std::count(steps.begin(), steps.end(), '\n'), 1 + 674);
  EXPECT_NE(steps.find("\n0.0667,nobody,"), std::string::npos);
  const std::string phases = slurp(dir / "scenario_phases.csv");
  EXPECT_NE(phases.find("\nsensors die,18.00,22.00,1\n\"sensors return, nobody\",22.00,27.00,1\n"), std::string::npos)
      << phases;
  const std::string inputs = slurp(dir / "scenario_inputs.csv");
  EXPECT_EQ(inputs.substr(0, 30), "stamp,modality,detected,score\n");
  std::filesystem::remove_all(dir);
}
