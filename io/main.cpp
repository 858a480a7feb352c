// rheo: command-line entry point. Exit codes: 0 success, 2 bad input, 3 numerical failure,
// 1 anything else.
#include <CLI/CLI.hpp>

#include <yaml-cpp/yaml.h>

#include <malloc.h>

#include <csignal>
#include <filesystem>
#include <iostream>

#include "io/build_info.hpp"
#include "io/fileio.hpp"
#include "io/help.hpp"
#include "io/reader.hpp"
#include "io/run_output.hpp"
#include "io/scene.hpp"
#include "io/sweep.hpp"
#include "physics/registry.hpp"
#include "solver/comm.hpp"

namespace {
constexpr int kMaxThreads = 4096;

// Everything the command line can say, filled in by CLI11.
struct Command {
  std::string scene_path, restart_dir;
  std::vector<std::string> sets;
  rheo::RunOptions run;
  bool progress = false, no_progress = false;
  std::string sweep_input, metrics;
  std::vector<std::string> sweeps, sweep_sets, unsets;
  rheo::SweepOptions sweep;
  std::string topic, topic_name, table;
  bool version = false;
  CLI::App* run_cmd = nullptr;
  CLI::App* check_cmd = nullptr;
  CLI::App* sweep_cmd = nullptr;
  CLI::App* help_cmd = nullptr;
};

void add_commands(CLI::App& app, Command& c) {
  app.require_subcommand(0, 1);
  app.add_flag("--version", c.version, "print the version, the commit and the build's options");

  c.run_cmd = app.add_subcommand("run", "run a scene, or continue a run from its checkpoint");
  auto* run = c.run_cmd;
  auto* scene_opt = run->add_option("scene", c.scene_path, "scene file (YAML)");
  auto* restart_opt =
      run->add_option("--restart", c.restart_dir, "continue the run in this folder from its newest checkpoint");
  scene_opt->excludes(restart_opt);
  run->add_option("-o,--output", c.run.outdir, "output folder")->capture_default_str()->excludes(restart_opt);
  run->add_option("--set", c.sets, "override a scene key: key.path=value (value parsed as YAML)");
  run->add_option("--unset", c.unsets, "remove a scene key (applied after every --set): key.path, e.g. effects.buoyancy");
  run->add_option("--threads", c.run.threads, "OpenMP threads (default: all cores; on restart: the checkpoint's)")
      ->check(CLI::Range(1, kMaxThreads));
  run->add_flag("--fixed-threads", c.run.fixed_threads,
                "use --threads threads throughout (default: fewer while other processes share the cores)");
  run->add_flag("-f,--force", c.run.force, "overwrite an earlier run in the output folder");
  run->add_flag("-q,--quiet", c.run.quiet, "log to the output folder only");
  run->add_flag("-v,--verbose", c.run.verbose, "every diagnostic on each log line");
  run->add_flag("--progress", c.progress, "live progress line (default: only when the output is a terminal)");
  run->add_flag("--no-progress", c.no_progress, "no live progress line");

  c.check_cmd = app.add_subcommand("check", "validate a scene and print what it would run");
  c.check_cmd->add_option("scene", c.scene_path, "scene file (YAML)")->required();
  c.check_cmd->add_option("--set", c.sets, "override a scene key: key.path=value");
  c.check_cmd->add_option("--unset", c.unsets, "remove a scene key (applied after every --set): key.path");

  c.sweep_cmd = app.add_subcommand("sweep", "run a scene over the cartesian product of swept keys");
  auto* sweep = c.sweep_cmd;
  sweep->add_option("input", c.sweep_input, "a scene (with --sweep) or a sweep file (YAML with scene and parameters)")
      ->required();
  sweep->add_option("--sweep", c.sweeps, "key.path=v1,v2,... (values parsed as YAML; repeat for more keys)");
  sweep->add_option("--set", c.sweep_sets, "override a key in every case: key.path=value");
  sweep->add_option("--unset", c.unsets, "remove a key in every case (after every --set): key.path");
  sweep->add_option("-o,--output", c.sweep.outdir, "sweep folder (one sub-folder per case)")->capture_default_str();
  sweep->add_option("-j,--jobs", c.sweep.jobs, "cases run at once")->capture_default_str()->check(CLI::Range(1, 4096));
  sweep->add_option("--threads", c.sweep.threads, "threads per case (default: cores / jobs)")
      ->check(CLI::Range(1, kMaxThreads));
  sweep->add_option("--metrics", c.metrics,
                    "thermo.csv columns for summary.csv, comma-separated (default: kinetic_energy)");
  sweep->add_option("--emit", c.sweep.emit, "write a job list instead of running: parallel (GNU parallel) or slurm")
      ->check(CLI::IsMember({"parallel", "slurm"}));
  sweep->add_option("--ranks", c.sweep.ranks,
                    "with --emit slurm: MPI ranks per case, each task started with srun (needs an MPI build)")
      ->check(CLI::Range(1, 1 << 20));
  sweep->add_flag("--summary", c.sweep.summary_only, "only (re)write summary.csv");

  c.help_cmd = app.add_subcommand("help", "describe the effects a scene can list, from their declarations");
  c.help_cmd->add_option("topic", c.topic, "effects")->required()->check(CLI::IsMember({"effects"}));
  c.help_cmd->add_option("name", c.topic_name, "one effect (default: all, and the passes the solver makes from them)");
  c.help_cmd->add_option("--table", c.table, "configs/README.md's Markdown table instead: options or rules")
      ->check(CLI::IsMember({"options", "rules"}));
}

int help(const Command& c) {
  if (!c.table.empty()) {
    rheo::print_effect_table(std::cout, c.table);
    return rheo::kExitOk;
  }
  if (rheo::print_effects(std::cout, c.topic_name)) return rheo::kExitOk;
  std::cerr << "rheo: error: help effects: no effect '" << c.topic_name << "'";
  const std::string near = rheo::did_you_mean(c.topic_name, rheo::effect_names());
  if (!near.empty()) std::cerr << " (did you mean '" << near << "'?)";
  std::cerr << "\n";
  return rheo::kExitBadInput;
}

int sweep(const Command& c) {
  rheo::SweepSpec spec;
  const YAML::Node top = YAML::LoadFile(c.sweep_input);
  if (top.IsMap() && top["parameters"]) spec = rheo::read_sweep_file(c.sweep_input);
  else spec.scene = c.sweep_input;
  for (const auto& s : c.sweep_sets) spec.fixed.push_back(s);
  for (const auto& s : c.sweeps) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "rheo: error: --sweep " << s << ": expected key.path=v1,v2,...\n";
      return rheo::kExitBadInput;
    }
    spec.parameters.emplace_back(s.substr(0, eq), rheo::split_sweep_values(s.substr(eq + 1)));
  }
  if (!c.metrics.empty()) spec.metrics = rheo::split_sweep_values(c.metrics);
  rheo::SweepOptions opt = c.sweep;
  opt.program = std::filesystem::canonical("/proc/self/exe").string();
  return rheo::run_sweep(spec, opt);
}

// Runs the chosen command; exceptions are mapped to exit codes by the caller.
int execute(Command& c) {
  if (*c.help_cmd) return help(c);
  if (c.progress) c.run.progress = 1;
  if (c.no_progress) c.run.progress = 0;
  for (const auto& u : c.unsets) {  // after every --set, in the order given
    c.sets.push_back("!" + u);
    c.sweep_sets.push_back("!" + u);
  }
  if (*c.run_cmd && c.scene_path.empty() && c.restart_dir.empty()) {
    std::cerr << "rheo: error: run: give a scene file, or --restart DIR\n";
    return rheo::kExitBadInput;
  }
  if (*c.run_cmd && !c.restart_dir.empty()) return rheo::restart_run(c.restart_dir, c.sets, c.run);
  if (*c.sweep_cmd) return sweep(c);
  const rheo::Scene scene = rheo::load_scene(c.scene_path, c.sets);
  if (*c.check_cmd) {
    rheo::describe_scene(scene, std::cout);
    return rheo::kExitOk;
  }
  return rheo::run_scene(scene, c.run);
}
}  // namespace

// Every error of a run on several ranks is seen by every rank (the scene, read by each; the
// health check and the time step, agreed by all; the files, written by the root rank, whose
// failures are sent to the others): the root rank reports it and every rank exits with its
// code. A problem with one particle's data that only the rank holding it can see
// (ParticleInputError) is reported by that rank, which then ends them all (Comm::abort).
static int report(int code, const std::string& message, bool everywhere) {
  const rheo::Comm& comm = rheo::Comm::world();
  if (!everywhere && comm.size() > 1) {
    std::cerr << message << std::flush;
    rheo::Comm::abort(code);
  }
  if (comm.root()) std::cerr << message << std::flush;
  return code;
}

static int run_main(int argc, char** argv);

int main(int argc, char** argv) {
  // Blocks up to 16 MB come from the heap and stay there when freed (glibc's defaults: mmap from
  // 128 kB, returned at once): a frame's arrays, the list builds' buffers and the snapshots are
  // allocated anew each time, and every page of a fresh mapping costs a fault. On the PySPH dam
  // break at 1.5 times its spacing (2 threads) a frame took 2.0 ms, 0.9 ms with these, and the
  // loop 0.83 s against 0.74 s (docs/design-measurements.md). Larger blocks are still mapped and
  // returned (configs/dam_break_3d.yaml, 200 steps: peak resident memory 54 MB, 59 MB before).
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  rheo::Comm::init(argc, argv);
  // Only the root rank prints to the terminal (errors apart: report()).
  if (!rheo::Comm::world().root()) std::cout.setstate(std::ios::badbit);
  const int code = run_main(argc, argv);
  rheo::Comm::finalize();
  return code;
}

static int run_main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, which is reported naming the
  // file, instead of killing the process with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"rheo: mixed-phase SPH in the RHEO style"};
  Command c;
  add_commands(app, c);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // A command-line error in the documented form, the program standing for the file.
    std::cerr << "rheo: error: " << e.what() << "\n"
              << "rheo: note: run 'rheo --help' or 'rheo COMMAND --help' for the options\n";
    return rheo::kExitBadInput;
  }
  if (c.version) {
    std::cout << rheo::build_info().line() << "\n";
    return rheo::kExitOk;
  }
  if (app.get_subcommands().empty()) {
    std::cerr << "rheo: error: give a command: run, check, sweep or help\n"
              << "rheo: note: run 'rheo --help' or 'rheo COMMAND --help' for the options\n";
    return rheo::kExitBadInput;
  }
  try {
    return execute(c);
  } catch (const YAML::Exception& e) {
    // A file that cannot be opened has no position (a null mark).
    std::string msg = c.sweep_input;
    if (!e.mark.is_null()) msg += ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    return report(rheo::kExitBadInput, msg + ": error: " + e.msg + "\n", true);
  } catch (const rheo::InputError& e) {
    // Scene errors come as file:line:col lines; one found later (at set-up) is given the file.
    std::string msg = e.what();
    const std::string file = *c.sweep_cmd ? c.sweep_input : c.scene_path.empty() ? c.restart_dir : c.scene_path;
    if (msg.find("error: ") == std::string::npos) msg = file + ": error: " + msg;
    else if (msg.rfind("error: ", 0) == 0) msg = file + ": " + msg;
    if (msg.empty() || msg.back() != '\n') msg += '\n';
    return report(rheo::kExitBadInput, msg, dynamic_cast<const rheo::ParticleInputError*>(&e) == nullptr);
  } catch (const rheo::NumericalFailure& e) {
    return report(rheo::kExitNumerical, std::string("error: numerical failure at ") + e.what() + "\n", true);
  } catch (const rheo::IoError& e) {
    return report(rheo::kExitOther, std::string("error: ") + e.what() + "\n", true);
  } catch (const std::exception& e) {
    return report(rheo::kExitOther, std::string("error: ") + e.what() + "\n", false);
  }
}
