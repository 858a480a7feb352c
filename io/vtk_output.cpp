#include "io/vtk_output.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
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

// Adds the time and writes binary zlib-compressed XML: VTK renders the file into memory and
// write_atomically() puts it on disk (temporary name, then rename), so a reader never sees half
// a frame and a failed write reports the system's reason (ENOSPC, EFBIG) naming the file.
void write_grid(const std::string& path, vtkUnstructuredGrid* grid, double time) {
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
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1)
    throw IoError("cannot write " + path + ": VTK: " + vtkErrorCode::GetStringFromErrorCode(w->GetErrorCode()));
  write_atomically(path, w->GetOutputString());
}

}  // namespace

std::vector<FrameArray> frame_arrays(const Particles& p, const std::vector<std::string>& fields,
                                     const std::vector<Material>* materials) {
  const std::size_t n = p.n_local;
  std::vector<FrameArray> out;
  auto scalar = [&](const char* name, bool integer, auto get) {
    if (!wants(fields, name)) return;
    FrameArray a{name, 1, integer, std::vector<double>(n)};
    for (std::size_t i = 0; i < n; ++i) a.values[i] = static_cast<double>(get(i));
    out.push_back(std::move(a));
  };
  auto vector = [&](const char* name, const std::vector<Vec>& v) {
    if (!wants(fields, name) || v.empty()) return;
    FrameArray a{name, 3, false, std::vector<double>(3 * n)};
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) a.values[3 * i + static_cast<std::size_t>(c)] = v[i][c];
    out.push_back(std::move(a));
  };
  auto field = [&](const char* name, const auto& v) {
    if (!v.empty()) scalar(name, false, [&](std::size_t i) { return v[i]; });
  };
  auto ints = [&](const char* name, const auto& v) {
    if (!v.empty()) scalar(name, true, [&](std::size_t i) { return static_cast<int>(v[i]); });
  };
  vector("velocity", p.v);
  vector("acceleration", p.a);
  field("density", p.rho);
  field("density_rate", p.drho);
  field("pressure", p.P);
  ints("phase", p.phase);
  ints("material", p.material);
  scalar("id", true, [&](std::size_t i) { return p.id[i]; });
  field("viscosity", p.eta);
  ints("surface", p.surface);
  field("divr", p.divr);
  vector("normal", p.normal);
  ints("coordination", p.coordination);
  vector("shift", p.shift);
  field("chi", p.chi);
  ints("rk_fallback", p.rk_fallback);
  field("temperature", p.T);
  field("energy", p.e);
  if (!p.e.empty() && materials)
    scalar("liquid_fraction", false, [&](std::size_t i) {
      return (*materials)[static_cast<std::size_t>(p.material[i])].thermal.liquid_fraction(p.e[i]);
    });
  if (!p.bonds.empty()) scalar("bond_count", true, [&](std::size_t i) { return p.bonds[i].count; });
  return out;
}

void write_vtu(const std::string& path, const Particles& p, const std::vector<std::string>& fields,
               double time, const std::vector<Material>* materials) {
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
  write_grid(path, grid, time);
}

void write_bonds_vtu(const std::string& path, const Particles& p, double time, const Vec& period) {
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
  vtkNew<vtkTypeInt64Array> ids;
  ids->SetName("id");
  for (std::size_t i = 0; i < n && !p.bonds.empty(); ++i) {
    const BondList& l = p.bonds[i];
    for (int k = 0; k < l.count; ++k) {
      const std::int64_t partner = l.partner[static_cast<std::size_t>(k)];
      if (partner < p.id[i]) continue;  // each bond once
      const auto j = static_cast<std::size_t>(index[static_cast<std::size_t>(partner)]);
      Vec xj = p.x[j];
      for (int a = 0; a < 3; ++a)
        if (period[a] > 0.0) xj[a] -= period[a] * std::round((xj[a] - p.x[i][a]) / period[a]);
      const vtkIdType a = pts->InsertNextPoint(p.x[i].data());
      const vtkIdType b = pts->InsertNextPoint(xj.data());
      ids->InsertNextValue(p.id[i]);
      ids->InsertNextValue(partner);
      const vtkIdType cell[2] = {a, b};
      lines->InsertNextCell(2, cell);
      rest->InsertNextValue(l.rest[static_cast<std::size_t>(k)]);
    }
  }
  grid->SetPoints(pts);
  grid->SetCells(VTK_LINE, lines);
  grid->GetPointData()->AddArray(ids);
  grid->GetCellData()->AddArray(rest);
  write_grid(path, grid, time);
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
