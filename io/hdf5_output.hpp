#pragma once
// HDF5 particle frames that ParaView opens directly: one HDF5 file per frame (datasets
// `position` (n, 3) and one per output field) and an XDMF index `particles.xmf` (a temporal
// collection of Polyvertex grids pointing into those files), rewritten atomically after each
// frame like the .pvd index. Also readable with h5py.
#include <functional>
#include <string>
#include <vector>

#include "physics/material.hpp"
#include "solver/particles.hpp"

namespace rheo {

// Writes the owned particles with the named fields (temporary file, then rename). Throws
// IoError naming the file and the reason (e.g. "No space left on device").
void write_h5_frame(const std::string& path, const Particles& p, const std::vector<std::string>& fields,
                    double time, const std::vector<Material>* materials = nullptr);

// Why the HDF5 call that just failed did: the system's message when a system call failed
// (e.g. "No space left on device"), else HDF5's innermost description.
std::string hdf5_error_reason();

class XdmfIndex {
 public:
  explicit XdmfIndex(std::string path) : path_(std::move(path)) {}
  // Adds the frame `relative_file` (relative to `dir`, which holds the index) and rewrites it.
  void add(const std::string& dir, double time, const std::string& relative_file);
  // A restarted run: the first times.size() frames, named by `file_of(k)`.
  void restore(const std::string& dir, const std::vector<double>& times,
               const std::function<std::string(std::int64_t)>& file_of);
  const std::string& path() const { return path_; }

 private:
  static std::string grid(const std::string& dir, double time, const std::string& relative_file, std::size_t index);
  void write() const;
  std::string path_;
  std::vector<std::string> grids_;  // one <Grid> element per frame
};

}  // namespace rheo
