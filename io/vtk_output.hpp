#pragma once
// ParaView output: one VTK XML unstructured-grid file per frame (binary, compressed with zlib,
// LZ4 or not at all, written by the VTK library) and a .pvd index rewritten atomically after
// every frame.
#include <string>
#include <vector>

#include "physics/material.hpp"
#include "solver/particles.hpp"

namespace rheo {

// How a frame's binary data is compressed (output.compression): zlib at level 1, VTK's LZ4
// (a frame written in half the time, 40 % larger), or none. Every VTK reader reads all three.
enum class FrameCompression { zlib, lz4, none };

// One point array of a frame, in the order and with the names of known_output_fields():
// values row-major (n x components); `integer` arrays hold exact integers.
struct FrameArray {
  std::string name;
  int components = 1;
  bool integer = false;
  std::vector<double> values;
};

// The names of every field a frame can hold (what `output.fields` may list).
const std::vector<std::string>& known_output_fields();

// The arrays a frame holds for the named fields; fields the run does not have are skipped.
std::vector<FrameArray> frame_arrays(const Particles& p, const std::vector<std::string>& fields,
                                     const std::vector<Material>* materials);

// Writes the owned particles of `p` with the named fields (see known_output_fields()).
// Fields the run does not have are skipped. Throws std::runtime_error on I/O failure.
// `materials` (optional) gives derived fields such as the liquid fraction.
void write_vtu(const std::string& path, const Particles& p, const std::vector<std::string>& fields,
               double time, const std::vector<Material>* materials = nullptr,
               FrameCompression compression = FrameCompression::zlib);

// The parallel index of a frame written as pieces (one .vtu per rank): `arrays` as in the
// pieces (frame_arrays of any rank that holds particles), `pieces` their file names relative to
// the index.
void write_pvtu(const std::string& path, const std::vector<FrameArray>& arrays, const std::vector<std::string>& pieces);

// Bonds as VTK lines (each bond once, between the two particle positions; periodic bonds are
// drawn to the partner's nearest image), with point array `id` and cell array `rest_length`.
void write_bonds_vtu(const std::string& path, const Particles& p, double time, const Vec& period,
                     FrameCompression compression = FrameCompression::zlib);

class PvdIndex {
 public:
  explicit PvdIndex(std::string path) : path_(std::move(path)) {}
  // Adds a frame (file name relative to the .pvd) and rewrites the index via rename().
  void add(double time, const std::string& relative_file);
  // Replaces every entry (a restarted run's frames so far) and rewrites the index.
  void assign(std::vector<std::pair<double, std::string>> entries);
  const std::string& path() const { return path_; }
  std::size_t frames() const { return entries_.size(); }

 private:
  std::string path_;
  void write() const;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace rheo
