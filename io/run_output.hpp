#pragma once
// Running a scene the way a user does: output folder, resolved scene, log, thermo.csv,
// ParaView frames, checkpoints and restart, signals, progress, timing table, and the exit
// codes of the README.
#include <iosfwd>
#include <string>
#include <vector>

#include "io/scene.hpp"

namespace rheo {

enum ExitCode { kExitOk = 0, kExitOther = 1, kExitBadInput = 2, kExitNumerical = 3 };

struct RunOptions {
  std::string outdir = "out";
  int threads = 0;       // the most threads; 0: every core (on restart: the checkpoint's count)
  bool fixed_threads = false;  // keep that count even while other processes share the cores
  bool quiet = false;    // log to the output folder only
  bool verbose = false;  // every diagnostic on each log line
  bool force = false;    // overwrite a previous run in outdir
  int progress = -1;     // live progress line: 1 on, 0 off, -1 when stdout is a terminal
};

// Runs the scene to its end into options.outdir. Returns kExitOk, kExitNumerical, or kExitOther
// when stopped by SIGTERM/SIGINT (after writing a checkpoint). Throws InputError when the
// output folder holds another run (without force), std::runtime_error on I/O problems.
int run_scene(const Scene& scene, const RunOptions& options);

// Continues the run in `run_dir` from its newest readable checkpoint, with the stored resolved
// scene plus `overrides` (for example a later time.end_time).
int restart_run(const std::string& run_dir, const std::vector<std::string>& overrides,
                RunOptions options);

// What `rheo check` prints: particles per material, effects, kernel, time-step bounds, memory,
// bytes per frame and per checkpoint.
void describe_scene(const Scene& scene, std::ostream& out);

// The status a run leaves in OUTDIR/status: running, finished, failed, interrupted ("" if none).
std::string run_status(const std::string& outdir);

}  // namespace rheo
