// Modality 1 from a score CSV (evaluation/modality1_csv.h): what is read, what is missing, and the
// one-line errors of a malformed file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "reliability_fusion/evaluation/modality1_csv.h"

using namespace reliability_fusion;

TEST(Modality1Csv, ReadsScoreCsv)
{
  std::istringstream in("# from score_video\n"
                        "frame,detected,score,x,y,width,height\n"
                        "0,0,,,,,\n"
                        "1,1,0.8,10,20,30,40\n"
                        "3,1,0.95,10,20,30,40\n"
                        "4,0,0.7,10,20,30,40\n"
                        "600,1,0.5,10,20,30,40\n");
  std::size_t ignored = 0;
  const Modality1Trace m = readModality1Csv(in, 2, 560, &ignored);
  ASSERT_EQ(m.scores.size(), 560u);
  EXPECT_EQ(m.stable_from, 2u);
  EXPECT_TRUE(std::isnan(m.scores[0]));
  EXPECT_DOUBLE_EQ(m.scores[1], 0.8);
  EXPECT_TRUE(std::isnan(m.scores[2]));  // no row
  EXPECT_DOUBLE_EQ(m.scores[3], 0.95);
  EXPECT_TRUE(std::isnan(m.scores[4]));  // detected = 0: missing whatever the score
  EXPECT_TRUE(std::isnan(m.scores[559]));
  EXPECT_EQ(ignored, 1u);

  std::istringstream reordered("score,frame,detected\n0.6,5,1\n");
  EXPECT_DOUBLE_EQ(readModality1Csv(reordered, 0).scores[5], 0.6);
}

TEST(Modality1Csv, RejectsMalformedCsv)
{
  auto message = [](const std::string& text) {
    std::istringstream in(text);
    try
    {
      readModality1Csv(in, 300);
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("frame,detected,score\n0,2,0.5\n"), "line 2: detected '2' must be 0 or 1");
  EXPECT_EQ(message("frame,detected,score\n0,1,0.5\n0,1,0.6\n"), "line 3: frame 0 appears twice");
  EXPECT_EQ(message("frame,detected,score\n0,1,nan\n"), "line 2: score 'nan' of a detected frame is not a finite number");
  EXPECT_EQ(message("frame,detected,score\n-1,1,0.5\n"), "line 2: frame '-1' is not a non-negative integer");
  EXPECT_EQ(message("frame,detected,score\n1,1\n"), "line 2: expected 3 columns like the header, found 2");
  EXPECT_EQ(message("frame,score\n"),
            "line 1: the header has no column 'detected' (expected frame,detected,score,x,y,width,height)");
  EXPECT_EQ(message(""), "line 1: no header (expected frame,detected,score,x,y,width,height)");
  EXPECT_EQ(message("# a comment\n\nframe,detected,score\n\n# another\n7,1,0.5\n"), "no error");
}

TEST(Modality1Csv, LoadNamesTheFile)
{
  const std::string path =
      (std::filesystem::temp_directory_path() / ("rf_test_m1_" + std::to_string(::getpid()) + ".csv")).string();
  {
    std::ofstream f(path);
    f << "frame,detected,score\n2,1,0.25\n3,1,x\n";
  }
  try
  {
    loadModality1Csv(path, 1);
    ADD_FAILURE() << "no error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), path + ": line 3: score 'x' of a detected frame is not a finite number");
  }
  {
    std::ofstream f(path);
    f << "frame,detected,score\n2,1,0.25\n";
  }
  const Modality1Trace m = loadModality1Csv(path, 1);
  EXPECT_EQ(m.source, path);
  EXPECT_DOUBLE_EQ(m.scores[2], 0.25);
  std::remove(path.c_str());
  EXPECT_THROW(loadModality1Csv("/nonexistent.csv", 1), std::runtime_error);
}
