// The leg model: the calibrated defaults, the YAML file scripts/calibrate-laser writes (the
// committed one must hold the compiled-in numbers), and clear errors for bad models.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "reliability_fusion/laser/segment_features.h"

using namespace reliability_fusion;

namespace
{
std::string write(const std::string& name, const std::string& text)
{
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path)
{
  try
  {
    readLegModel(path);
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(LegModel, TheDefaultsAreTheCommittedCalibration)
{
  const LegModel d = defaultLegModel();
  EXPECT_NO_THROW(d.validate());
  const LegModel y = readLegModel(LASER_MODEL_YAML);
  ASSERT_EQ(d.leg_weights.size(), kLegTerms);
  for (std::size_t i = 0; i < kLegTerms; ++i)
    EXPECT_FLOAT_EQ(d.leg_weights[i], y.leg_weights[i]) << "config/laser_model.yaml and leg_model_defaults.h differ";
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_FLOAT_EQ(d.pair_weights[i], y.pair_weights[i]);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_FLOAT_EQ(d.single_weights[i], y.single_weights[i]);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_FLOAT_EQ(d.track_weights[i], y.track_weights[i]);
  // what the calibration found, in words: a track that moves is more of a person, the more so
  // the more leg-like its candidates; a still one is unlikely to be one
  EXPECT_LT(d.track_weights[0], -2.0f);
  EXPECT_GT(d.track_weights[1], 0.0f);
  EXPECT_GT(d.track_weights[2], 0.0f);
  EXPECT_GT(d.pair_weights[1], 0.0f) << "better legs, better pair";
  EXPECT_LT(d.pair_weights[3] + d.pair_weights[4], 0.0f) << "legs a metre apart are unlikely one person";
}

TEST(LegModel, AFileReadsWithCommentsAndOtherKeys)
{
  const std::string path = write("model_ok.yaml",
                                 "# a comment\n"
                                 "name: test\n"
                                 "leg_weights: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14.5]  # trailing\n"
                                 "pair_weights: [0, 1, 0, 0, -1e-1]\n"
                                 "single_weights: [-1, 1]\n"
                                 "track_weights: [0, 1, 0, 0]\n");
  const LegModel m = readLegModel(path);
  EXPECT_FLOAT_EQ(m.leg_weights[13], 14.5f);
  EXPECT_FLOAT_EQ(m.pair_weights[4], -0.1f);
  EXPECT_FLOAT_EQ(m.single_weights[0], -1.0f);
}

TEST(LegModel, BadFilesAreRefusedNamingTheFile)
{
  EXPECT_NE(errorOf("/nonexistent/model.yaml").find("cannot read the leg model '/nonexistent/model.yaml'"),
            std::string::npos);
  const std::string missing = write("model_missing.yaml", "leg_weights: [1, 2]\n");
  EXPECT_NE(errorOf(missing).find(missing), std::string::npos);
  EXPECT_NE(errorOf(missing).find("has no pair_weights"), std::string::npos);
  const std::string garbled = write("model_garbled.yaml", "leg_weights: [1, two, 3]\n");
  EXPECT_NE(errorOf(garbled).find("line 1: leg_weights is not a [list] of numbers"), std::string::npos);
  const std::string short_list = write("model_short.yaml",
                                       "leg_weights: [1, 2]\npair_weights: [0, 1, 0, 0, 0]\n"
                                       "single_weights: [0, 1]\ntrack_weights: [0, 1, 0, 0]\n");
  EXPECT_NE(errorOf(short_list).find("leg_weights = a list of 2 numbers is out of range"), std::string::npos);
}

TEST(LegModel, ValidateNamesTheList)
{
  LegModel m = defaultLegModel();
  m.single_weights.push_back(1.0f);
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m = defaultLegModel();
  m.track_weights[1] = std::nanf("");
  try
  {
    m.validate();
    ADD_FAILURE() << "a NaN weight passed";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("track_weights"), std::string::npos);
  }
}
