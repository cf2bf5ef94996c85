#include "reliability_fusion/io/command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <ostream>
#include <stdexcept>

#include <sys/stat.h>

#include "reliability_fusion/io/csv.h"

namespace reliability_fusion
{

CommandLine::CommandLine(const std::vector<std::string>& args, const std::set<std::string>& with_value,
                         const std::set<std::string>& flags)
{
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h")
    {
      help_ = true;
      continue;
    }
    if (arg.size() < 2 || arg[0] != '-' || arg == "-")
    {
      positionals_.push_back(arg);
      continue;
    }
    const auto eq = arg.find('=');
    const std::string name = arg.substr(0, eq);
    if (flags.count(name))
    {
      if (eq != std::string::npos)
      {
        throw std::invalid_argument("option " + name + " takes no value");
      }
      flags_.insert(name);
      continue;
    }
    if (!with_value.count(name))
    {
      throw std::invalid_argument("unknown option " + name + " (see --help)");
    }
    if (eq != std::string::npos)
    {
      options_.emplace_back(name, arg.substr(eq + 1));
    }
    else if (i + 1 < args.size())
    {
      options_.emplace_back(name, args[++i]);
    }
    else
    {
      throw std::invalid_argument("option " + name + " needs a value");
    }
  }
}

std::optional<std::string> CommandLine::value(const std::string& name) const
{
  for (auto it = options_.rbegin(); it != options_.rend(); ++it)
  {
    if (it->first == name)
    {
      return it->second;
    }
  }
  return std::nullopt;
}

double CommandLine::number(const std::string& name, double fallback) const
{
  const auto v = value(name);
  return v ? optionNumber(name, *v) : fallback;
}

std::size_t CommandLine::count(const std::string& name, std::size_t fallback) const
{
  const auto v = value(name);
  return v ? optionCount(name, *v) : fallback;
}

double optionNumber(const std::string& name, const std::string& text)
{
  double v = 0.0;
  if (!parseDouble(trim(text), v) || !std::isfinite(v))
  {
    throw std::invalid_argument("option " + name + ": '" + text + "' is not a finite number");
  }
  return v;
}

std::size_t optionCount(const std::string& name, const std::string& text)
{
  const std::string t = trim(text);
  if (t.empty() || t.size() > 16 || t.find_first_not_of("0123456789") != std::string::npos)
  {
    throw std::invalid_argument("option " + name + ": '" + text + "' is not a non-negative integer");
  }
  const unsigned long long v = std::strtoull(t.c_str(), nullptr, 10);
  if (v > (1ULL << 53))
  {
    throw std::invalid_argument("option " + name + ": '" + text + "' is too large");
  }
  return static_cast<std::size_t>(v);
}

void requireRegularFile(const std::string& path)
{
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
  {
    throw std::runtime_error("'" + path + "': no such file");
  }
  if (S_ISDIR(st.st_mode))
  {
    throw std::runtime_error("'" + path + "' is a directory, not a file");
  }
  if (!S_ISREG(st.st_mode))
  {
    throw std::runtime_error("'" + path + "' is not a regular file");
  }
}

int guardedMain(const std::string& tool, std::ostream& err, const std::function<int()>& body)
{
  try
  {
    return body();
  }
  catch (const std::bad_alloc&)
  {
    err << tool << ": out of memory (an input beyond the documented limits?)\n";
  }
  catch (const std::exception& e)
  {
    err << tool << ": " << e.what() << "\n";
  }
  catch (...)
  {
    err << tool << ": unknown error\n";
  }
  return 2;
}

}  // namespace reliability_fusion
