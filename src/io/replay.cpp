#include "reliability_fusion/io/replay.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>

#include "reliability_fusion/fusion/fusion_core.h"
#include "reliability_fusion/io/command_line.h"
#include "reliability_fusion/io/csv.h"

namespace reliability_fusion
{

std::string replayUsage()
{
  return "usage: replay [options] [IN.csv]\n"
         "Fuses per-frame modality scores with reliability-weighted inverse-variance integration and\n"
         "writes the result as CSV on stdout (one fusion step per row, at the row's stamp). Reads stdin\n"
         "without IN.csv.\n"
         "\n"
         "input:  stamp,NAME1,NAME2,...   one row per frame; stamp in seconds (a finite number; a stamp\n"
         "        that goes backwards resets the fusion, like a clock jump); a cell is a score (values\n"
         "        outside [0, 1] are clamped), '-' = the scorer saw nobody (detected = false), empty = no\n"
         "        score from that modality; nan, inf or unparsable cells are rejected (counted on stderr)\n"
         "output: stamp,fused,prior_variance,decision,average,max,\n"
         "        then weight_NAME,mean_NAME,variance_NAME for each modality in input order\n"
         "        (prior_variance: the prior variance that entered the step, process noise included);\n"
         "        --mode robot adds level (0 clear, 1 slow, 2 brake) and upper_bound at the end\n"
         "\n"
         "options:\n"
         "  --mode thesis|robot       the estimator (default thesis: eqs. 7-11 exactly)\n"
         "  --window N                samples per modality window, N in [2, 1000000] (default 5, robot 12)\n"
         "  --prior-mean M            initial prior mean, in [0, 1] (default 0.5)\n"
         "  --prior-std S             initial prior standard deviation, in [1e-6, 10] (default 0.05, robot 0.5)\n"
         "  --epsilon E               added to every window variance, in [1e-12, 1] (default 1e-6)\n"
         "  --threshold T             decision threshold theta, in [0, 1] (default 0.75)\n"
         "  --slow-threshold T        level SLOW at and above, in [0, 1] (default 0.3)\n"
         "  --brake-threshold T       level BRAKE at and above, in [slow threshold, 1] (default 0.7)\n"
         "  --timeout S               a modality older than S seconds is stale (default 0.5)\n"
         "  --no-detection P          '-' cells: auto (missing in thesis mode, zero in robot mode),\n"
         "                            missing or zero (default auto)\n"
         "  --process-noise Q         thesis: added to the prior variance before each step, in [0, 1] (default 0)\n"
         "  --process-noise-rate R    robot: score variance added per second, in [1e-4, 100] (default 0.5)\n"
         "  --jump-gate G             robot: a score G innovation stds away is a change of the scene, in [0, 10]\n"
         "                            (default 2.5; 0: off)\n"
         "  --variance-floor F        robot: least variance of a modality's score, in [1e-4, 0.25] (default 0.005)\n"
         "  --clear-confidence Z      robot: CLEAR needs mean + Z std < slow threshold, in [0, 10] (default 2)\n"
         "  --blind-level L           robot: level while every modality is stale, slow or brake (default slow)\n"
         "  --help                    print this text and exit\n"
         "\n"
         "exit status: 0 ok, 2 bad option or malformed input (a one-line message on stderr)\n";
}

namespace
{
const std::set<std::string> kReplayOptions = { "--mode", "--window", "--prior-mean", "--prior-std", "--epsilon",
                                               "--threshold", "--slow-threshold", "--brake-threshold", "--timeout",
                                               "--no-detection", "--process-noise", "--process-noise-rate", "--jump-gate",
                                               "--variance-floor", "--clear-confidence", "--blind-level" };

void applyOption(FusionParameters& p, const std::string& name, const std::string& value)
{
  if (name == "--window")
    p.window = optionCount(name, value);
  else if (name == "--prior-mean")
    p.prior_mean = optionNumber(name, value);
  else if (name == "--prior-std")
    p.prior_std = optionNumber(name, value);
  else if (name == "--epsilon")
    p.epsilon = optionNumber(name, value);
  else if (name == "--threshold")
    p.threshold = optionNumber(name, value);
  else if (name == "--slow-threshold")
    p.slow_threshold = optionNumber(name, value);
  else if (name == "--brake-threshold")
    p.brake_threshold = optionNumber(name, value);
  else if (name == "--timeout")
    p.timeout = optionNumber(name, value);
  else if (name == "--process-noise")
    p.process_noise = optionNumber(name, value);
  else if (name == "--process-noise-rate")
    p.process_noise_rate = optionNumber(name, value);
  else if (name == "--jump-gate")
    p.jump_gate = optionNumber(name, value);
  else if (name == "--variance-floor")
    p.variance_floor = optionNumber(name, value);
  else if (name == "--clear-confidence")
    p.clear_confidence = optionNumber(name, value);
  else if (name == "--no-detection" && !parseNoDetection(value, p.no_detection))
    throw std::invalid_argument(parameterError("--no-detection", "'" + value + "'", "auto, missing or zero"));
  else if (name == "--blind-level" && !parseBlindLevel(value, p.blind_level))
    throw std::invalid_argument(parameterError("--blind-level", "'" + value + "'", "slow or brake"));
}

bool isPrintableName(const std::string& name)
{
  for (char c : name)
  {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
    {
      return false;
    }
  }
  return !name.empty();
}

std::string lineError(std::size_t line, const std::string& what)
{
  return "line " + std::to_string(line) + ": " + what;
}

/// The modality names of the header line (validated).
std::vector<std::string> readHeader(std::istream& in, std::size_t& line_number)
{
  std::vector<std::string> header;
  if (readCsvRow(in, line_number, header))
  {
    if (header[0] != "stamp")
    {
      throw std::runtime_error(lineError(line_number, "header must start with 'stamp', found '" + header[0] + "'"));
    }
    if (header.size() < 2)
    {
      throw std::runtime_error(lineError(line_number, "header names no modality (expected stamp,NAME1,NAME2,...)"));
    }
    if (header.size() - 1 > kMaxReplayModalities)
    {
      throw std::runtime_error(lineError(line_number, std::to_string(header.size() - 1) +
                                                          " modalities: at most 256 are allowed"));
    }
    for (std::size_t i = 1; i < header.size(); ++i)
    {
      if (!isPrintableName(header[i]))
      {
        throw std::runtime_error(lineError(line_number, "column " + std::to_string(i + 1) +
                                                            ": a modality name must be non-empty printable text"));
      }
    }
    return std::vector<std::string>(header.begin() + 1, header.end());
  }
  throw std::runtime_error(lineError(line_number + 1, "no header (expected stamp,NAME1,NAME2,...)"));
}

void writeRow(std::ostream& out, const std::string& stamp, const FusionResult& r)
{
  out << stamp << ',' << formatNumber(r.fused) << ',' << formatNumber(r.prior_variance) << ','
      << (r.detected ? 1 : 0) << ',' << formatNumber(r.average) << ',' << formatNumber(r.maximum);
  for (const auto& mr : r.modalities)
  {
    if (mr.present)
      out << ',' << formatNumber(mr.weight) << ',' << formatNumber(mr.mean) << ',' << formatNumber(mr.variance);
    else
      out << ",,,";
  }
  if (r.mode == FusionMode::Robot)
  {
    out << ',' << static_cast<int>(r.level) << ',' << formatNumber(r.upper_bound);
  }
  out << "\n";
}
}  // namespace

ReplayOptions parseReplayArguments(const std::vector<std::string>& args)
{
  const CommandLine cl(args, kReplayOptions);
  ReplayOptions options;
  options.help = cl.help();
  if (cl.positionals().size() > 1)
  {
    throw std::invalid_argument("more than one input file given ('" + cl.positionals()[0] + "' and '" +
                                cl.positionals()[1] + "')");
  }
  if (!cl.positionals().empty())
  {
    options.input = cl.positionals()[0];
  }
  FusionMode mode = FusionMode::Thesis;
  if (const auto m = cl.value("--mode"); m && !parseFusionMode(*m, mode))
  {
    throw std::invalid_argument(parameterError("--mode", "'" + *m + "'", "thesis or robot"));
  }
  options.parameters = FusionParameters::defaults(mode);
  for (const auto& [name, value] : cl.options())
  {
    applyOption(options.parameters, name, value);
  }
  if (!options.help)
  {
    options.parameters.validate();
  }
  return options;
}

std::string formatNumber(double value)
{
  if (std::isnan(value))
  {
    return "";
  }
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.15g", value);
  return buf;
}

ReplaySummary runReplay(std::istream& in, std::ostream& out, const FusionParameters& parameters)
{
  ReplaySummary summary;
  std::size_t line_number = 0;
  const std::vector<std::string> names = readHeader(in, line_number);
  std::unique_ptr<FusionCore> core;
  try
  {
    core.reset(new FusionCore(parameters, names));
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(lineError(line_number, e.what()));
  }
  summary.names = names;
  summary.rejected.assign(names.size(), 0);
  summary.clamped.assign(names.size(), 0);
  summary.not_detected.assign(names.size(), 0);

  out << "stamp,fused,prior_variance,decision,average,max";
  for (const auto& n : names)
  {
    out << ",weight_" << n << ",mean_" << n << ",variance_" << n;
  }
  out << (parameters.mode == FusionMode::Robot ? ",level,upper_bound\n" : "\n");

  std::vector<std::string> cells;
  while (readCsvRow(in, line_number, cells))
  {
    if (cells.size() != names.size() + 1)
    {
      throw std::runtime_error(lineError(line_number, "expected " + std::to_string(names.size() + 1) +
                                                          " columns like the header, found " +
                                                          std::to_string(cells.size())));
    }
    double stamp = 0.0;
    if (!parseDouble(cells[0], stamp) || !std::isfinite(stamp))
    {
      throw std::runtime_error(lineError(line_number, "stamp '" + cells[0] + "' is not a finite number of seconds"));
    }
    for (std::size_t m = 0; m < names.size(); ++m)
    {
      const std::string& cell = cells[m + 1];
      if (cell.empty())
      {
        continue;  // no score from this modality at this frame
      }
      ScoreInput input;
      input.stamp = stamp;
      input.detected = cell != "-";
      if (input.detected && !parseDouble(cell, input.score))
      {
        input.score = std::numeric_limits<double>::quiet_NaN();  // unparsable: rejected like NaN
      }
      const InputStatus status = core->addScore(m, input, stamp);
      summary.rejected[m] += isRejected(status) ? 1 : 0;
      summary.clamped[m] += status == InputStatus::Clamped ? 1 : 0;
      summary.not_detected[m] += status == InputStatus::NotDetected ? 1 : 0;
    }
    const FusionResult r = core->step(stamp);
    ++summary.rows;
    writeRow(out, cells[0], r);
  }
  summary.time_jumps = core->timeJumps();
  return summary;
}

namespace
{
void writeSummary(std::ostream& err, const ReplaySummary& s)
{
  err << "replay: " << s.rows << " rows, " << s.names.size() << " modalities; rejected (nan, inf, unparsable):";
  for (std::size_t m = 0; m < s.names.size(); ++m)
  {
    err << (m ? ", " : " ") << s.names[m] << ' ' << s.rejected[m];
  }
  err << "; clamped to [0, 1]:";
  for (std::size_t m = 0; m < s.names.size(); ++m)
  {
    err << (m ? ", " : " ") << s.names[m] << ' ' << s.clamped[m];
  }
  err << "; not detected:";
  for (std::size_t m = 0; m < s.names.size(); ++m)
  {
    err << (m ? ", " : " ") << s.names[m] << ' ' << s.not_detected[m];
  }
  if (s.time_jumps)
  {
    err << "; stamps went backwards " << s.time_jumps << " time(s) (reset)";
  }
  err << "\n";
}
}  // namespace

int replayMain(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err)
{
  return guardedMain("replay", err, [&]() {
    const ReplayOptions options = parseReplayArguments(args);
    if (options.help)
    {
      out << replayUsage();
      return 0;
    }
    std::ifstream file;
    std::istream* input = &in;
    const bool from_stdin = options.input.empty() || options.input == "-";
    const std::string source = from_stdin ? "<stdin>" : options.input;
    if (!from_stdin)
    {
      requireRegularFile(options.input);
      file.open(options.input, std::ios::binary);
      if (!file)
      {
        throw std::runtime_error("cannot open '" + options.input + "'");
      }
      input = &file;
    }
    try
    {
      const ReplaySummary s = runReplay(*input, out, options.parameters);
      out.flush();
      writeSummary(err, s);
    }
    catch (const std::exception& e)
    {
      out.flush();
      throw std::runtime_error(source + ": " + e.what());
    }
    return 0;
  });
}

}  // namespace reliability_fusion
