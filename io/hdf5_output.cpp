#include "io/hdf5_output.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/fileio.hpp"
#include "io/vtk_output.hpp"

namespace rheo {

namespace {

// A file whose close failed (its flush hit a full disk) stays in HDF5's list of open files in a
// broken state, and the library's clean-up at exit crashes on it (HDF5 1.10: SIGSEGV in
// H5F__close_cb). That clean-up is skipped: the writers close every file themselves, and the
// end of the process releases the rest. It has to be said before the first HDF5 call, hence
// at static initialisation (no static initialiser calls HDF5).
const bool g_no_hdf5_atexit = (H5dont_atexit(), true);

extern "C" herr_t find_system_message(unsigned, const H5E_error2_t* e, void* out) {
  // The sec2 driver's description carries the system's message: "..., error message = '...', ...".
  static const std::string key = "error message = '";
  auto& reason = *static_cast<std::string*>(out);
  const std::string desc = e->desc ? e->desc : "";
  const auto at = desc.find(key);
  if (reason.empty() && at != std::string::npos) {
    const auto end = desc.find('\'', at + key.size());
    reason = desc.substr(at + key.size(), end == std::string::npos ? std::string::npos : end - at - key.size());
  }
  return 0;
}

void write_dataset(hid_t file, const std::string& name, hid_t type, const void* data, hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  const hid_t set = H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t status = set < 0 ? -1 : 0;
  if (status == 0 && rows > 0) status = H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  // The reason is read before the closes below, which reset HDF5's error stack.
  const std::string reason = status < 0 ? hdf5_error_reason() : "";
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  if (status < 0) throw IoError(reason + " (write dataset " + name + ")");
}

std::string data_item(const std::string& file, const std::string& set, std::size_t n, int components, bool integer) {
  const std::string dims = components > 1 ? fmt::format("{} {}", n, components) : fmt::format("{}", n);
  return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"8\" Format=\"HDF\">{}:/{}</DataItem>",
                     dims, integer ? "Int" : "Float", file, set);
}

}  // namespace

std::string hdf5_error_reason() {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, find_system_message, &reason);
  if (reason.empty()) {
    // No system call failed: the innermost HDF5 description says what did.
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD,
             [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
               if (n == 0 && e->desc) *static_cast<std::string*>(out) = std::string("HDF5: ") + e->desc;
               return 0;
             },
             &reason);
  }
  return reason.empty() ? "HDF5 error" : reason;
}

void write_h5_frame(const std::string& path, const Particles& p, const std::vector<std::string>& fields,
                    double time, const std::vector<Material>* materials) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  test_hooks::before_write(path);
  const std::string tmp = path + ".tmp";
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw IoError("cannot write " + path + ": " + hdf5_error_reason());
  try {
    const std::size_t n = p.n_local;
    write_dataset(file, "position", H5T_NATIVE_DOUBLE, p.x.data(), n, 3);
    for (const FrameArray& a : frame_arrays(p, fields, materials)) {
      if (a.integer) {
        std::vector<std::int64_t> v(a.values.begin(), a.values.end());
        write_dataset(file, a.name, H5T_NATIVE_INT64, v.data(), n, static_cast<hsize_t>(a.components));
      } else {
        write_dataset(file, a.name, H5T_NATIVE_DOUBLE, a.values.data(), n, static_cast<hsize_t>(a.components));
      }
    }
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(file, "time", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t written = attr < 0 ? -1 : H5Awrite(attr, H5T_NATIVE_DOUBLE, &time);
    const std::string reason = written < 0 ? hdf5_error_reason() : "";
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    if (written < 0) throw IoError(reason + " (write the time)");
    // Closing flushes the cached metadata: a full disk may first show here.
    if (H5Fclose(file) < 0) throw IoError(hdf5_error_reason() + " (close)");
  } catch (const IoError& e) {
    H5Fclose(file);  // fails harmlessly when the close above already released it
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": " + e.what());
  }
  rename_file(tmp, path);
}

void XdmfIndex::add(const std::string& dir, double time, const std::string& relative_file) {
  grids_.push_back(grid(dir, time, relative_file, grids_.size()));
  write();
}

std::string XdmfIndex::grid(const std::string& dir, double time, const std::string& relative_file, std::size_t index) {
  // The grid names the datasets the frame file holds: read them back from the file.
  const std::string full = (std::filesystem::path(dir) / relative_file).string();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(full.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot open " + full);
  struct Item { std::string name; hsize_t rows, cols; bool integer; };
  std::vector<Item> items;
  H5Literate(file, H5_INDEX_NAME, H5_ITER_INC, nullptr,
             [](hid_t g, const char* name, const H5L_info_t*, void* out) -> herr_t {
               const hid_t set = H5Dopen2(g, name, H5P_DEFAULT);
               if (set < 0) return 0;
               const hid_t space = H5Dget_space(set), type = H5Dget_type(set);
               hsize_t dims[2] = {0, 1};
               H5Sget_simple_extent_dims(space, dims, nullptr);
               const bool integer = H5Tget_class(type) == H5T_INTEGER;
               static_cast<std::vector<Item>*>(out)->push_back({name, dims[0], dims[1], integer});
               H5Tclose(type);
               H5Sclose(space);
               H5Dclose(set);
               return 0;
             },
             &items);
  H5Fclose(file);
  std::string g = fmt::format("<Grid Name=\"frame_{}\" GridType=\"Uniform\"><Time Value=\"{:.17g}\"/>", index, time);
  std::size_t n = 0;
  for (const Item& it : items) {
    if (it.name != "position") continue;
    n = it.rows;
    g += fmt::format("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>", n);
    g += "<Geometry GeometryType=\"XYZ\">" + data_item(relative_file, "position", n, 3, false) + "</Geometry>";
  }
  for (const Item& it : items) {
    if (it.name == "position") continue;
    g += fmt::format("<Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">", it.name,
                     it.cols == 3 ? "Vector" : "Scalar");
    g += data_item(relative_file, it.name, it.rows, static_cast<int>(it.cols), it.integer) + "</Attribute>";
  }
  g += "</Grid>";
  return g;
}

void XdmfIndex::restore(const std::string& dir, const std::vector<double>& times,
                        const std::function<std::string(std::int64_t)>& file_of) {
  grids_.clear();
  for (std::size_t k = 0; k < times.size(); ++k)
    grids_.push_back(grid(dir, times[k], file_of(static_cast<std::int64_t>(k)), k));
  write();
}

void XdmfIndex::write() const {
  std::string out = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
                    "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& g : grids_) out += g + '\n';
  out += "</Grid>\n</Domain>\n</Xdmf>\n";
  write_atomically(path_, out);
}

}  // namespace rheo
