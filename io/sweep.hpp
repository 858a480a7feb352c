#pragma once
// Parameter sweeps: the cartesian product of swept keys over a base scene, one folder per case
// (its resolved scene in scene.yaml, its run beside it), run locally with N parallel jobs or
// written out as a GNU parallel job list and a Slurm job-array script, and summarised in
// summary.csv (one row per case: swept values, status, exit code, wall time, final metrics).
#include <string>
#include <utility>
#include <vector>

namespace rheo {

struct SweepSpec {
  std::string scene;                   // base scene file
  std::vector<std::string> fixed;      // key.path=value applied to every case
  std::vector<std::pair<std::string, std::vector<std::string>>> parameters;  // key, values (YAML)
  std::vector<std::string> metrics{"kinetic_energy"};  // thermo.csv columns, final row
};

// A sweep file (YAML): scene (relative to the file), parameters {key: [values]}, optional
// set [key=value, ...] and metrics [column, ...]. Errors name file, line and column.
SweepSpec read_sweep_file(const std::string& path);

// "v1,v2,..." split at top-level commas ("[0, 1],[2, 3]" gives two lists).
std::vector<std::string> split_sweep_values(const std::string& text);

struct SweepOptions {
  std::string outdir = "sweep";
  int jobs = 1;
  int threads = 0;          // per case; 0: cores / jobs
  std::string emit;         // "", "parallel" or "slurm": write the files, run nothing
  int ranks = 1;            // MPI ranks per case (Slurm tasks, started with srun); > 1 needs emit slurm
  bool summary_only = false;
  std::string program;      // this executable, for the cases' command lines
};

// Expands, validates every case (all errors at once, before anything is written), writes the
// case folders, runs or emits, writes summary.csv. Returns 0 when every case finished.
int run_sweep(const SweepSpec& spec, const SweepOptions& options);

}  // namespace rheo
