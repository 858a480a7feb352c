#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <type_traits>

#include "io/fileio.hpp"
#include "io/hdf5_output.hpp"

namespace rheo {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "rheo checkpoint";

// How a field's element maps onto HDF5: a scalar type and a number of components.
template <class T>
struct Layout;
template <> struct Layout<double> { static hid_t type() { return H5T_NATIVE_DOUBLE; } static constexpr int n = 1; };
template <> struct Layout<std::int64_t> { static hid_t type() { return H5T_NATIVE_INT64; } static constexpr int n = 1; };
template <> struct Layout<int> { static hid_t type() { return H5T_NATIVE_INT; } static constexpr int n = 1; };
template <> struct Layout<std::uint8_t> { static hid_t type() { return H5T_NATIVE_UINT8; } static constexpr int n = 1; };
template <> struct Layout<Phase> { static hid_t type() { return H5T_NATIVE_UINT8; } static constexpr int n = 1; };
template <> struct Layout<Motion> { static hid_t type() { return H5T_NATIVE_UINT8; } static constexpr int n = 1; };
template <> struct Layout<SurfaceClass> { static hid_t type() { return H5T_NATIVE_UINT8; } static constexpr int n = 1; };
template <> struct Layout<Vec> { static hid_t type() { return H5T_NATIVE_DOUBLE; } static constexpr int n = 3; };
template <> struct Layout<Mat> { static hid_t type() { return H5T_NATIVE_DOUBLE; } static constexpr int n = 9; };
template <> struct Layout<RKCoefficients> { static hid_t type() { return H5T_NATIVE_DOUBLE; } static constexpr int n = 40; };
// Bond lists as raw bytes of this build's layout; the element size is checked on reading.
template <> struct Layout<BondList> { static hid_t type() { return H5T_NATIVE_UINT8; } static constexpr int n = sizeof(BondList); };
template <> struct Layout<SkinList> { static hid_t type() { return H5T_NATIVE_UINT8; } static constexpr int n = sizeof(SkinList); };

static_assert(sizeof(Vec) == 3 * sizeof(double) && sizeof(Mat) == 9 * sizeof(double) &&
                  sizeof(RKCoefficients) == 40 * sizeof(double),
              "particle field layouts must be packed doubles");

// RAII for HDF5 identifiers.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw IoError(hdf5_error_reason() + " (" + what + ")");
  }
  ~Id() { if (id_ >= 0) close_(id_); }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw IoError(hdf5_error_reason() + " (" + what + ")");
}

void write_array(hid_t loc, const std::string& name, hid_t type, const void* data, hsize_t rows,
                 hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  Id space(H5Screate_simple(2, dims, nullptr), H5Sclose, "create a dataspace");
  Id set(H5Dcreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
         "create dataset " + name);
  if (rows * cols > 0) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
}

void write_text(hid_t loc, const std::string& name, const std::string& text) {
  write_array(loc, name, H5T_NATIVE_CHAR, text.data(), text.size(), 1);
}

template <class T>
void write_attribute(hid_t loc, const std::string& name, T value) {
  Id space(H5Screate(H5S_SCALAR), H5Sclose, "create a dataspace");
  Id a(H5Acreate2(loc, name.c_str(), Layout<T>::type(), space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
       "create attribute " + name);
  check(H5Awrite(a, Layout<T>::type(), &value), "write attribute " + name);
}

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ": error: " + what + "\n");
  }
  // Rows and columns of a 2-D dataset; rows = -1 when it does not exist.
  std::pair<long long, long long> shape(hid_t loc, const std::string& name) const {
    if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) <= 0) return {-1, 0};
    Id set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, "open " + name);
    Id space(H5Dget_space(set), H5Sclose, "read the shape of " + name);
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space) != 2) fail("dataset " + name + " is not 2-D");
    H5Sget_simple_extent_dims(space, dims, nullptr);
    return {static_cast<long long>(dims[0]), static_cast<long long>(dims[1])};
  }
  void read(hid_t loc, const std::string& name, hid_t type, void* data) const {
    Id set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, "open " + name);
    if (H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) fail("cannot read " + name);
  }
  std::string text(hid_t loc, const std::string& name) const {
    const auto [rows, cols] = shape(loc, name);
    if (rows < 0) fail("no '" + name + "' in the checkpoint");
    std::string s(static_cast<std::size_t>(rows * cols), '\0');
    if (!s.empty()) read(loc, name, H5T_NATIVE_CHAR, s.data());
    return s;
  }
  template <class T>
  T attribute(hid_t loc, const std::string& name) const {
    if (H5Aexists(loc, name.c_str()) <= 0) fail("no attribute '" + name + "' in the checkpoint");
    Id a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + name);
    T value{};
    if (H5Aread(a, Layout<T>::type(), &value) < 0) fail("cannot read attribute " + name);
    return value;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Silences HDF5's own error stack printing; our messages name the file and what is wrong.
struct QuietHdf5 {
  QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};

hid_t open_for_reading(const std::string& path) {
  static QuietHdf5 quiet;
  if (!fs::exists(path)) throw InputError(path + ": error: no such checkpoint\n");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(path + ": error: not a readable HDF5 file (incomplete or damaged)\n");
  return f;
}

extern "C" herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

}  // namespace

void write_checkpoint(const std::string& path, const Particles& p_const, const Checkpoint& c) {
  static QuietHdf5 quiet;
  // for_each_field is non-const (it serves reordering too); writing only reads.
  auto& p = const_cast<Particles&>(p_const);
  test_hooks::before_write(path);
  const std::string tmp = path + ".tmp";
  hid_t file = -1;
  try {
    file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) throw IoError(hdf5_error_reason() + " (create " + tmp + ")");
    {
      Id root(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose, "open /");
      write_text(root, "format", kFormat);
      write_attribute<int>(root, "version", kCheckpointVersion);
      write_attribute<int>(root, "dimension", p.dim);
      write_attribute<std::int64_t>(root, "particles", static_cast<std::int64_t>(p.n_local));
      write_attribute<int>(root, "threads", c.threads);
      write_text(root, "scene", c.scene);
      write_text(root, "scene_path", c.scene_path);
    }
    {
      Id g(H5Gcreate2(file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create /particles");
      p.for_each_field([&](const char* name, auto& field) {
        using T = typename std::decay_t<decltype(field)>::value_type;
        if (field.empty()) return;  // not allocated in this scene
        write_array(g, name, Layout<T>::type(), field.data(), p.n_local, Layout<T>::n);
      });
    }
    // Test hooks: RHEO_TEST_DIE_IN_CHECKPOINT=K dies like kill -9 halfway through writing the
    // K-th checkpoint of the run (OutputProgress::checkpoints counts it), RHEO_TEST_DIE_IN_WRITE
    // halfway through the one of that name (fileio.hpp), leaving a partial temporary file behind.
    if (const char* die = std::getenv("RHEO_TEST_DIE_IN_CHECKPOINT");
        (die && std::atoll(die) == c.output.checkpoints) || test_hooks::die_in_write(path)) {
      H5Fflush(file, H5F_SCOPE_GLOBAL);
      std::_Exit(137);
    }
    {
      Id g(H5Gcreate2(file, "run", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create /run");
      write_attribute<std::int64_t>(g, "step", c.run.step);
      write_attribute<double>(g, "time", c.run.time);
      write_attribute<double>(g, "dt", c.run.dt);
      write_attribute<int>(g, "neighbor_builds", c.run.neighbor_builds);
      write_attribute<std::int64_t>(g, "particle_steps", c.run.particle_steps);
      write_text(g, "active_bound", c.run.active_bound);
      write_attribute<double>(g, "time_origin", c.run.time_origin);
      write_attribute<std::int64_t>(g, "step_origin", c.run.step_origin);
      write_array(g, "x_at_build", H5T_NATIVE_DOUBLE, c.run.x_at_build.data(), c.run.x_at_build.size(), 3);
    }
    {
      Id g(H5Gcreate2(file, "effects", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create /effects");
      write_attribute<std::int64_t>(g, "count", static_cast<std::int64_t>(c.run.effects.size()));
      for (std::size_t k = 0; k < c.run.effects.size(); ++k) {
        Id e(H5Gcreate2(g, std::to_string(k).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
             "create /effects/" + std::to_string(k));
        for (const auto& [key, value] : c.run.effects[k]) write_attribute<double>(e, key, value);
      }
    }
    {
      Id g(H5Gcreate2(file, "output", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create /output");
      write_attribute<std::int64_t>(g, "frames", c.output.frames);
      write_attribute<double>(g, "next_frame_time", c.output.next_frame_time);
      write_attribute<std::int64_t>(g, "last_frame_step", c.output.last_frame_step);
      write_attribute<double>(g, "next_checkpoint_time", c.output.next_checkpoint_time);
      write_attribute<std::int64_t>(g, "checkpoints", c.output.checkpoints);
      write_array(g, "frame_times", H5T_NATIVE_DOUBLE, c.output.frame_times.data(), c.output.frame_times.size(), 1);
    }
    // Closing flushes the cached metadata: a full disk may first show here.
    const hid_t f = file;
    file = -1;
    if (H5Fclose(f) < 0) throw IoError(hdf5_error_reason() + " (close)");
    // On disk before the rename, so the new name never points at data a power cut could lose.
    sync_path(tmp);
  } catch (const std::exception& e) {
    if (file >= 0) H5Fclose(file);
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": " + e.what());
  }
  rename_file(tmp, path);
  sync_path(fs::path(path).parent_path());
}

Checkpoint read_checkpoint(const std::string& path) {
  Id file(open_for_reading(path), H5Fclose, "open " + path);
  Reader r(path);
  Id root(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose, "open /");
  if (r.shape(root, "format").first < 0 || r.text(root, "format") != kFormat) r.fail("not a rheo checkpoint");
  const int version = r.attribute<int>(root, "version");
  if (version != kCheckpointVersion)
    r.fail("checkpoint format version " + std::to_string(version) + ", this rheo reads version " +
           std::to_string(kCheckpointVersion));
  Checkpoint c;
  c.threads = r.attribute<int>(root, "threads");
  c.scene = r.text(root, "scene");
  c.scene_path = r.text(root, "scene_path");
  if (H5Lexists(file, "run", H5P_DEFAULT) <= 0 || H5Lexists(file, "output", H5P_DEFAULT) <= 0)
    r.fail("incomplete checkpoint (no /run or /output)");
  {
    Id g(H5Gopen2(file, "run", H5P_DEFAULT), H5Gclose, "open /run");
    c.run.step = r.attribute<std::int64_t>(g, "step");
    c.run.time = r.attribute<double>(g, "time");
    c.run.dt = r.attribute<double>(g, "dt");
    c.run.neighbor_builds = r.attribute<int>(g, "neighbor_builds");
    c.run.particle_steps = r.attribute<std::int64_t>(g, "particle_steps");
    c.run.active_bound = r.text(g, "active_bound");
    c.run.time_origin = r.attribute<double>(g, "time_origin");
    c.run.step_origin = r.attribute<std::int64_t>(g, "step_origin");
    const auto [rows, cols] = r.shape(g, "x_at_build");
    if (rows < 0 || cols != 3) r.fail("x_at_build missing or not (n, 3)");
    c.run.x_at_build.resize(static_cast<std::size_t>(rows));
    if (rows > 0) r.read(g, "x_at_build", H5T_NATIVE_DOUBLE, c.run.x_at_build.data());
  }
  {
    Id g(H5Gopen2(file, "effects", H5P_DEFAULT), H5Gclose, "open /effects");
    const auto count = r.attribute<std::int64_t>(g, "count");
    for (std::int64_t k = 0; k < count; ++k) {
      Id e(H5Gopen2(g, std::to_string(k).c_str(), H5P_DEFAULT), H5Gclose, "open /effects/" + std::to_string(k));
      Diagnostics d;
      std::vector<std::string> names;
      H5Aiterate2(e, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names);
      for (const auto& name : names) d.emplace_back(name, r.attribute<double>(e, name));
      c.run.effects.push_back(std::move(d));
    }
  }
  {
    Id g(H5Gopen2(file, "output", H5P_DEFAULT), H5Gclose, "open /output");
    c.output.frames = r.attribute<std::int64_t>(g, "frames");
    c.output.next_frame_time = r.attribute<double>(g, "next_frame_time");
    c.output.last_frame_step = r.attribute<std::int64_t>(g, "last_frame_step");
    c.output.next_checkpoint_time = r.attribute<double>(g, "next_checkpoint_time");
    c.output.checkpoints = r.attribute<std::int64_t>(g, "checkpoints");
    const auto [rows, cols] = r.shape(g, "frame_times");
    c.output.frame_times.resize(static_cast<std::size_t>(std::max(0LL, rows)));
    if (rows > 0) r.read(g, "frame_times", H5T_NATIVE_DOUBLE, c.output.frame_times.data());
    (void)cols;
  }
  return c;
}

void read_checkpoint_particles(const std::string& path, Particles& p) {
  Id file(open_for_reading(path), H5Fclose, "open " + path);
  Reader r(path);
  Id root(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose, "open /");
  const int dim = r.attribute<int>(root, "dimension");
  if (dim != p.dim) r.fail("the checkpoint is " + std::to_string(dim) + "D, the scene " + std::to_string(p.dim) + "D");
  const auto n = static_cast<std::size_t>(r.attribute<std::int64_t>(root, "particles"));
  Id g(H5Gopen2(file, "particles", H5P_DEFAULT), H5Gclose, "open /particles");
  p.drop_halo();
  p.for_each_field([&](const char* name, auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    const auto [rows, cols] = r.shape(g, name);
    if (field.empty() && rows < 0) return;  // neither the scene nor the checkpoint has it
    if (field.empty()) r.fail(std::string("field '") + name + "' is in the checkpoint but the scene's effects do not use it");
    if (rows < 0) r.fail(std::string("field '") + name + "' is needed by the scene but not in the checkpoint");
    if (static_cast<std::size_t>(rows) != n || cols != Layout<T>::n)
      r.fail(std::string("field '") + name + "' has shape (" + std::to_string(rows) + ", " + std::to_string(cols) +
             "), expected (" + std::to_string(n) + ", " + std::to_string(Layout<T>::n) + ")");
    field.resize(n);
    if (n > 0) r.read(g, name, Layout<T>::type(), field.data());
  });
  p.n_local = n;
}

std::vector<std::string> list_checkpoints(const std::string& run_dir) {
  std::vector<std::string> files;
  const fs::path dir = fs::path(run_dir) / "checkpoints";
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".h5") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());  // names carry the zero-padded step
  return files;
}

}  // namespace rheo
