#include "io/vtk_output.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkErrorCode.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "io/fileio.hpp"

namespace rheo {

namespace {

bool wants(const std::vector<std::string>& f, const char* name) {
  return std::find(f.begin(), f.end(), name) != f.end();
}

// Adds the time and writes binary XML, compressed as chosen (zlib at level 1: half the time of
// VTK's default level 5 for 1 % more bytes on a frame of the dam break; LZ4 in half the time of
// level 1, 40 % larger, docs/design-measurements.md): VTK renders the file into memory and
// write_atomically() puts it on disk (temporary name, then rename), so a reader never sees half
// a frame and a failed write reports the system's reason (ENOSPC, EFBIG) naming the file.
void write_grid(const std::string& path, vtkUnstructuredGrid* grid, double time, FrameCompression compression) {
  // VTK's own threads (its SMP back end, TBB in Debian's build) would spin after each frame on
  // the cores the solver's OpenMP threads use: a frame is written by this thread alone.
  static const bool sequential = [] {
    if (!vtkSMPTools::SetBackend("Sequential")) vtkSMPTools::Initialize(1);
    return true;
  }();
  (void)sequential;
  vtkNew<vtkDoubleArray> t;
  t->SetName("TimeValue");
  t->SetNumberOfTuples(1);
  t->SetValue(0, time);
  grid->GetFieldData()->AddArray(t);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->WriteToOutputStringOn();
  w->SetInputData(grid);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw binary
  switch (compression) {
    case FrameCompression::zlib:
      w->SetCompressorTypeToZLib();
      w->SetCompressionLevel(1);
      break;
    case FrameCompression::lz4: w->SetCompressorTypeToLZ4(); break;
    case FrameCompression::none: w->SetCompressorTypeToNone(); break;
  }
  if (w->Write() != 1)
    throw IoError("cannot write " + path + ": VTK: " + vtkErrorCode::GetStringFromErrorCode(w->GetErrorCode()));
  write_atomically(path, w->GetOutputString());
}

}  // namespace

namespace {
// Every field a frame can hold, in the order frames write them: the one list that
// `output.fields` is checked against (known_output_fields) and that frames are made from.
struct FrameField {
  const char* name;
  int components;
  bool integer;
  bool (*present)(const Particles&, const std::vector<Material>*);
  // Component c of particle i.
  double (*value)(const Particles&, const std::vector<Material>*, std::size_t i, int c);
};

using Mats = const std::vector<Material>*;
const FrameField kFrameFields[] = {
    {"velocity", 3, false, [](const Particles&, Mats) { return true; },
     [](const Particles& p, Mats, std::size_t i, int c) { return p.v[i][c]; }},
    {"acceleration", 3, false, [](const Particles&, Mats) { return true; },
     [](const Particles& p, Mats, std::size_t i, int c) { return p.a[i][c]; }},
    {"density", 1, false, [](const Particles& p, Mats) { return !p.rho.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return p.rho[i]; }},
    {"density_rate", 1, false, [](const Particles& p, Mats) { return !p.drho.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return p.drho[i]; }},
    {"pressure", 1, false, [](const Particles& p, Mats) { return !p.P.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return p.P[i]; }},
    {"phase", 1, true, [](const Particles&, Mats) { return true; },
     [](const Particles& p, Mats, std::size_t i, int) { return static_cast<double>(static_cast<int>(p.phase[i])); }},
    {"material", 1, true, [](const Particles&, Mats) { return true; },
     [](const Particles& p, Mats, std::size_t i, int) { return static_cast<double>(p.material[i]); }},
    {"id", 1, true, [](const Particles&, Mats) { return true; },
     [](const Particles& p, Mats, std::size_t i, int) { return static_cast<double>(p.id[i]); }},
    {"viscosity", 1, false, [](const Particles& p, Mats) { return !p.eta.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return p.eta[i]; }},
    {"surface", 1, true, [](const Particles& p, Mats) { return !p.surface.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return static_cast<double>(static_cast<int>(p.surface[i])); }},
    {"divr", 1, false, [](const Particles& p, Mats) { return !p.divr.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return p.divr[i]; }},
    {"normal", 3, false, [](const Particles& p, Mats) { return !p.normal.empty(); },
     [](const Particles& p, Mats, std::size_t i, int c) { return p.normal[i][c]; }},
    {"curvature", 1, false, [](const Particles& p, Mats) { return !p.curvature.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return p.curvature[i]; }},
    {"coordination", 1, true, [](const Particles& p, Mats) { return !p.coordination.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return static_cast<double>(p.coordination[i]); }},
    {"shift", 3, false, [](const Particles& p, Mats) { return !p.shift.empty(); },
     [](const Particles& p, Mats, std::size_t i, int c) { return p.shift[i][c]; }},
    {"chi", 1, false, [](const Particles& p, Mats) { return !p.chi.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return p.chi[i]; }},
    {"rk_fallback", 1, true, [](const Particles& p, Mats) { return !p.rk_fallback.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return static_cast<double>(static_cast<int>(p.rk_fallback[i])); }},
    {"temperature", 1, false, [](const Particles& p, Mats) { return !p.T.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return p.T[i]; }},
    {"energy", 1, false, [](const Particles& p, Mats) { return !p.e.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return p.e[i]; }},
    {"liquid_fraction", 1, false, [](const Particles& p, Mats m) { return !p.e.empty() && m != nullptr; },
     [](const Particles& p, Mats m, std::size_t i, int) {
       return (*m)[static_cast<std::size_t>(p.material[i])].thermal.liquid_fraction(p.e[i]);
     }},
    {"bond_count", 1, true, [](const Particles& p, Mats) { return !p.bonds.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) { return static_cast<double>(p.bonds[i].count); }},
    {"skin_count", 1, true, [](const Particles& p, Mats) { return !p.skin.empty(); },
     [](const Particles& p, Mats, std::size_t i, int) {
       int n = 0;
       for (int k = 0; k < p.skin[i].count; ++k) n += p.skin[i].rest[static_cast<std::size_t>(k)] > 0.0;
       return static_cast<double>(n);
     }},
};
}  // namespace

const std::vector<std::string>& known_output_fields() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const FrameField& f : kFrameFields) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

std::vector<FrameArray> frame_arrays(const Particles& p, const std::vector<std::string>& fields,
                                     const std::vector<Material>* materials) {
  const std::size_t n = p.n_local;
  std::vector<FrameArray> out;
  for (const FrameField& f : kFrameFields) {
    if (!wants(fields, f.name) || !f.present(p, materials)) continue;
    FrameArray a{f.name, f.components, f.integer, std::vector<double>(n * static_cast<std::size_t>(f.components))};
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < f.components; ++c)
        a.values[i * static_cast<std::size_t>(f.components) + static_cast<std::size_t>(c)] = f.value(p, materials, i, c);
    out.push_back(std::move(a));
  }
  return out;
}

void write_vtu(const std::string& path, const Particles& p, const std::vector<std::string>& fields,
               double time, const std::vector<Material>* materials, FrameCompression compression) {
  const std::size_t n = p.n_local;
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) pts->SetPoint(static_cast<vtkIdType>(i), p.x[i].data());
  grid->SetPoints(pts);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(n), static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const vtkIdType id = static_cast<vtkIdType>(i);
    cells->InsertNextCell(1, &id);
  }
  grid->SetCells(VTK_VERTEX, cells);
  for (const FrameArray& f : frame_arrays(p, fields, materials)) {
    vtkSmartPointer<vtkDataArray> a;
    if (f.name == "id") a = vtkSmartPointer<vtkTypeInt64Array>::New();
    else if (f.integer) a = vtkSmartPointer<vtkIntArray>::New();
    else a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(f.name.c_str());
    a->SetNumberOfComponents(f.components);
    a->SetNumberOfTuples(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < f.components; ++c)
        a->SetComponent(static_cast<vtkIdType>(i), c, f.values[i * static_cast<std::size_t>(f.components) + static_cast<std::size_t>(c)]);
    grid->GetPointData()->AddArray(a);
  }
  write_grid(path, grid, time, compression);
}

void write_pvtu(const std::string& path, const std::vector<FrameArray>& arrays, const std::vector<std::string>& pieces) {
  // The types write_vtu gives each array.
  auto type = [](const FrameArray& f) { return f.name == "id" ? "Int64" : f.integer ? "Int32" : "Float64"; };
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <PUnstructuredGrid GhostLevel=\"0\">\n"
      << "    <PPointData>\n";
  for (const FrameArray& f : arrays)
    out << "      <PDataArray type=\"" << type(f) << "\" Name=\"" << f.name << "\" NumberOfComponents=\"" << f.components
        << "\"/>\n";
  out << "    </PPointData>\n"
      << "    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  for (const std::string& piece : pieces) out << "    <Piece Source=\"" << piece << "\"/>\n";
  out << "  </PUnstructuredGrid>\n</VTKFile>\n";
  write_atomically(path, out.str());
}

void write_bonds_vtu(const std::string& path, const Particles& p, double time, const Vec& period,
                     FrameCompression compression) {
  const std::size_t n = p.n_local;
  std::vector<std::int64_t> index;
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<std::size_t>(p.id[i]);
    if (index.size() <= id) index.resize(id + 1, -1);
    index[id] = static_cast<std::int64_t>(i);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> rest;
  rest->SetName("rest_length");
  vtkNew<vtkIntArray> kind;
  kind->SetName("kind");
  vtkNew<vtkTypeInt64Array> ids;
  ids->SetName("id");
  // Each bond once: from the end with the smaller id, or from the only end that holds it (a
  // skin bond to a wall). Forming skin bonds (rest length 0) are not drawn.
  auto draw = [&](const auto& lists, int which) {
    for (std::size_t i = 0; i < n && !lists.empty(); ++i) {
      const auto& l = lists[i];
      for (int k = 0; k < l.count; ++k) {
        const std::int64_t partner = l.partner[static_cast<std::size_t>(k)];
        const double r0 = l.rest[static_cast<std::size_t>(k)];
        if (r0 <= 0.0) continue;
        const auto j = static_cast<std::size_t>(index[static_cast<std::size_t>(partner)]);
        if (partner < p.id[i] && lists[j].find(p.id[i]) >= 0) continue;
        Vec xj = p.x[j];
        for (int a = 0; a < 3; ++a)
          if (period[a] > 0.0) xj[a] -= period[a] * std::round((xj[a] - p.x[i][a]) / period[a]);
        const vtkIdType cell[2] = {pts->InsertNextPoint(p.x[i].data()), pts->InsertNextPoint(xj.data())};
        ids->InsertNextValue(p.id[i]);
        ids->InsertNextValue(partner);
        lines->InsertNextCell(2, cell);
        rest->InsertNextValue(r0);
        kind->InsertNextValue(which);
      }
    }
  };
  draw(p.bonds, 0);
  draw(p.skin, 1);
  grid->SetPoints(pts);
  grid->SetCells(VTK_LINE, lines);
  grid->GetPointData()->AddArray(ids);
  grid->GetCellData()->AddArray(rest);
  grid->GetCellData()->AddArray(kind);
  write_grid(path, grid, time, compression);
}

void PvdIndex::add(double time, const std::string& relative_file) {
  entries_.emplace_back(time, relative_file);
  write();
}

void PvdIndex::assign(std::vector<std::pair<double, std::string>> entries) {
  entries_ = std::move(entries);
  write();
}

void PvdIndex::write() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  out << std::setprecision(17);
  for (const auto& [t, f] : entries_)
    out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  write_atomically(path_, out.str());
}

}  // namespace rheo
