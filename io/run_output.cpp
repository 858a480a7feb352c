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
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>

#include "io/build_info.hpp"
#include "io/checkpoint.hpp"
#include "io/fileio.hpp"
#include "io/hdf5_output.hpp"
#include "io/reader.hpp"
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

// ---- several ranks: the root rank writes, every rank agrees ---------------------------------
// Runs f on the root rank only (files are written by one rank); an InputError or IoError that
// it throws is thrown on every rank, with the same message, so that every rank ends the same
// way and none waits for the others forever. One rank: f().
template <class F>
void on_root(F&& f) {
  const Comm& comm = Comm::world();
  if (comm.size() == 1) {
    f();
    return;
  }
  std::string failure;  // kind letter, then the message
  if (comm.root()) {
    try {
      f();
    } catch (const InputError& e) {
      failure = std::string("I") + e.what();
    } catch (const IoError& e) {
      failure = std::string("O") + e.what();
    }
  }
  failure = comm.broadcast(failure, 0);
  if (failure.empty()) return;
  if (failure[0] == 'I') throw InputError(failure.substr(1));
  throw IoError(failure.substr(1));
}

// Runs f on every rank (each writes its own file); an IoError on any rank is thrown on every
// rank, with the message of the lowest rank that failed.
template <class F>
void everywhere(F&& f) {
  const Comm& comm = Comm::world();
  std::string failure;
  try {
    f();
  } catch (const IoError& e) {
    failure = e.what();
    if (comm.size() == 1) throw;
  }
  if (comm.size() == 1) return;
  const int first = static_cast<int>(comm.min(failure.empty() ? 1e9 : static_cast<double>(comm.rank())));
  if (first < comm.size()) throw IoError(comm.broadcast(failure, first));
}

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

// The run of one output folder, fresh (from == nullptr) or restarted: `sim` has been set up
// (fresh run) or holds the checkpoint's particles (restart). Writing (frames, checkpoints,
// thermo, log), scheduling (when frames and checkpoints are due) and reporting (log lines, the
// final summary) are its methods; run() is the loop.
class RunDriver {
 public:
  RunDriver(const Scene& sc, const RunOptions& opt, const fs::path& out, Simulation& sim, const Checkpoint* from,
            const std::string& from_path)
      : sc_(sc), opt_(opt), out_(out), sim_(sim), st_(sim.state()), from_(from), from_path_(from_path),
        resumed_(from != nullptr), pvd_((out / "particles.pvd").string()), bond_pvd_((out / "bonds.pvd").string()),
        xmf_((out / "particles.xmf").string()), vtu_(has_format(sc, "vtu")), hdf5_(has_format(sc, "hdf5")),
        governor_(omp_get_max_threads(), !opt.fixed_threads),
        live_(opt.progress == 1 || (opt.progress < 0 && !opt.quiet && ::isatty(STDOUT_FILENO))),
        progress_(sc, live_) {
    for (int a = 0; a < sc.dim; ++a)
      if (sc.domain.periodic(a)) period_[a] = sc.domain.hi[a] - sc.domain.lo[a];
    const std::int64_t total_steps =
        sc.time.steps >= 0 ? sc.time.steps : static_cast<std::int64_t>(sc.time.end_time / sc.time.dt + 0.5);
    log_every_ = sc.output.log_every > 0 ? sc.output.log_every : std::max<std::int64_t>(1, total_steps / 20);
    steps_at_start_ = resumed_ ? from->run.step : 0;
  }

  int run() {
    open_outputs();
    log_start();
    SignalGuard signals;
    try {
      if (resumed_) {
        sim_.resume(from_->run);
      } else {
        thermo_row();
        write_frame(st_.p, st_.time);
      }
      progress_.begin(st_);
      lost_ = sim_.lost_particles();
      while (!sim_.finished()) {
        sim_.step();
        report_changes();
        if (st_.step % sc_.output.thermo_every == 0) thermo_row();
        if (frame_due()) {
          // A frame is written only from a state that passed the health check: no NaN on disk.
          if (sc_.numerics.check_every > 1 && st_.step % sc_.numerics.check_every != 0) sim_.check_health();
          write_frame(st_.p, st_.time);
          prog_.last_frame_step = st_.step;
        }
        report_step();
        int sig = g_signal;
        if (sig != 0) g_signal = 0;
        // Every rank acts on a signal that any rank got, and on the root's wall clock.
        bool wall_due = comm_.root() && sc_.output.checkpoint_every_wall > 0 &&
                        seconds_since(last_checkpoint_wall_) >= sc_.output.checkpoint_every_wall;
        if (comm_.size() > 1) {
          std::vector<std::int64_t> flags{sig, wall_due ? 1 : 0};
          std::vector<std::int64_t> agreed = flags;
          comm_.sum(agreed);
          sig = static_cast<int>(comm_.max(static_cast<double>(sig)));
          wall_due = agreed[1] > 0;
        }
        const std::string why = checkpoint_due(sig, wall_due);
        if (!why.empty() && !sim_.finished()) {
          progress_.clear();
          checkpoint(why);
        }
        if (sig == SIGTERM || sig == SIGINT) return stop(sig, why);
      }
      progress_.clear();
      if (prog_.last_frame_step != st_.step) {
        write_frame(st_.p, st_.time);
        prog_.last_frame_step = st_.step;
      }
      if (st_.step % sc_.output.thermo_every != 0) thermo_row();
      if (sc_.output.checkpoint_at_end) checkpoint("end of run");
    } catch (const NumericalFailure& ex) {
      return failed(ex);
    } catch (const IoError& ex) {
      write_error(ex);
      throw;
    }
    report_summary();
    on_root([&] { write_atomically(out_ / "status", "finished\n"); });
    return kExitOk;
  }

 private:
  // ---- writing ------------------------------------------------------------------------------
  // The folder, the resolved scene, the status, log.txt and thermo.csv; on a restart the frame
  // indexes are restored to the checkpoint's frames and later frames removed.
  void open_outputs() {
    on_root([&] { open_files(); });
    if (!resumed_) {
      prog_.next_frame_time = sc_.output.every_time > 0 ? sc_.output.every_time : 0.0;
      prog_.next_checkpoint_time = sc_.output.checkpoint_every_time;
    } else {
      prog_ = from_->output;
    }
  }
  void open_files() {
    if (resumed_) remove_temporaries(out_);
    fs::create_directories(out_ / "frames");
    write_atomically(out_ / "scene.resolved.yaml", "# " + sc_.path +
                                                       " with every default filled in and every --set applied\n# " +
                                                       build_info().line() + "\n" + yaml_text(sc_.resolved) + "\n");
    write_atomically(out_ / "status", "running\n");
    if (resumed_) truncate_thermo(out_ / "thermo.csv", from_->run.step);
    log_.emplace(out_ / "log.txt", opt_.quiet, resumed_);
    thermo_.emplace(out_ / "thermo.csv", resumed_);
    if (!resumed_) return;
    const OutputProgress& prog = from_->output;
    remove_frames_from(out_, prog.frames);
    std::vector<std::pair<double, std::string>> frames, bonds;
    for (std::int64_t k = 0; k < prog.frames; ++k) {
      const double t = prog.frame_times[static_cast<std::size_t>(k)];
      frames.emplace_back(t, frame_file(k, "particles", sc_.output.pieces_per_rank ? "pvtu" : "vtu"));
      bonds.emplace_back(t, frame_file(k, "bonds", "vtu"));
    }
    if (vtu_) pvd_.assign(frames);
    if (vtu_ && sc_.output.bonds_as_lines) bond_pvd_.assign(bonds);
    if (hdf5_)
      xmf_.restore(out_.string(), prog.frame_times, [&](std::int64_t k) { return frame_file(k, "particles", "h5"); });
  }

  // One thermo.csv row: the columns are sums over every rank (each rank computes them).
  void thermo_row() {
    const Diagnostics d = sim_.diagnostics();
    on_root([&] { thermo_->row(d); });
  }
  // A line every rank logs at the same point (the root rank writes it).
  void log(const std::string& line) {
    on_root([&] { log_->line(line); });
  }
  // A line of the root rank alone (the others are not waiting for it): a failed write ends
  // every rank (Comm::abort) instead of leaving them waiting.
  void log_alone(const std::string& line) {
    try {
      log_->line(line);
    } catch (const IoError& e) {
      if (comm_.size() == 1) throw;
      std::cerr << "error: " << e.what() << "\n" << std::flush;
      Comm::abort(kExitOther);
    }
  }

  // Frames hold the particles of every rank in ascending id (row k is particle id k, until
  // particles are removed), whatever the number of ranks.
  // output.vtu_pieces: per_rank writes each rank's particles (in id order) as its own piece,
  // frames/particles_NNNNNN.pR.vtu, indexed by frames/particles_NNNNNN.pvtu: nothing is
  // gathered for the .vtu frames.
  void write_frame(const Particles& owned, double t) {
    const bool pieces = vtu_ && sc_.output.pieces_per_rank;
    std::vector<std::string> piece_names;
    std::vector<FrameArray> arrays;
    if (pieces) write_piece(owned, t, piece_names, arrays);
    const bool gather = hdf5_ || (vtu_ && (!pieces || sc_.output.bonds_as_lines));
    const Particles all = gather ? gather_by_id(owned, comm_) : Particles{};
    on_root([&] { write_frame_files(all, t, piece_names, arrays); });
    ++prog_.frames;
    prog_.frame_times.push_back(t);
  }
  void write_piece(const Particles& owned, double t, std::vector<std::string>& names, std::vector<FrameArray>& arrays) {
    const std::int64_t k = prog_.frames;
    const Particles mine = gather_by_id(owned, Comm{});  // this rank's, in id order
    const std::string name = fmt::format("particles_{:06d}.p{}.vtu", k, comm_.rank());
    everywhere([&] {
      if (mine.n_local > 0) write_vtu((out_ / "frames" / name).string(), mine, sc_.output.fields, t, &sc_.materials, sc_.output.compression);
    });
    // The root lists the pieces of the ranks that hold particles, with the arrays they carry.
    const std::string listed = mine.n_local > 0 ? name + "\n" : "";
    const std::vector<char> all = comm_.all_gather(std::vector<char>(listed.begin(), listed.end()));
    std::istringstream in(std::string(all.begin(), all.end()));
    for (std::string line; std::getline(in, line);) names.push_back(line);
    const int first = static_cast<int>(comm_.min(mine.n_local > 0 ? static_cast<double>(comm_.rank()) : 1e9));
    std::string signature;
    if (comm_.rank() == first)
      for (const FrameArray& f : frame_arrays(mine, sc_.output.fields, &sc_.materials))
        signature += fmt::format("{} {} {}\n", f.name, f.components, f.integer ? 1 : 0);
    if (first < comm_.size()) signature = comm_.broadcast(signature, first);
    std::istringstream sig(signature);
    for (FrameArray f; sig >> f.name >> f.components >> f.integer;) arrays.push_back(f);
  }
  void write_frame_files(const Particles& p, double t, const std::vector<std::string>& pieces,
                         const std::vector<FrameArray>& arrays) {
    const std::int64_t k = prog_.frames;
    const bool per_rank = vtu_ && sc_.output.pieces_per_rank;
    if (vtu_) {
      const fs::path f = out_ / frame_file(k, "particles", per_rank ? "pvtu" : "vtu");
      if (per_rank) write_pvtu(f.string(), arrays, pieces);
      else write_vtu(f.string(), p, sc_.output.fields, t, &sc_.materials, sc_.output.compression);
      unsynced_.push_back(f);
      if (sc_.output.bonds_as_lines) {
        const fs::path b = out_ / frame_file(k, "bonds", "vtu");
        write_bonds_vtu(b.string(), p, t, period_, sc_.output.compression);
        unsynced_.push_back(b);
      }
    }
    if (hdf5_) {
      const fs::path f = out_ / frame_file(k, "particles", "h5");
      write_h5_frame(f.string(), p, sc_.output.fields, t, &sc_.materials);
      unsynced_.push_back(f);
    }
    if (vtu_) pvd_.add(t, frame_file(k, "particles", per_rank ? "pvtu" : "vtu"));
    if (vtu_ && sc_.output.bonds_as_lines) bond_pvd_.add(t, frame_file(k, "bonds", "vtu"));
    if (hdf5_) xmf_.add(out_.string(), t, frame_file(k, "particles", "h5"));
  }

  // The frames written since the last checkpoint count as written in this one, so they (and
  // thermo.csv) are put on disk first: a power cut cannot leave it pointing at lost frames.
  void write_checkpoint_of(const Particles& owned, RunState rs, const std::string& why) {
    // The particles of every rank in id order, their positions at the last build alongside;
    // the effects' counters summed over ranks (a restart on any number of ranks gives them to
    // its root rank).
    const bool at_build = rs.x_at_build.size() == owned.n_local;
    if (comm_.any(!at_build)) rs.x_at_build.clear();
    const Particles p = gather_by_id(owned, comm_, rs.x_at_build.empty() ? nullptr : &rs.x_at_build);
    for (auto& counters : rs.effects)
      for (auto& [name, value] : counters) {
        ExactSum total;
        total += value;
        value = comm_.sum(total);
      }
    ++prog_.checkpoints;
    on_root([&] { write_checkpoint_file(p, std::move(rs), why); });
    last_checkpoint_wall_ = Clock::now();
  }
  void write_checkpoint_file(const Particles& p, RunState rs, const std::string& why) {
    Checkpoint c;
    c.run = std::move(rs);
    c.output = prog_;
    c.scene = yaml_text(sc_.resolved);
    c.scene_path = sc_.path;
    c.threads = governor_.max_threads();
    fs::create_directories(out_ / "checkpoints");
    const fs::path path = out_ / "checkpoints" / fmt::format("checkpoint_{:012d}.h5", c.run.step);
    for (const auto& f : unsynced_) sync_path(f);
    if (!unsynced_.empty()) sync_path(out_ / "frames");
    unsynced_.clear();
    thermo_->sync();
    write_checkpoint(path.string(), p, c);
    auto all = list_checkpoints(out_.string());
    for (std::size_t k = 0; k + static_cast<std::size_t>(sc_.output.checkpoint_keep) < all.size(); ++k)
      fs::remove(all[k]);
    log_->line(fmt::format("checkpoint {} (step {}, t = {:.9g}; {})", path.string(), c.run.step, c.run.time, why));
  }
  void checkpoint(const std::string& why) { write_checkpoint_of(st_.p, sim_.run_state(), why); }

  // ---- scheduling ---------------------------------------------------------------------------
  bool frame_due() {
    if (sc_.output.every_steps > 0) return st_.step % sc_.output.every_steps == 0;
    if (st_.time < prog_.next_frame_time - 1e-9 * st_.dt) return false;
    while (prog_.next_frame_time <= st_.time + 1e-9 * st_.dt) prog_.next_frame_time += sc_.output.every_time;
    return true;
  }

  // Why a checkpoint is due after this step ("" when none): simulated time, wall time, or a
  // signal received (`sig`).
  std::string checkpoint_due(int sig, bool wall_due) {
    std::string why;
    if (sc_.output.checkpoint_every_time > 0 && st_.time >= prog_.next_checkpoint_time - 1e-9 * st_.dt) {
      why = "every_time";
      while (prog_.next_checkpoint_time <= st_.time + 1e-9 * st_.dt)
        prog_.next_checkpoint_time += sc_.output.checkpoint_every_time;
    }
    if (wall_due) why = "every_wall";
    if (sig != 0) why = signal_name(sig);
    return why;
  }

  // ---- reporting ----------------------------------------------------------------------------
  void log_start() {
    log(fmt::format("rheo: {} | {}D, {} particles, {}{} thread(s){}", sc_.path, sc_.dim,
                    std::max(sim_.particles(), st_.p.n_local),
                           comm_.size() > 1 ? fmt::format("{} ranks x ", comm_.size()) : "", governor_.max_threads(),
                           governor_.max_threads() > 1 && !opt_.fixed_threads ? " (fewer while the cores are shared)" : ""));
    log(fmt::format("kernel {}, h = {}; effects: {}", kernel_name(sc_), sc_.support_radius, effect_list(sc_)));
    log(build_info().line());
    if (resumed_)
      log(fmt::format("restart: from {} (step {}, t = {:.9g}, {} frames so far)", from_path_, from_->run.step,
                             from_->run.time, prog_.frames));
  }

  // A changed thread count, particles removed at an open face.
  void report_changes() {
    // The thread count is each rank's own (the cores it shares): the root rank logs its own.
    if (const std::string change = governor_.after_step(); !change.empty() && comm_.root()) {
      progress_.clear();
      log_alone(fmt::format("step {}: {}", st_.step, change));
    }
    if (sim_.lost_particles() != lost_) {
      progress_.clear();
      log(fmt::format("step {}: {} particle(s) left the domain and were removed (numerics.lost: remove); "
                             "{} removed so far",
                             st_.step, sim_.lost_particles() - lost_, sim_.lost_particles()));
      lost_ = sim_.lost_particles();
    }
  }

  // The progress line every log_every steps, and the live line on a terminal.
  void report_step() {
    const double rate = static_cast<double>(st_.step - steps_at_start_) / std::max(seconds_since(wall_start_), 1e-9);
    if (st_.step % log_every_ == 0) {
      progress_.clear();
      const auto d = sim_.diagnostics();
      double ke = 0.0;
      for (const auto& [name, value] : d)
        if (name == "kinetic_energy") ke = value;
      log(fmt::format("step {:>8}  t = {:<12.6g} dt = {:<10.4g} ({})  KE = {:<12.6g} {}", st_.step, st_.time,
                             st_.dt, sim_.active_bound(), ke, progress_.summary(st_, rate)));
      if (opt_.verbose) {
        std::string all;
        for (const auto& [name, value] : d) all += fmt::format(" {}={:.6g}", name, value);
        log("  " + all);
      }
    }
    progress_.tick(st_, rate);
  }

  int stop(int sig, const std::string& why) {
    progress_.clear();
    if (sim_.finished()) checkpoint(why);
    log(fmt::format("stopped by {} at step {}; continue with: rheo run --restart {}", signal_name(sig), st_.step,
                           out_.string()));
    on_root([&] { write_atomically(out_ / "status", "interrupted\n"); });
    return kExitOther;
  }

  // The last good state goes to a frame and a checkpoint, to look at or continue from.
  int failed(const NumericalFailure& ex) {
    progress_.clear();
    log(fmt::format("error: numerical failure at {}", ex.what()));
    const std::string file = "frames/last_good.vtu";
    const Particles all = gather_by_id(sim_.last_good(), comm_);
    on_root([&] { write_vtu((out_ / file).string(), all, sc_.output.fields, sim_.last_good_time(), &sc_.materials,
                                 sc_.output.compression); });
    RunState rs = sim_.run_state();
    rs.step = sim_.last_good_step();
    rs.time = sim_.last_good_time();
    rs.x_at_build.clear();  // neighbours are rebuilt on restart
    write_checkpoint_of(sim_.last_good(), rs, "last good state");
    log(fmt::format("the last good state (step {}, t = {}) is in {} and in checkpoints/", sim_.last_good_step(),
                           sim_.last_good_time(), (out_ / file).string()));
    on_root([&] { write_atomically(out_ / "status", "failed\n"); });
    return kExitNumerical;
  }

  // Best effort: on a full disk these fail too, and the error that stopped the run is the one
  // main() reports. The last complete checkpoint is untouched (a checkpoint is renamed into
  // place only once whole), so `rheo run --restart` continues from it once there is space.
  void write_error(const IoError& ex) {
    progress_.clear();
    try {
      log(fmt::format("error: {}; continue from the last checkpoint with: rheo run --restart {}", ex.what(),
                             out_.string()));
    } catch (const IoError&) {
    }
    try {
      on_root([&] { write_atomically(out_ / "status", "error\n"); });
    } catch (const IoError&) {
    }
  }

  // The stage timing table and the run's rates and memory.
  void report_summary() {
    const double elapsed = seconds_since(wall_start_);
    log("");
    log(fmt::format("{:<24} {:>10} {:>7}", "stage", "seconds", "share"));
    const double staged = sim_.timers().total();
    for (const auto& [name, sec] : sim_.timers().entries())
      log(fmt::format("{:<24} {:>10.3f} {:>6.1f}%", name, sec, 100.0 * sec / std::max(staged, 1e-12)));
    log(fmt::format("{:<24} {:>10.3f}", "total (wall)", elapsed));
    const double ps = static_cast<double>(st_.step - steps_at_start_) * static_cast<double>(sim_.particles());
    ExactSum pairs;
    pairs += sim_.pair_steps();
    const double pair_steps = comm_.sum(pairs);
    const double comm_seconds = comm_.max(comm_.seconds());
    const double sent = static_cast<double>(comm_.sum(static_cast<std::int64_t>(comm_.bytes_sent())));
    log(fmt::format("{} steps, {} particle-steps, {:.3f} M particle-steps/s, {} frames in {}", st_.step,
                           sim_.particle_steps(), ps / std::max(elapsed, 1e-12) / 1e6, prog_.frames,
                           vtu_ ? pvd_.path() : xmf_.path()));
    if (sim_.uses_neighbors() && st_.step > steps_at_start_)
      log(fmt::format("{:.3f} M pair interactions/s ({:.1f} neighbours per particle)",
                             pair_steps / std::max(elapsed, 1e-12) / 1e6, pair_steps / std::max(ps, 1.0)));
    if (comm_.size() > 1) {
      const double steps = std::max<double>(1.0, static_cast<double>(st_.step - steps_at_start_));
      const CommTally& c = sim_.step_comm();
      log(fmt::format("{} ranks: communication {:.3f} s on the busiest rank ({:.1f}% of the wall time), {:.1f} MB sent "
                      "({:.0f} B per step), bricks placed {} times, {} halo copies for {} owned particles",
                      comm_.size(), comm_seconds, 100.0 * comm_seconds / std::max(elapsed, 1e-12), sent / 1e6,
                      sent / steps, sim_.rebalances(), comm_.sum(static_cast<std::int64_t>(st_.halo.size())),
                      sim_.particles()));
      // Computing time per rank: the steps' time less the communication inside them.
      const double busy = sim_.step_seconds() - c.seconds;
      ExactSum total;
      total += busy;
      const double busiest = comm_.max(busy), mean = comm_.sum(total) / comm_.size();
      log(fmt::format("load balance: the busiest rank computed {:.3f} s in the steps, the mean {:.3f} s "
                      "({:.1f}% above)",
                      busiest, mean, 100.0 * (busiest / std::max(mean, 1e-12) - 1.0)));
      log(fmt::format("root rank, per step: {:.4f} s in communication, {:.0f} B sent in {:.1f} exchanges, "
                      "{:.1f} collective calls",
                      c.seconds / steps, static_cast<double>(c.bytes) / steps, static_cast<double>(c.exchanges) / steps,
                      static_cast<double>(c.collectives) / steps));
    }
    if (sim_.uses_neighbors() && st_.step > 0)
      log(fmt::format("neighbour lists built {} times in {} steps (a build every {:.1f} steps)",
                             sim_.neighbor_builds(), st_.step,
                             static_cast<double>(st_.step) / std::max(sim_.neighbor_builds(), 1)));
    const double peak = peak_memory_mb();
    log(fmt::format("peak memory {:.1f} MB ({:.0f} B per particle)", peak,
                           peak * 1e6 / std::max<double>(1.0, static_cast<double>(st_.p.n_local))));
  }

  const Scene& sc_;
  const RunOptions& opt_;
  const fs::path out_;
  const Comm& comm_ = Comm::world();
  Simulation& sim_;
  State& st_;
  const Checkpoint* from_;
  const std::string from_path_;
  const bool resumed_;
  std::optional<Log> log_;
  std::optional<Thermo> thermo_;
  PvdIndex pvd_, bond_pvd_;
  XdmfIndex xmf_;
  const bool vtu_, hdf5_;
  Vec period_ = Vec::Zero();  // periodic lengths, for bonds drawn across a periodic face
  OutputProgress prog_;
  std::vector<fs::path> unsynced_;  // frames written since the last checkpoint
  const Clock::time_point wall_start_ = Clock::now();
  Clock::time_point last_checkpoint_wall_ = wall_start_;
  ThreadGovernor governor_;
  std::int64_t steps_at_start_ = 0, log_every_ = 1;
  bool live_;
  Progress progress_;
  std::size_t lost_ = 0;
};

int drive(const Scene& sc, const RunOptions& opt, const fs::path& out, Simulation& sim, const Checkpoint* from,
          const std::string& from_path) {
  return RunDriver(sc, opt, out, sim, from, from_path).run();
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
  write_vtu(tmp.string(), sim->state().p, sc.output.fields, 0.0, &sc.materials, sc.output.compression);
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
  RunLock lock;  // held by the root rank, which writes
  on_root([&] {
    lock.acquire(out, /*create=*/false, kRunHint);
    prepare_outdir(out, opt.force, /*dry_run=*/true);
  });
  // Set up before anything is written: input problems that only set-up sees (a particle with
  // more bonds than a list holds) are refused with nothing on disk.
  auto sim = make_simulation(sc);
  sim->setup();
  on_root([&] {
    lock.acquire(out, /*create=*/true, kRunHint);
    prepare_outdir(out, opt.force, /*dry_run=*/false);
  });
  return drive(sc, opt, out, *sim, nullptr, "");
}

int restart_run(const std::string& run_dir, const std::vector<std::string>& overrides, RunOptions opt) {
  // Held before the checkpoints are even read: a live run may be writing the next one.
  RunLock lock;
  on_root([&] { lock.acquire(run_dir, /*create=*/fs::is_directory(run_dir), kRestartHint); });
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
