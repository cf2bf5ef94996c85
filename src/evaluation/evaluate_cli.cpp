// `evaluate`: the thesis' experiment and the robot scenario suite on the fusion core, on the command line.
#include "reliability_fusion/evaluation/evaluate_cli.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "reliability_fusion/common/parameter_error.h"
#include "reliability_fusion/evaluation/report.h"
#include "reliability_fusion/io/command_line.h"
#include "reliability_fusion/io/csv.h"

namespace reliability_fusion
{

std::string evaluateUsage()
{
  return "usage: evaluate [options]\n"
         "Reproduces the thesis' experiment (docs/method.md section 7) on the fusion core: the simulated modality\n"
         "(patterns 1, 2; four phases of 140 frames) paired with modality 1, the per-frame ground truth, and\n"
         "the method in thesis mode (q = 0), the method with process noise q, the robot mode (docs/method.md\n"
         "section 8), the average and the max baselines on identical inputs. Prints Markdown on stdout: the\n"
         "reading of the thesis' Table 2, the reproduced Table 2 beside it, the thesis' claims checked, a\n"
         "sweep of q, the full grid (p {1, 2} x every condition of Table 2 x theta {0.65, 0.75, 0.85} x\n"
         "W {5, 10} x three priors), each as mean ± std over the seeds, the robot mode on the same protocol,\n"
         "and the robot scenario suite judged for every method.\n"
         "\n"
         "options:\n"
         "  --modality1 SOURCE              'synthetic' (default: the thesis' shape, drawn per seed) or a CSV\n"
         "                                  frame,detected,score,x,y,width,height (score_video); rows with\n"
         "                                  detected = 0 and frames without a row are missing; frames 0-559 used\n"
         "  --modality1-stable-from FRAME   first frame of the CSV trace's stable part (required with a CSV)\n"
         "  --seeds N                       number of seeds, N >= 1 (default 20)\n"
         "  --first-seed S                  seeds S .. S + N - 1 (default 1)\n"
         "  --process-noise Q               q of the method with process noise, >= 0 (default 1e-6)\n"
         "  --sweep Q1,Q2,...|none          values of q for the sweep (default 0,1e-8,1e-7,1e-6,1e-5,1e-4,1e-3)\n"
         "  --epsilon E                     added to every window variance, > 0 (default 1e-6)\n"
         "  --synthetic-stable-std S        std of the synthetic modality 1 in its stable part (default 0.02)\n"
         "  --table2-only                   evaluate only the rows of Table 2, not the full grid\n"
         "  --scenario-seeds N              seeds of the robot scenario suite, from S (default 20; 0: not run)\n"
         "  --data-dir DIR                  the thesis' data: DIR/thesis_table2.csv, DIR/thesis_claims.csv\n"
         "                                  (default: the package's data directory)\n"
         "  --csv FILE                      also write every result as CSV to FILE\n"
         "  --scenario-csv FILE             also write the scenario suite's verdicts (per seed) as CSV to FILE\n"
         "  --traces DIR                    write per-frame traces of the first seed, one CSV per configuration\n"
         "                                  (frame,modality1,simulated,truth,fused,fused_q,average,max,robot),\n"
         "                                  DIR/index.csv, and the scenario suite's first seed:\n"
         "                                  DIR/scenario_steps.csv, scenario_inputs.csv, scenario_phases.csv\n"
         "  --help                          print this text and exit\n"
         "\n"
         "Output is deterministic: the same options give byte-identical output.\n"
         "exit status: 0 ok, 2 bad option or unreadable input (a one-line message on stderr)\n";
}

namespace
{
std::vector<double> parseSweep(const std::string& value)
{
  std::vector<double> sweep;
  if (value == "none")
  {
    return sweep;
  }
  std::string item;
  std::istringstream ss(value);
  while (std::getline(ss, item, ','))
  {
    const double q = optionNumber("--sweep", trim(item));
    if (q < 0.0)
    {
      throw std::invalid_argument(parameterError("--sweep", item, "a list of finite values >= 0, or none"));
    }
    sweep.push_back(q);
  }
  if (sweep.empty())
  {
    throw std::invalid_argument("option --sweep needs a list of values or none");
  }
  return sweep;
}

/// The numeric options, checked against their ranges.
void readNumbers(const CommandLine& cl, EvaluationOptions& o)
{
  if (const auto v = cl.value("--modality1-stable-from"))
  {
    o.stable_from = optionCount("--modality1-stable-from", *v);
    o.stable_from_given = true;
    if (o.stable_from > kExperimentFrames)
      throw std::invalid_argument(parameterError("--modality1-stable-from", *v, "a frame in [0, 560]"));
  }
  o.seeds = cl.count("--seeds", o.seeds);
  if (o.seeds < 1)
    throw std::invalid_argument(parameterError("--seeds", *cl.value("--seeds"), "an integer >= 1"));
  o.first_seed = cl.count("--first-seed", o.first_seed);
  o.scenario_seeds = cl.count("--scenario-seeds", o.scenario_seeds);
  o.process_noise = cl.number("--process-noise", o.process_noise);
  if (o.process_noise < 0.0)
    throw std::invalid_argument(parameterError("--process-noise", *cl.value("--process-noise"), "finite and >= 0"));
  o.epsilon = cl.number("--epsilon", o.epsilon);
  if (!(o.epsilon > 0.0))
    throw std::invalid_argument(parameterError("--epsilon", *cl.value("--epsilon"), "finite and > 0"));
  if (const auto v = cl.value("--synthetic-stable-std"))
  {
    o.synthetic.stable_std = optionNumber("--synthetic-stable-std", *v);
    o.synthetic_given = true;
    if (o.synthetic.stable_std < 0.0)
      throw std::invalid_argument(parameterError("--synthetic-stable-std", *v, "finite and >= 0"));
  }
}

/// The options that only make sense together.
void checkCombinations(const EvaluationOptions& o)
{
  if (o.modality1 != "synthetic" && !o.stable_from_given)
  {
    throw std::invalid_argument("--modality1 " + o.modality1 +
                                " needs --modality1-stable-from FRAME (the first frame of its stable part)");
  }
  if (o.modality1 != "synthetic" && o.synthetic_given)
  {
    throw std::invalid_argument("--synthetic-stable-std is for the synthetic modality 1, not for a CSV trace");
  }
  if (o.modality1 == "synthetic" && o.stable_from_given)
  {
    throw std::invalid_argument("--modality1-stable-from is for a CSV trace; the synthetic trace is stable from "
                                "frame " + std::to_string(o.synthetic.stable_from));
  }
}
}  // namespace

EvaluationOptions parseEvaluateArguments(const std::vector<std::string>& args)
{
  const CommandLine cl(args,
                       { "--modality1", "--modality1-stable-from", "--seeds", "--first-seed", "--process-noise",
                         "--sweep", "--epsilon", "--synthetic-stable-std", "--scenario-seeds", "--data-dir", "--csv",
                         "--scenario-csv", "--traces" },
                       { "--table2-only" });
  if (!cl.positionals().empty())
  {
    throw std::invalid_argument("unexpected argument '" + cl.positionals().front() + "' (see --help)");
  }
  EvaluationOptions o;
  o.help = cl.help();
  o.grid = !cl.flag("--table2-only");
  if (const auto v = cl.value("--modality1"))
  {
    if (v->empty())
      throw std::invalid_argument("option --modality1 needs 'synthetic' or a CSV path");
    o.modality1 = *v;
  }
  readNumbers(cl, o);
  if (const auto v = cl.value("--sweep"))
    o.sweep = parseSweep(*v);
  o.data_dir = cl.value("--data-dir").value_or("");
  o.csv = cl.value("--csv").value_or("");
  o.scenario_csv = cl.value("--scenario-csv").value_or("");
  o.traces = cl.value("--traces").value_or("");
  if (!o.help)
  {
    checkCombinations(o);
  }
  return o;
}

namespace
{
template <typename Writer>
void writeFile(const std::string& path, const Evaluation& ev, Writer writer)
{
  std::ofstream file(path);
  if (!file)
  {
    throw std::runtime_error("cannot write '" + path + "'");
  }
  writer(ev, file);
}

int run(const EvaluationOptions& options, std::ostream& out, std::ostream& err)
{
  const auto start = std::chrono::steady_clock::now();
  const Evaluation ev = evaluate(options);
  writeMarkdown(ev, out);
  out.flush();
  if (!options.csv.empty())
    writeFile(options.csv, ev, &writeCsv);
  if (!options.scenario_csv.empty())
    writeFile(options.scenario_csv, ev, &writeScenarioCsv);
  if (!options.traces.empty())
    writeTraces(ev, options.traces);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  err << "evaluate: " << ev.results.size() << " configurations x " << options.seeds << " seeds x "
      << ev.process_noises.size() << " values of q (+ robot, average, max), modality 1 " << options.modality1;
  if (ev.ignored_rows)
  {
    err << " (" << ev.ignored_rows << " rows at frames >= 560 ignored)";
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", seconds);
  err << "; scenario suite " << ev.scenarios.variants.size() << " variants x " << ev.scenarios.seeds << " seeds; "
      << buf << " s\n";
  return 0;
}
}  // namespace

int evaluateMain(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
  return guardedMain("evaluate", err, [&]() {
    const EvaluationOptions options = parseEvaluateArguments(args);
    if (options.help)
    {
      out << evaluateUsage();
      return 0;
    }
    try
    {
      return run(options, out, err);
    }
    catch (...)
    {
      out.flush();
      throw;
    }
  });
}

}  // namespace reliability_fusion
