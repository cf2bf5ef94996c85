#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "reliability_fusion/io/command_line.h"
#include "reliability_fusion/io/csv.h"

using namespace reliability_fusion;

TEST(CommandLine, OptionsFlagsAndPositionals)
{
  const CommandLine cl({ "--window", "7", "in.csv", "--mode=robot", "--quiet", "-", "--window=9" },
                       { "--window", "--mode" }, { "--quiet" });
  EXPECT_FALSE(cl.help());
  EXPECT_TRUE(cl.flag("--quiet"));
  EXPECT_EQ(cl.value("--mode").value(), "robot");
  EXPECT_EQ(cl.count("--window", 5), 9u) << "the last one wins";
  EXPECT_EQ(cl.options().size(), 3u);
  EXPECT_EQ(cl.positionals(), (std::vector<std::string>{ "in.csv", "-" }));
  EXPECT_DOUBLE_EQ(cl.number("--absent", 0.25), 0.25);
  EXPECT_TRUE(CommandLine({ "-h" }, {}).help());
}

TEST(CommandLine, BadArgumentsGiveOneLineMessages)
{
  const auto message = [](const std::vector<std::string>& args) {
    try
    {
      CommandLine cl(args, { "--window" }, { "--quiet" });
      cl.count("--window", 0);
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({ "--bogus" }), "unknown option --bogus (see --help)");
  EXPECT_EQ(message({ "--window" }), "option --window needs a value");
  EXPECT_EQ(message({ "--quiet=1" }), "option --quiet takes no value");
  EXPECT_EQ(message({ "--window", "-3" }), "option --window: '-3' is not a non-negative integer");
  EXPECT_EQ(message({ "--window", "99999999999999999" }), "option --window: '99999999999999999' is not a non-negative integer");
  EXPECT_THROW(optionNumber("--x", "nan"), std::invalid_argument);
  EXPECT_THROW(optionNumber("--x", "1e999"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(optionNumber("--x", " 0.5 "), 0.5);
}

TEST(CommandLine, GuardedMainTurnsExceptionsIntoExitTwo)
{
  std::ostringstream err;
  EXPECT_EQ(guardedMain("tool", err, []() -> int { throw std::runtime_error("'x.csv': broken"); }), 2);
  EXPECT_EQ(err.str(), "tool: 'x.csv': broken\n");
  std::ostringstream err2;
  EXPECT_EQ(guardedMain("tool", err2, []() -> int { throw std::bad_alloc(); }), 2);
  EXPECT_NE(err2.str().find("out of memory"), std::string::npos);
  EXPECT_EQ(guardedMain("tool", err, []() { return 0; }), 0);
}

TEST(CommandLine, RequireRegularFile)
{
  EXPECT_THROW(requireRegularFile("/nonexistent/file"), std::runtime_error);
  try
  {
    requireRegularFile("/tmp");
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), "'/tmp' is a directory, not a file");
  }
  EXPECT_THROW(requireRegularFile("/dev/null"), std::runtime_error);
}

TEST(Csv, ReadLineAcceptsEveryLineEnd)
{
  std::istringstream in("a,b\nc\r\nd\re");
  std::string line;
  std::vector<std::string> lines;
  while (readLine(in, line))
    lines.push_back(line);
  EXPECT_EQ(lines, (std::vector<std::string>{ "a,b", "c", "d", "e" }));
}

TEST(Csv, ReadLineRefusesAHugeLine)
{
  std::istringstream in(std::string(kMaxLineLength + 10, 'x'));
  std::string line;
  EXPECT_THROW(readLine(in, line), std::runtime_error);
}

TEST(Csv, SplitTrimAndParse)
{
  EXPECT_EQ(splitCsv(" a , b,"), (std::vector<std::string>{ "a", "b", "" }));
  double v = 0.0;
  EXPECT_TRUE(parseDouble("0.25", v));
  EXPECT_FALSE(parseDouble("0.25x", v));
  EXPECT_FALSE(parseDouble(std::string("0.5\0", 4), v)) << "a NUL byte is not part of a number";
}
