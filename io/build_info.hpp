#pragma once
// What this rheo is: version, commit and build options (`rheo --version`, the first lines of
// every log.txt and scene.resolved.yaml). Filled in at build time (scripts/build_info.cmake).
#include <string>

namespace rheo {

struct BuildInfo {
  std::string version;
  std::string commit;      // short hash, "+changes" when the tree differed from it
  std::string compiler;
  std::string build_type;
  std::string options;     // optional physics, parallelism, sanitizers
  // One line: "rheo 0.1.0 (commit 1a2b3c4d5e6f, GNU 12.2.0, Release; OpenMP, no MPI, ...)".
  std::string line() const {
    return "rheo " + version + " (commit " + commit + ", " + compiler + ", " + build_type + "; " + options + ")";
  }
};

const BuildInfo& build_info();

}  // namespace rheo
