#include "io/run_output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <omp.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>
#include <map>
#include <sstream>

#include "io/build_info.hpp"
#include "io/checkpoint.hpp"
#include "io/fileio.hpp"
#include "io/hdf5_output.hpp"
#include "io/vtk_output.hpp"
#include "io/setup.hpp"
#include "solver/thread_governor.hpp"

namespace rheo {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// ---- signals: remembered by the handler, acted on at the next step boundary ----------------
volatile std::sig_atomic_t g_signal = 0;
extern "C" void remember_signal(int s) { g_signal = s; }

class SignalGuard {
 public:
  SignalGuard() {
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = remember_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;  // a second SIGTERM/SIGINT stops at once
    sigaction(SIGTERM, &sa, &old_term_);
    sigaction(SIGINT, &sa, &old_int_);
    sa.sa_flags = 0;
    sigaction(SIGUSR1, &sa, &old_usr1_);
  }
  ~SignalGuard() {
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGUSR1, &old_usr1_, nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction old_term_ {}, old_int_ {}, old_usr1_ {};
};

const char* signal_name(int s) {
  return s == SIGTERM ? "SIGTERM" : s == SIGINT ? "SIGINT" : s == SIGUSR1 ? "SIGUSR1" : "signal";
}

// ---- files -----------------------------------------------------------------------------------
// log.txt: every line is written to the file (whole, or not at all: AppendFile) before the
// terminal sees it; a failed write throws IoError naming the file.
class Log {
 public:
  Log(const fs::path& path, bool quiet, bool append) : file_(path, append), quiet_(quiet) {}
  void line(const std::string& s) {
    file_.append(s + '\n');
    if (!quiet_) std::cout << s << '\n' << std::flush;
  }

 private:
  AppendFile file_;
  bool quiet_;
};

// thermo.csv: the header once (an empty or new file gets it), then one whole row per call.
class Thermo {
 public:
  Thermo(const fs::path& path, bool append)
      : out_(path, append), header_(append && fs::exists(path) && fs::file_size(path) > 0) {}
  void row(const Diagnostics& d) {
    std::string text;
    if (!header_) {
      for (std::size_t k = 0; k < d.size(); ++k) text += (k ? "," : "") + d[k].first;
      text += '\n';
    }
    for (std::size_t k = 0; k < d.size(); ++k) text += (k ? "," : "") + fmt::format("{:.17g}", d[k].second);
    text += '\n';
    out_.append(text);
    header_ = true;
  }
  void sync() { out_.sync(); }

 private:
  AppendFile out_;
  bool header_;
};

// Keeps the header and the complete rows up to `step` (a restarted run rewrites what came
// after). Reading stops at the first line that is not a whole row with a step number, so a
// torn last line can never survive.
void truncate_thermo(const fs::path& path, std::int64_t step) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::string kept;
  std::size_t at = 0;
  for (bool header = true;; header = false) {
    const auto end = text.find('\n', at);
    if (end == std::string::npos) break;  // no newline: a torn line
    const std::string line = text.substr(at, end - at);
    if (!header) {
      const auto comma = line.find(',');
      const std::string digits = line.substr(0, comma);
      if (comma == std::string::npos || digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
          std::stoll(digits) > step)
        break;
    }
    kept += line + '\n';
    at = end + 1;
  }
  write_atomically(path, kept);
}

// An advisory lock (flock) on OUTDIR/.lock, held from before the run touches the folder until
// the process ends. The kernel drops it when the process dies, by kill -9 too, so a dead run
// never blocks its restart, and a live one is never written over by a second run. The file
// holds the holder's pid for the message; it is left in place (removing it would let a second
// run lock a new file while the first still holds the old one).
class RunLock {
 public:
  RunLock() = default;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  // Takes the lock, creating the folder and the lock file when `create`; without it, a folder
  // or lock file that does not exist yet is left alone (no run can hold it). Throws InputError
  // when another process holds the lock; `hint` says what to do then.
  void acquire(const fs::path& dir, bool create, const std::string& hint) {
    if (fd_ >= 0) return;
    const fs::path file = dir / ".lock";
    if (!create && !fs::exists(file)) return;
    if (create) fs::create_directories(dir);
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw_io("open", file, errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      if (err != EWOULDBLOCK) {
        // A file system without locks (some network mounts): run unprotected rather than not at all.
        std::cerr << "warning: cannot lock " << file.string() << ": " << std::strerror(err)
                  << "; nothing stops a second run from writing into " << dir.string() << "\n";
        ::close(fd);
        return;
      }
      char buf[32] = {};
      const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
      ::close(fd);
      std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      throw InputError(dir.string() + ": error: a run is in progress in this folder (" +
                       (pid.empty() ? "another process" : "pid " + pid) + " holds " + file.string() + "); " + hint +
                       "\n");
    }
    fd_ = fd;
    // The pid is for messages only: a full disk that refuses it does not stop the run.
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) { /* see above */ }
  }

 private:
  int fd_ = -1;
};

const char* const kRunHint = "wait for it to end, or choose another folder with -o";
const char* const kRestartHint = "restart it once that run has stopped";

std::string frame_file(std::int64_t k, const char* stem, const char* ext) {
  return fmt::format("frames/{}_{:06d}.{}", stem, k, ext);
}

// The files a run writes into its folder; --force removes these and nothing else.
const std::vector<std::string>& run_files() {
  static const std::vector<std::string> f = {"frames", "checkpoints", "particles.pvd", "bonds.pvd",
                                             "particles.xmf", "thermo.csv", "log.txt",
                                             "scene.resolved.yaml", "status"};
  return f;
}

// Refuses a folder holding an earlier run (unless force); then (not dry_run) clears its files.
void prepare_outdir(const fs::path& out, bool force, bool dry_run) {
  bool previous = false;
  for (const auto& f : run_files()) previous = previous || fs::exists(out / f);
  if (previous && !force) {
    const std::string status = run_status(out.string());
    if (status == "finished")
      throw InputError(out.string() + ": error: holds a finished run; overwrite it with --force or choose another folder with -o\n");
    throw InputError(out.string() + ": error: holds an earlier run (status '" + (status.empty() ? "unknown" : status) +
                     "'); continue it with `rheo run --restart " + out.string() +
                     "` or overwrite it with --force\n");
  }
  if (!dry_run)
    for (const auto& f : run_files()) {
      fs::remove_all(out / f);
      fs::remove(out / (f + ".tmp"));
    }
}

// Removes the temporary files of writes a dead run did not finish (frames, checkpoints,
// indices, status): their names end in .tmp, and the run holding the lock is the only writer.
void remove_temporaries(const fs::path& out) {
  for (const auto& f : run_files()) fs::remove(out / (f + ".tmp"));
  for (const char* sub : {"frames", "checkpoints"}) {
    if (!fs::is_directory(out / sub)) continue;
    std::vector<fs::path> tmp;
    for (const auto& e : fs::directory_iterator(out / sub))
      if (e.path().extension() == ".tmp") tmp.push_back(e.path());
    for (const auto& t : tmp) fs::remove(t);
  }
}

// Removes frames numbered `from` or later (written after the checkpoint a run continues from).
void remove_frames_from(const fs::path& out, std::int64_t from) {
  if (!fs::is_directory(out / "frames")) return;
  for (const auto& e : fs::directory_iterator(out / "frames")) {
    const std::string name = e.path().filename().string();
    const auto us = name.rfind('_'), dot = name.find('.', us == std::string::npos ? 0 : us);
    if (us == std::string::npos || dot == std::string::npos) continue;
    const std::string digits = name.substr(us + 1, dot - us - 1);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (std::stoll(digits) >= from) fs::remove(e.path());
  }
}

std::string effect_list(const Scene& sc) {
  std::string s;
  for (const auto& e : sc.effects) s += (s.empty() ? "" : ", ") + e.name;
  return s.empty() ? "(none)" : s;
}

std::string kernel_name(const Scene& sc) {
  if (sc.rk_order >= 0) return "rk" + std::to_string(sc.rk_order) + " (quintic base)";
  return sc.kernel_base == KernelBase::quintic ? "quintic" : "wendland_c4";
}

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << n;
  return e.c_str();
}

bool has_format(const Scene& sc, const char* f) {
  return std::find(sc.output.formats.begin(), sc.output.formats.end(), f) != sc.output.formats.end();
}

std::string duration(double s) {
  if (!(s >= 0.0) || s > 1e8) return "--";
  const auto t = static_cast<long long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02d}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

// High-water mark of this process's resident memory (VmHWM), in MB; 0 if unknown.
double peak_memory_mb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return 0.0;
}

// Fraction of the run done, % and ETA from the steps taken since this process started.
class Progress {
 public:
  Progress(const Scene& sc, bool live) : sc_(sc), live_(live), start_(Clock::now()) {}
  // From here on (after set-up, or at the restart point) the rate and ETA are measured.
  void begin(const State& st) {
    start_ = Clock::now();
    f0_ = fraction(st);
  }
  double fraction(const State& st) const {
    const double f = sc_.time.steps >= 0 ? static_cast<double>(st.step) / std::max<double>(1.0, static_cast<double>(sc_.time.steps))
                                         : st.time / sc_.time.end_time;
    return std::clamp(f, 0.0, 1.0);
  }
  std::string summary(const State& st, double steps_per_second) const {
    const double f = fraction(st), el = seconds_since(start_);
    const double eta = f > f0_ ? el * (1.0 - f) / (f - f0_) : -1.0;
    return fmt::format("{:5.1f}%  {:.0f} steps/s  ETA {}", 100.0 * f, steps_per_second, duration(eta));
  }
  // The live line on a terminal, at most four times a second.
  void tick(const State& st, double steps_per_second) {
    if (!live_ || seconds_since(last_) < 0.25) return;
    last_ = Clock::now();
    std::cout << "\r\033[K" << fmt::format("step {}  t = {:.6g}  ", st.step, st.time) << summary(st, steps_per_second)
              << std::flush;
    shown_ = true;
  }
  void clear() {
    if (shown_) std::cout << "\r\033[K" << std::flush;
    shown_ = false;
  }

 private:
  const Scene& sc_;
  bool live_;
  Clock::time_point start_, last_{};
  double f0_ = 0.0;
  bool shown_ = false;
};

// The run loop, for a fresh run (from == nullptr) and for a restarted one.
// `sim` has been set up (fresh run) or holds the checkpoint's particles (restart).
int drive(const Scene& sc, const RunOptions& opt, const fs::path& out, Simulation& sim, const Checkpoint* from,
          const std::string& from_path) {
  State& st = sim.state();
  const bool resumed = from != nullptr;
  if (resumed) remove_temporaries(out);
  fs::create_directories(out / "frames");
  write_atomically(out / "scene.resolved.yaml", "# " + sc.path + " with every default filled in and every --set applied\n# " +
                                                    build_info().line() + "\n" + yaml_text(sc.resolved) + "\n");
  write_atomically(out / "status", "running\n");
  if (resumed) truncate_thermo(out / "thermo.csv", from->run.step);
  Log log(out / "log.txt", opt.quiet, resumed);
  Thermo thermo(out / "thermo.csv", resumed);
  PvdIndex pvd((out / "particles.pvd").string());
  PvdIndex bond_pvd((out / "bonds.pvd").string());
  XdmfIndex xmf((out / "particles.xmf").string());
  const bool vtu = has_format(sc, "vtu"), hdf5 = has_format(sc, "hdf5");
  Vec period = Vec::Zero();
  for (int a = 0; a < sc.dim; ++a)
    if (sc.domain.periodic(a)) period[a] = sc.domain.hi[a] - sc.domain.lo[a];

  OutputProgress prog;
  if (resumed) {
    prog = from->output;
    remove_frames_from(out, prog.frames);
    std::vector<std::pair<double, std::string>> frames, bonds;
    for (std::int64_t k = 0; k < prog.frames; ++k) {
      const double t = prog.frame_times[static_cast<std::size_t>(k)];
      frames.emplace_back(t, frame_file(k, "particles", "vtu"));
      bonds.emplace_back(t, frame_file(k, "bonds", "vtu"));
    }
    if (vtu) pvd.assign(frames);
    if (vtu && sc.output.bonds_as_lines) bond_pvd.assign(bonds);
    if (hdf5) xmf.restore(out.string(), prog.frame_times, [&](std::int64_t k) { return frame_file(k, "particles", "h5"); });
  } else {
    prog.next_frame_time = sc.output.every_time > 0 ? sc.output.every_time : 0.0;
    prog.next_checkpoint_time = sc.output.checkpoint_every_time;
  }

  const auto wall_start = Clock::now();
  auto last_checkpoint_wall = wall_start;
  ThreadGovernor governor(omp_get_max_threads(), !opt.fixed_threads);
  const std::int64_t steps_at_start = resumed ? from->run.step : 0;
  log.line(fmt::format("rheo: {} | {}D, {} particles, {} thread(s){}", sc.path, sc.dim, st.p.n_local,
                       governor.max_threads(),
                       governor.max_threads() > 1 && !opt.fixed_threads ? " (fewer while the cores are shared)" : ""));
  log.line(fmt::format("kernel {}, h = {}; effects: {}", kernel_name(sc), sc.support_radius, effect_list(sc)));
  log.line(build_info().line());
  if (resumed)
    log.line(fmt::format("restart: from {} (step {}, t = {:.9g}, {} frames so far)", from_path, from->run.step,
                         from->run.time, prog.frames));

  // Frames written since the last checkpoint: a checkpoint counts them as written, so they are
  // put on disk (fsync) before it is, and a power cut cannot leave it pointing at lost frames.
  std::vector<fs::path> unsynced;
  auto write_frame = [&](const Particles& p, double t) {
    const std::int64_t k = prog.frames;
    if (vtu) {
      const fs::path f = out / frame_file(k, "particles", "vtu");
      write_vtu(f.string(), p, sc.output.fields, t, &sc.materials);
      unsynced.push_back(f);
      if (sc.output.bonds_as_lines) {
        const fs::path b = out / frame_file(k, "bonds", "vtu");
        write_bonds_vtu(b.string(), p, t, period);
        unsynced.push_back(b);
      }
    }
    if (hdf5) {
      const fs::path f = out / frame_file(k, "particles", "h5");
      write_h5_frame(f.string(), p, sc.output.fields, t, &sc.materials);
      unsynced.push_back(f);
    }
    ++prog.frames;
    prog.frame_times.push_back(t);
    if (vtu) pvd.add(t, frame_file(k, "particles", "vtu"));
    if (vtu && sc.output.bonds_as_lines) bond_pvd.add(t, frame_file(k, "bonds", "vtu"));
    if (hdf5) xmf.add(out.string(), t, frame_file(k, "particles", "h5"));
  };

  auto write_checkpoint_of = [&](const Particles& p, RunState rs, const std::string& why) {
    Checkpoint c;
    c.run = std::move(rs);
    ++prog.checkpoints;
    c.output = prog;
    c.scene = yaml_text(sc.resolved);
    c.scene_path = sc.path;
    c.threads = governor.max_threads();
    fs::create_directories(out / "checkpoints");
    const fs::path path = out / "checkpoints" / fmt::format("checkpoint_{:012d}.h5", c.run.step);
    for (const auto& f : unsynced) sync_path(f);
    if (!unsynced.empty()) sync_path(out / "frames");
    unsynced.clear();
    thermo.sync();
    write_checkpoint(path.string(), p, c);
    auto all = list_checkpoints(out.string());
    for (std::size_t k = 0; k + static_cast<std::size_t>(sc.output.checkpoint_keep) < all.size(); ++k) fs::remove(all[k]);
    log.line(fmt::format("checkpoint {} (step {}, t = {:.9g}; {})", path.string(), c.run.step, c.run.time, why));
    last_checkpoint_wall = Clock::now();
  };
  auto checkpoint = [&](const std::string& why) { write_checkpoint_of(st.p, sim.run_state(), why); };

  const std::int64_t total_steps = sc.time.steps >= 0 ? sc.time.steps
                                                      : static_cast<std::int64_t>(sc.time.end_time / sc.time.dt + 0.5);
  const std::int64_t log_every = sc.output.log_every > 0 ? sc.output.log_every
                                                         : std::max<std::int64_t>(1, total_steps / 20);
  const bool live = opt.progress == 1 || (opt.progress < 0 && !opt.quiet && ::isatty(STDOUT_FILENO));
  Progress progress(sc, live);
  SignalGuard signals;
  try {
    if (resumed) {
      sim.resume(from->run);
    } else {
      thermo.row(sim.diagnostics());
      write_frame(st.p, st.time);
    }
    progress.begin(st);
    std::size_t lost = sim.lost_particles();
    while (!sim.finished()) {
      sim.step();
      if (const std::string change = governor.after_step(); !change.empty()) {
        progress.clear();
        log.line(fmt::format("step {}: {}", st.step, change));
      }
      if (sim.lost_particles() != lost) {
        progress.clear();
        log.line(fmt::format("step {}: {} particle(s) left the domain and were removed (numerics.lost: remove); "
                             "{} removed so far", st.step, sim.lost_particles() - lost, sim.lost_particles()));
        lost = sim.lost_particles();
      }
      if (st.step % sc.output.thermo_every == 0) thermo.row(sim.diagnostics());
      bool frame_due = false;
      if (sc.output.every_steps > 0) {
        frame_due = st.step % sc.output.every_steps == 0;
      } else if (st.time >= prog.next_frame_time - 1e-9 * st.dt) {
        frame_due = true;
        while (prog.next_frame_time <= st.time + 1e-9 * st.dt) prog.next_frame_time += sc.output.every_time;
      }
      if (frame_due) {
        // A frame is written only from a state that passed the health check: no NaN on disk.
        if (sc.numerics.check_every > 1 && st.step % sc.numerics.check_every != 0) sim.check_health();
        write_frame(st.p, st.time);
        prog.last_frame_step = st.step;
      }
      const double el = seconds_since(wall_start);
      const double rate = static_cast<double>(st.step - steps_at_start) / std::max(el, 1e-9);
      if (st.step % log_every == 0) {
        progress.clear();
        const auto d = sim.diagnostics();
        log.line(fmt::format("step {:>8}  t = {:<12.6g} dt = {:<10.4g} ({})  KE = {:<12.6g} {}", st.step, st.time,
                             st.dt, sim.active_bound(), d[4].second, progress.summary(st, rate)));
        if (opt.verbose) {
          std::string all;
          for (const auto& [name, value] : d) all += fmt::format(" {}={:.6g}", name, value);
          log.line("  " + all);
        }
      }
      progress.tick(st, rate);

      bool due = false;
      std::string why;
      if (sc.output.checkpoint_every_time > 0 && st.time >= prog.next_checkpoint_time - 1e-9 * st.dt) {
        due = true;
        why = "every_time";
        while (prog.next_checkpoint_time <= st.time + 1e-9 * st.dt) prog.next_checkpoint_time += sc.output.checkpoint_every_time;
      }
      if (sc.output.checkpoint_every_wall > 0 && seconds_since(last_checkpoint_wall) >= sc.output.checkpoint_every_wall) {
        due = true;
        why = "every_wall";
      }
      const int sig = g_signal;
      if (sig != 0) {
        g_signal = 0;
        due = true;
        why = signal_name(sig);
      }
      if (due && !sim.finished()) {
        progress.clear();
        checkpoint(why);
      }
      if (sig == SIGTERM || sig == SIGINT) {
        progress.clear();
        if (sim.finished()) checkpoint(why);
        log.line(fmt::format("stopped by {} at step {}; continue with: rheo run --restart {}", signal_name(sig), st.step,
                             out.string()));
        write_atomically(out / "status", "interrupted\n");
        return kExitOther;
      }
    }
    progress.clear();
    if (prog.last_frame_step != st.step) {
      write_frame(st.p, st.time);
      prog.last_frame_step = st.step;
    }
    if (st.step % sc.output.thermo_every != 0) thermo.row(sim.diagnostics());
    if (sc.output.checkpoint_at_end) checkpoint("end of run");
  } catch (const NumericalFailure& ex) {
    progress.clear();
    log.line(fmt::format("error: numerical failure at {}", ex.what()));
    const std::string file = "frames/last_good.vtu";
    write_vtu((out / file).string(), sim.last_good(), sc.output.fields, sim.last_good_time(), &sc.materials);
    RunState rs = sim.run_state();
    rs.step = sim.last_good_step();
    rs.time = sim.last_good_time();
    rs.x_at_build.clear();  // neighbours are rebuilt on restart
    write_checkpoint_of(sim.last_good(), rs, "last good state");
    log.line(fmt::format("the last good state (step {}, t = {}) is in {} and in checkpoints/", sim.last_good_step(),
                         sim.last_good_time(), (out / file).string()));
    write_atomically(out / "status", "failed\n");
    return kExitNumerical;
  } catch (const IoError& ex) {
    // Best effort: on a full disk these fail too, and the error that stopped the run is the one
    // main() reports. The last complete checkpoint is untouched (a checkpoint is renamed into
    // place only once whole), so `rheo run --restart` continues from it once there is space.
    progress.clear();
    try {
      log.line(fmt::format("error: {}; continue from the last checkpoint with: rheo run --restart {}", ex.what(),
                           out.string()));
    } catch (const IoError&) {
    }
    try {
      write_atomically(out / "status", "error\n");
    } catch (const IoError&) {
    }
    throw;
  }

  const double elapsed = seconds_since(wall_start);
  log.line("");
  log.line(fmt::format("{:<24} {:>10} {:>7}", "stage", "seconds", "share"));
  const double staged = sim.timers().total();
  for (const auto& [name, sec] : sim.timers().entries())
    log.line(fmt::format("{:<24} {:>10.3f} {:>6.1f}%", name, sec, 100.0 * sec / std::max(staged, 1e-12)));
  log.line(fmt::format("{:<24} {:>10.3f}", "total (wall)", elapsed));
  const double ps = static_cast<double>(st.step - steps_at_start) * static_cast<double>(st.p.n_local);
  log.line(fmt::format("{} steps, {} particle-steps, {:.3f} M particle-steps/s, {} frames in {}", st.step,
                       sim.particle_steps(), ps / std::max(elapsed, 1e-12) / 1e6, prog.frames,
                       vtu ? pvd.path() : xmf.path()));
  if (sim.uses_neighbors() && st.step > steps_at_start)
    log.line(fmt::format("{:.3f} M pair interactions/s ({:.1f} neighbours per particle)",
                         sim.pair_steps() / std::max(elapsed, 1e-12) / 1e6, sim.pair_steps() / std::max(ps, 1.0)));
  if (sim.uses_neighbors() && st.step > 0)
    log.line(fmt::format("neighbour lists built {} times in {} steps (a build every {:.1f} steps)",
                         sim.neighbor_builds(), st.step, static_cast<double>(st.step) / std::max(sim.neighbor_builds(), 1)));
  const double peak = peak_memory_mb();
  log.line(fmt::format("peak memory {:.1f} MB ({:.0f} B per particle)", peak,
                       peak * 1e6 / std::max<double>(1.0, static_cast<double>(st.p.n_local))));
  write_atomically(out / "status", "finished\n");
  return kExitOk;
}

}  // namespace

std::string run_status(const std::string& outdir) {
  std::ifstream f(fs::path(outdir) / "status");
  std::string s;
  std::getline(f, s);
  return s;
}

void describe_scene(const Scene& sc, std::ostream& out) {
  auto sim = make_simulation(sc);
  const Particles& p = sim->state().p;
  std::map<int, std::size_t> per_material;
  for (std::size_t i = 0; i < p.n_local; ++i) ++per_material[p.material[i]];
  out << fmt::format("scene      {}\n", sc.path);
  out << fmt::format("dimension  {}\n", sc.dim);
  out << fmt::format("particles  {}\n", p.n_local);
  for (const auto& [m, count] : per_material)
    out << fmt::format("  {:<12} {}\n", sc.materials[static_cast<std::size_t>(m)].name, count);
  out << fmt::format("kernel     {}, support radius {}, z_min {}\n", kernel_name(sc), sc.support_radius, sc.z_min);
  out << fmt::format("effects    {}\n", effect_list(sc));
  out << "stages     ";
  for (const auto& e : sim->effects()) out << e->name() << " ";
  out << "\n";
  out << "thermo     ";
  for (const Column& c : sim->thermo_columns()) out << c.name << " ";
  out << "\n";
  // A failure in the set-up (before any step) follows from the scene alone, so `check`
  // reports it as bad input; `rheo run` of the same scene exits 3 at step 0.
  try {
    sim->setup();
  } catch (const NumericalFailure& ex) {
    throw InputError(std::string("the scene fails before its first step: ") + ex.what());
  }
  const auto bounds = sim->dt_bounds();
  out << fmt::format("dt         {} ({})\n", sc.time.dt, sc.time.adaptive ? "adaptive, at most" : "fixed");
  for (const auto& b : bounds)
    out << fmt::format("  bound {:<10} {:.4g}{}\n", b.name, b.dt, b.dt < sc.time.dt ? "  < dt" : "");
  if (sc.time.steps >= 0) out << fmt::format("run        {} steps\n", sc.time.steps);
  else out << fmt::format("run        to t = {}\n", sc.time.end_time);
  const double n = std::max<double>(1.0, static_cast<double>(p.n_local));
  const double bytes = static_cast<double>(p.bytes() + sim->state().neighbors.bytes());
  out << fmt::format("memory     {:.1f} MB ({:.0f} B per particle)\n", bytes / 1e6, bytes / n);
  // Bytes per frame: the first frame, written for real to a temporary file.
  const fs::path tmp = fs::temp_directory_path() / fmt::format("rheo-check-{}.vtu", ::getpid());
  write_vtu(tmp.string(), sim->state().p, sc.output.fields, 0.0, &sc.materials);
  const auto frame = static_cast<double>(fs::file_size(tmp));
  fs::remove(tmp);
  Particles owned = sim->state().p;
  owned.drop_halo();
  out << fmt::format("output     {:.2f} MB per frame ({} format), checkpoint {:.2f} MB\n", frame / 1e6,
                     fmt::join(sc.output.formats, ", "), static_cast<double>(owned.bytes()) / 1e6);
}

int run_scene(const Scene& sc, const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  const fs::path out(opt.outdir);
  // A folder that a live run holds is refused before anything else, --force or not.
  RunLock lock;
  lock.acquire(out, /*create=*/false, kRunHint);
  prepare_outdir(out, opt.force, /*dry_run=*/true);
  // Set up before anything is written: input problems that only set-up sees (a particle with
  // more bonds than a list holds) are refused with nothing on disk.
  auto sim = make_simulation(sc);
  sim->setup();
  lock.acquire(out, /*create=*/true, kRunHint);
  prepare_outdir(out, opt.force, /*dry_run=*/false);
  return drive(sc, opt, out, *sim, nullptr, "");
}

int restart_run(const std::string& run_dir, const std::vector<std::string>& overrides, RunOptions opt) {
  // Held before the checkpoints are even read: a live run may be writing the next one.
  RunLock lock;
  lock.acquire(run_dir, /*create=*/fs::is_directory(run_dir), kRestartHint);
  const auto files = list_checkpoints(run_dir);
  if (files.empty())
    throw InputError(run_dir + ": error: no checkpoint to restart from (" +
                     (fs::path(run_dir) / "checkpoints").string() + " holds no checkpoint_*.h5)\n");
  // The newest readable one; a damaged file is reported and skipped.
  Checkpoint ck;
  std::string path;
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    try {
      ck = read_checkpoint(*it);
      path = *it;
      break;
    } catch (const InputError& e) {
      std::cerr << "warning: skipping " << e.what();
    }
  }
  if (path.empty()) throw InputError(run_dir + ": error: no readable checkpoint in checkpoints/\n");
  const Scene sc = load_scene_text(ck.scene, ck.scene_path, overrides);
  // Results do not depend on the thread count (every reduction is a min, a max or an integer
  // count, and every sum runs in particle order), so any count continues the run exactly.
  if (opt.threads <= 0) opt.threads = ck.threads;
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  auto sim = make_simulation(sc);
  read_checkpoint_particles(path, sim->state().p);
  opt.outdir = run_dir;
  return drive(sc, opt, fs::path(run_dir), *sim, &ck, path);
}

}  // namespace rheo
