#include "io/sweep.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "io/reader.hpp"
#include "io/run_output.hpp"
#include "io/scene.hpp"
#include "solver/comm.hpp"

extern char** environ;

namespace rheo {

namespace fs = std::filesystem;

std::vector<std::string> split_sweep_values(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (const char ch : text) {
    if (ch == '[' || ch == '{') ++depth;
    if (ch == ']' || ch == '}') --depth;
    if (ch == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

namespace {

struct Case {
  std::string name;
  fs::path dir;
  std::vector<std::string> values;  // one per parameter, as given
  int exit_code = -1;               // of a run started by this call; -1: not run now
};

std::string read_line(const fs::path& p) {
  std::ifstream f(p);
  std::string s;
  std::getline(f, s);
  return s;
}

// The last "total (wall)" of a case's log: the wall time of its (last) run.
std::string wall_seconds(const fs::path& dir) {
  std::ifstream f(dir / "log.txt");
  std::string line, found;
  while (std::getline(f, line))
    if (line.rfind("total (wall)", 0) == 0) {
      std::istringstream is(line.substr(12));
      is >> found;
    }
  return found;
}

// Final values of the chosen thermo.csv columns ("" where absent).
std::vector<std::string> final_metrics(const fs::path& dir, const std::vector<std::string>& metrics) {
  std::ifstream f(dir / "thermo.csv");
  std::string header, line, last;
  std::getline(f, header);
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  auto split = [](const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    for (std::string x; std::getline(ss, x, ',');) v.push_back(x);
    return v;
  };
  const auto names = split(header), values = split(last);
  std::vector<std::string> out;
  for (const auto& m : metrics) {
    std::string v;
    for (std::size_t k = 0; k < names.size() && k < values.size(); ++k)
      if (names[k] == m) v = values[k];
    out.push_back(v);
  }
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void write_summary(const SweepSpec& spec, const fs::path& out, const std::vector<Case>& cases) {
  std::string text = "case,dir";
  for (const auto& [key, values] : spec.parameters) text += "," + csv_field(key);
  text += ",status,exit_code,wall_seconds";
  for (const auto& m : spec.metrics) text += "," + csv_field(m);
  text += "\n";
  for (const Case& c : cases) {
    std::string status = read_line(c.dir / "status");
    int code = c.exit_code;
    if (code < 0) code = status == "finished" ? 0 : status == "failed" ? 3 : status == "interrupted" || status == "error" ? 1 : -1;
    if (status != "finished" && status != "failed") status = status == "interrupted" || status == "error" ? status : (c.exit_code > 0 ? "failed" : "pending");
    text += csv_field(c.name) + "," + csv_field(c.dir.string());
    for (const auto& v : c.values) text += "," + csv_field(v);
    text += "," + status + "," + (code >= 0 ? std::to_string(code) : std::string()) + "," + wall_seconds(c.dir);
    for (const auto& m : final_metrics(c.dir, spec.metrics)) text += "," + csv_field(m);
    text += "\n";
  }
  const fs::path tmp = out / "summary.csv.tmp";
  {
    std::ofstream f(tmp);
    f << text;
  }
  fs::rename(tmp, out / "summary.csv");
}

std::string shell_quote(const std::string& s) {
  if (s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./-=") == std::string::npos)
    return s;
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The command line of one case: a fresh run, or a restart of an interrupted one.
std::vector<std::string> case_command(const SweepOptions& o, const Case& c, int threads) {
  const std::string status = read_line(c.dir / "status");
  std::vector<std::string> args = {o.program, "run"};
  if ((status == "interrupted" || status == "error") && fs::is_directory(c.dir / "checkpoints")) {
    args.insert(args.end(), {"--restart", c.dir.string()});
  } else {
    args.insert(args.end(), {(c.dir / "scene.yaml").string(), "-o", c.dir.string(), "--force"});
  }
  args.insert(args.end(), {"-q", "--threads", std::to_string(threads)});
  return args;
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& console) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, console.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
  return pid;
}

std::string describe_case(const SweepSpec& spec, const Case& c) {
  std::string s;
  for (std::size_t k = 0; k < spec.parameters.size(); ++k)
    s += (k ? " " : "") + spec.parameters[k].first + "=" + c.values[k];
  return s;
}

}  // namespace

SweepSpec read_sweep_file(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": error: cannot open the sweep file\n");
  } catch (const YAML::Exception& ex) {
    throw InputError(fmt::format("{}:{}:{}: error: {}\n", path, ex.mark.line + 1, ex.mark.column + 1, ex.msg));
  }
  ErrorList errors(path);
  SweepSpec s;
  YAML::Node resolved(YAML::NodeType::Map);
  MapReader r(errors, root, "", resolved, 3);
  if (const auto scene = r.text("scene")) {
    const fs::path p(*scene);
    s.scene = p.is_absolute() ? p.string() : (fs::path(path).parent_path() / p).string();
  }
  s.fixed = r.strings("set", {});
  s.metrics = r.strings("metrics", {"kinetic_energy"});
  r.touch("parameters");
  const YAML::Node params = r.raw("parameters");
  if (!params.IsMap() || params.size() == 0) {
    r.require(false, "parameters", "expected a map of key.path: [values], got " + describe(params));
  } else {
    for (const auto& kv : params) {
      const std::string key = kv.first.Scalar();
      std::vector<std::string> values;
      if (kv.second.IsSequence() && kv.second.size() > 0) {
        for (const auto& v : kv.second) values.push_back(v.IsScalar() ? v.Scalar() : yaml_text(v, true));
      } else {
        errors.add(kv.second.Mark(), "parameters." + key, "expected a non-empty list of values, got " + describe(kv.second));
      }
      s.parameters.emplace_back(key, values);
    }
  }
  r.finish();
  if (!errors.empty()) throw SceneError(errors.messages());
  return s;
}

namespace {
// The cases of the cartesian product, the last key varying fastest, each with its resolved
// scene; every case's scene errors are reported together.
std::vector<Case> expand_cases(const SweepSpec& spec, const fs::path& out, std::vector<std::string>& resolved) {
  std::size_t total = 1;
  for (const auto& p : spec.parameters) total *= p.second.size();
  if (spec.parameters.empty() || total == 0) throw InputError("error: sweep: nothing to sweep (give --sweep key=v1,v2,...)\n");
  std::vector<Case> cases(total);
  const int width = total > 1000 ? 4 : 3;
  std::vector<std::string> problems;
  resolved.assign(total, "");
  for (std::size_t k = 0; k < total; ++k) {
    Case& c = cases[k];
    c.name = fmt::format("case_{:0{}d}", k, width);
    c.dir = out / c.name;
    std::size_t rest = k;
    c.values.resize(spec.parameters.size());
    for (std::size_t q = spec.parameters.size(); q-- > 0;) {
      const auto& values = spec.parameters[q].second;
      c.values[q] = values[rest % values.size()];
      rest /= values.size();
    }
    std::vector<std::string> sets = spec.fixed;
    for (std::size_t q = 0; q < spec.parameters.size(); ++q) sets.push_back(spec.parameters[q].first + "=" + c.values[q]);
    try {
      const Scene sc = load_scene(spec.scene, sets);
      resolved[k] = "# " + c.name + " of a sweep over " + spec.scene + ": " + describe_case(spec, c) + "\n" +
                    yaml_text(sc.resolved) + "\n";
    } catch (const InputError& e) {
      problems.push_back("in " + c.name + " (" + describe_case(spec, c) + "):\n" + e.what());
    }
  }
  if (!problems.empty()) {
    std::string all;
    for (const auto& p : problems) all += p;
    throw InputError(all);
  }
  return cases;
}

// Case folders with their scene.yaml; a folder that holds another case's scene is not reused.
void prepare_case_folders(const std::vector<Case>& cases, const std::vector<std::string>& resolved) {
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const fs::path scene = cases[k].dir / "scene.yaml";
    if (fs::exists(scene)) {
      std::ifstream f(scene);
      std::stringstream ss;
      ss << f.rdbuf();
      if (ss.str() != resolved[k])
        throw InputError(scene.string() + ": error: holds a different case of another sweep; choose another -o\n");
    }
  }
  for (std::size_t k = 0; k < cases.size(); ++k) {
    fs::create_directories(cases[k].dir);
    const fs::path scene = cases[k].dir / "scene.yaml";
    if (!fs::exists(scene)) {
      std::ofstream f(scene);
      f << resolved[k];
    }
  }
}

// A job list instead of running: one command line per case for GNU parallel, or a Slurm array.
void emit_jobs(const SweepOptions& o, const fs::path& out, const std::vector<Case>& cases, int jobs, int threads) {
  const fs::path abs = fs::absolute(out);
  const std::size_t total = cases.size();
  if (o.emit == "parallel") {
    std::ofstream f(out / "jobs.txt");
    for (const Case& c : cases) {
      Case a = c;
      a.dir = abs / c.name;
      std::string line;
      for (const auto& arg : case_command(o, a, threads)) line += (line.empty() ? "" : " ") + shell_quote(arg);
      f << line << "\n";
    }
    std::cout << fmt::format("wrote {} ({} cases); run them with: parallel --jobs {} < {}\n",
                             (out / "jobs.txt").string(), total, jobs, (out / "jobs.txt").string());
    return;
  }
  // Several ranks per case: each array task is one MPI run of o.ranks tasks, started by srun.
  const std::string launch = o.ranks > 1 ? "srun " : "";
  std::ofstream f(out / "slurm.sh");
  f << "#!/bin/bash\n"
    << "# A Slurm job array over the cases of this sweep: sbatch " << (abs / "slurm.sh").string() << "\n"
    << "#SBATCH --job-name=rheo-sweep\n"
    << fmt::format("#SBATCH --array=0-{}\n", total - 1)
    << fmt::format("#SBATCH --ntasks={}\n", o.ranks)
    << fmt::format("#SBATCH --cpus-per-task={}\n", threads)
    << "#SBATCH --output=" << (abs / "slurm-%A_%a.out").string() << "\n"
    << "set -euo pipefail\n"
    << "cases=(";
  for (const Case& c : cases) f << " " << c.name;
  f << " )\n"
    << "case_dir=" << shell_quote(abs.string()) << "/${cases[$SLURM_ARRAY_TASK_ID]}\n"
    << "threads=${SLURM_CPUS_PER_TASK:-" << threads << "}\n"
    << "case \"$(cat \"$case_dir/status\" 2>/dev/null)\" in interrupted|error)\n"
    << "  exec " << launch << shell_quote(o.program) << " run --restart \"$case_dir\" -q --threads \"$threads\" ;;\n"
    << "esac\n"
    << "exec " << launch << shell_quote(o.program)
    << " run \"$case_dir/scene.yaml\" -o \"$case_dir\" --force -q --threads \"$threads\"\n";
  f.close();
  fs::permissions(out / "slurm.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  std::cout << fmt::format("wrote {} (array 0-{}); submit it with: sbatch {}\n", (out / "slurm.sh").string(), total - 1,
                           (out / "slurm.sh").string());
}

// Runs the cases here, at most `jobs` at once; finished and failed cases are skipped. Returns
// how many cases are finished.
std::size_t run_cases(const SweepSpec& spec, const SweepOptions& o, const fs::path& out, std::vector<Case>& cases,
                      int jobs, int threads) {
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::string status = read_line(cases[k].dir / "status");
    if (status == "finished" || status == "failed") {
      std::cout << fmt::format("{} {}: skipped ({})\n", cases[k].name, describe_case(spec, cases[k]), status);
      continue;
    }
    todo.push_back(k);
  }
  std::cout << fmt::format("sweep: {} cases, {} to run, {} job(s) x {} thread(s)\n", cases.size(), todo.size(), jobs,
                           threads)
            << std::flush;
  std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
  std::size_t next = 0, done = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
      Case& c = cases[todo[next++]];
      const pid_t pid = spawn(case_command(o, c, threads), c.dir / "console.txt");
      running[pid] = {static_cast<std::size_t>(&c - cases.data()), std::chrono::steady_clock::now()};
      std::cout << fmt::format("{} {}: started\n", c.name, describe_case(spec, c)) << std::flush;
    }
    int wstatus = 0;
    const pid_t pid = ::waitpid(-1, &wstatus, 0);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    Case& c = cases[it->second.first];
    c.exit_code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    running.erase(it);
    ++done;
    std::cout << fmt::format("{} {}: {} in {:.1f} s (exit {}) [{}/{}]\n", c.name, describe_case(spec, c),
                             c.exit_code == 0 ? "finished" : "FAILED", s, c.exit_code, done, todo.size())
              << std::flush;
    write_summary(spec, out, cases);
  }
  write_summary(spec, out, cases);
  std::size_t finished = 0;
  for (const Case& c : cases) finished += read_line(c.dir / "status") == "finished";
  return finished;
}
}  // namespace

int run_sweep(const SweepSpec& spec, const SweepOptions& o) {
  if (o.ranks > 1 && o.emit != "slurm")
    throw InputError("error: --ranks: several ranks per case are for --emit slurm (a local sweep runs each case on one rank)\n");
  if (o.ranks > 1 && !Comm::mpi_build())
    throw InputError("error: --ranks: this rheo is a serial build; run the sweep with an MPI build (scripts/setup_mpi.sh)\n");
  const fs::path out(o.outdir);
  std::vector<std::string> resolved;
  std::vector<Case> cases = expand_cases(spec, out, resolved);
  prepare_case_folders(cases, resolved);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = std::max(1, o.jobs);
  const int threads = o.threads > 0 ? o.threads : std::max(1, static_cast<int>(cores) / jobs);
  if (!o.emit.empty()) emit_jobs(o, out, cases, jobs, threads);
  if (!o.emit.empty() || o.summary_only) {
    write_summary(spec, out, cases);
    return 0;
  }
  const std::size_t finished = run_cases(spec, o, out, cases, jobs, threads);
  std::cout << fmt::format("sweep: {} of {} cases finished; summary in {}\n", finished, cases.size(),
                           (out / "summary.csv").string());
  return finished == cases.size() ? 0 : 1;
}

}  // namespace rheo
