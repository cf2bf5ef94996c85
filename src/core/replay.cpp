#include "reliability_fusion/replay.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "reliability_fusion/csv.h"
#include "reliability_fusion/fusion_core.h"

namespace reliability_fusion
{

namespace
{

double optionDouble(const std::string& option, const std::string& text)
{
  double v = 0.0;
  if (!parseDouble(text, v))
  {
    throw std::invalid_argument("option " + option + ": '" + text + "' is not a number");
  }
  return v;
}

std::size_t optionSize(const std::string& option, const std::string& text)
{
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
  {
    throw std::invalid_argument("option " + option + ": '" + text + "' is not a non-negative integer");
  }
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE)
  {
    throw std::invalid_argument("option " + option + ": '" + text + "' is too large");
  }
  return static_cast<std::size_t>(v);
}

}  // namespace

std::string replayUsage()
{
  return "usage: replay [options] [IN.csv]\n"
         "Fuses per-frame modality scores with reliability-weighted inverse-variance integration\n"
         "(one fusion step per row) and writes the result as CSV on stdout. Reads stdin without IN.csv.\n"
         "\n"
         "input:  stamp,NAME1,NAME2,...   one row per frame; an empty cell = modality missing;\n"
         "        nan, inf or unparsable cells are rejected like missing ones (counted on stderr);\n"
         "        values outside [0, 1] are clamped (counted on stderr)\n"
         "output: stamp,fused,prior_variance,decision,average,max,\n"
         "        then weight_NAME,mean_NAME,variance_NAME for each modality in input order\n"
         "        (prior_variance: the prior variance that entered the step, process noise included)\n"
         "\n"
         "options:\n"
         "  --window N          samples per modality window, N >= 2 (default 5)\n"
         "  --prior-mean M      initial prior mean, in [0, 1] (default 0.5)\n"
         "  --prior-std S       initial prior standard deviation, > 0 (default 0.05)\n"
         "  --epsilon E         added to every window variance, > 0 (default 1e-6)\n"
         "  --process-noise Q   added to the prior variance before each step, >= 0 (default 0 = thesis)\n"
         "  --threshold T       decision threshold theta, in [0, 1] (default 0.75)\n"
         "  --help              print this text and exit\n"
         "\n"
         "exit status: 0 ok, 2 bad option or malformed input (a one-line message on stderr)\n";
}

ReplayOptions parseReplayArguments(const std::vector<std::string>& args)
{
  ReplayOptions options;
  bool have_input = false;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    std::string arg = args[i];
    if (arg == "--help" || arg == "-h")
    {
      options.help = true;
      continue;
    }
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0)
    {
      std::string name = arg;
      std::string value;
      bool have_value = false;
      const auto eq = arg.find('=');
      if (eq != std::string::npos)
      {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
        have_value = true;
      }
      static const char* known[] = { "--window", "--prior-mean", "--prior-std", "--epsilon", "--process-noise",
                                     "--threshold" };
      bool is_known = false;
      for (const char* k : known)
      {
        is_known = is_known || name == k;
      }
      if (!is_known)
      {
        throw std::invalid_argument("unknown option " + name + " (see --help)");
      }
      if (!have_value)
      {
        if (i + 1 >= args.size())
        {
          throw std::invalid_argument("option " + name + " needs a value");
        }
        value = args[++i];
      }
      FusionParameters& p = options.parameters;
      if (name == "--window")
        p.window = optionSize(name, value);
      else if (name == "--prior-mean")
        p.prior_mean = optionDouble(name, value);
      else if (name == "--prior-std")
        p.prior_std = optionDouble(name, value);
      else if (name == "--epsilon")
        p.epsilon = optionDouble(name, value);
      else if (name == "--process-noise")
        p.process_noise = optionDouble(name, value);
      else if (name == "--threshold")
        p.threshold = optionDouble(name, value);
      continue;
    }
    if (arg.size() > 1 && arg[0] == '-' && arg != "-")
    {
      throw std::invalid_argument("unknown option " + arg + " (see --help)");
    }
    if (have_input)
    {
      throw std::invalid_argument("more than one input file given ('" + options.input + "' and '" + arg + "')");
    }
    options.input = arg;
    have_input = true;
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
  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line))
  {
    ++line_number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#')
    {
      continue;
    }
    header = splitCsv(t);
    break;
  }
  if (header.empty())
  {
    throw std::runtime_error("line " + std::to_string(line_number + 1) +
                             ": no header (expected stamp,NAME1,NAME2,...)");
  }
  if (header[0] != "stamp")
  {
    throw std::runtime_error("line " + std::to_string(line_number) + ": header must start with 'stamp', found '" +
                             header[0] + "'");
  }
  if (header.size() < 2)
  {
    throw std::runtime_error("line " + std::to_string(line_number) +
                             ": header names no modality (expected stamp,NAME1,NAME2,...)");
  }
  const std::vector<std::string> names(header.begin() + 1, header.end());
  std::unique_ptr<FusionCore> core;
  try
  {
    core.reset(new FusionCore(parameters, names));
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error("line " + std::to_string(line_number) + ": " + e.what());
  }
  summary.names = names;
  summary.rejected.assign(names.size(), 0);
  summary.clamped.assign(names.size(), 0);

  out << "stamp,fused,prior_variance,decision,average,max";
  for (const auto& n : names)
  {
    out << ",weight_" << n << ",mean_" << n << ",variance_" << n;
  }
  out << "\n";

  while (std::getline(in, line))
  {
    ++line_number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#')
    {
      continue;
    }
    const std::vector<std::string> cells = splitCsv(t);
    if (cells.size() != header.size())
    {
      throw std::runtime_error("line " + std::to_string(line_number) + ": expected " + std::to_string(header.size()) +
                               " columns like the header, found " + std::to_string(cells.size()));
    }
    for (std::size_t m = 0; m < names.size(); ++m)
    {
      const std::string& cell = cells[m + 1];
      if (cell.empty())
      {
        continue;  // missing at this frame
      }
      double value = 0.0;
      if (!parseDouble(cell, value))
      {
        ++summary.rejected[m];
        continue;
      }
      const ScoreStatus status = core->addScore(m, value);
      if (status == ScoreStatus::Rejected)
      {
        ++summary.rejected[m];
      }
      else if (status == ScoreStatus::Clamped)
      {
        ++summary.clamped[m];
      }
    }
    const FusionResult r = core->step();
    ++summary.rows;
    out << cells[0] << ',' << formatNumber(r.fused) << ',' << formatNumber(r.prior_variance) << ','
        << (r.detected ? 1 : 0) << ',' << formatNumber(r.average) << ',' << formatNumber(r.maximum);
    for (const auto& mr : r.modalities)
    {
      if (mr.present)
      {
        out << ',' << formatNumber(mr.weight) << ',' << formatNumber(mr.mean) << ',' << formatNumber(mr.variance);
      }
      else
      {
        out << ",,,";
      }
    }
    out << "\n";
  }
  return summary;
}

int replayMain(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err)
{
  ReplayOptions options;
  try
  {
    options = parseReplayArguments(args);
  }
  catch (const std::exception& e)
  {
    err << "replay: " << e.what() << "\n";
    return 2;
  }
  if (options.help)
  {
    out << replayUsage();
    return 0;
  }
  std::ifstream file;
  std::istream* input = &in;
  const std::string source = options.input.empty() || options.input == "-" ? "<stdin>" : options.input;
  if (!options.input.empty() && options.input != "-")
  {
    file.open(options.input);
    if (!file)
    {
      err << "replay: cannot open '" << options.input << "'\n";
      return 2;
    }
    input = &file;
  }
  try
  {
    const ReplaySummary s = runReplay(*input, out, options.parameters);
    out.flush();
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
    err << "\n";
  }
  catch (const std::exception& e)
  {
    out.flush();
    err << "replay: " << source << ": " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace reliability_fusion
