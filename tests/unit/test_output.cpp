// Output files: VTK XML frames readable by VTK's own reader, the .pvd index, thermo.csv,
// the resolved scene; identical bytes for 1 and 2 threads.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "io/checkpoint.hpp"
#include "io/run_output.hpp"
#include "tests/test_util.hpp"

namespace rheo {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rheo_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(Output, FramesLoadInVtkWithCountsTimesAndArrays) {
  const Scene sc = load_scene(test::config("dam_break.yaml"),
                              {"time.steps=40", "output.every_steps=20"});
  const fs::path out = fresh_dir("frames");
  RunOptions opt;
  opt.outdir = out.string();
  opt.quiet = true;
  ASSERT_EQ(run_scene(sc, opt), kExitOk);

  // The .pvd lists three frames (t = 0, 20 dt, 40 dt), each file present.
  const std::string pvd = slurp(out / "particles.pvd");
  const std::regex entry("timestep=\"([^\"]+)\" group=\"\" part=\"0\" file=\"([^\"]+)\"");
  std::vector<std::pair<double, std::string>> frames;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it)
    frames.emplace_back(std::stod((*it)[1]), (*it)[2]);
  ASSERT_EQ(frames.size(), 3u);
  const double dt = sc.time.dt;
  const double times[3] = {0.0, 20 * dt, 40 * dt};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(frames[k].first, times[k], 1e-9);
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((out / frames[k].second).string().c_str());
    reader->Update();
    vtkUnstructuredGrid* g = reader->GetOutput();
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->GetNumberOfPoints(), 3035);
    EXPECT_EQ(g->GetNumberOfCells(), 3035);
    for (const char* name : {"velocity", "density", "pressure", "phase", "material", "id"})
      EXPECT_NE(g->GetPointData()->GetArray(name), nullptr) << name;
    EXPECT_EQ(g->GetPointData()->GetArray("velocity")->GetNumberOfComponents(), 3);
    auto* t = vtkDoubleArray::SafeDownCast(g->GetFieldData()->GetArray("TimeValue"));
    ASSERT_NE(t, nullptr);
    EXPECT_NEAR(t->GetValue(0), times[k], 1e-9);
    // Fluid and solid both present, phase coded 0 and 1.
    double range[2];
    g->GetPointData()->GetArray("phase")->GetRange(range);
    EXPECT_EQ(range[0], 0.0);
    EXPECT_EQ(range[1], 1.0);
  }
  // thermo.csv: header and one row per 10 steps plus the initial one.
  std::ifstream thermo(out / "thermo.csv");
  std::string header;
  std::getline(thermo, header);
  EXPECT_EQ(header.rfind("step,time,dt,particles,kinetic_energy", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(thermo, line);) ++rows;
  EXPECT_EQ(rows, 5);
  // Resolved scene and a log with the timing table.
  EXPECT_TRUE(fs::exists(out / "scene.resolved.yaml"));
  const Scene again = load_scene((out / "scene.resolved.yaml").string());
  EXPECT_EQ(again.time.steps, 40);
  const std::string log = slurp(out / "log.txt");
  EXPECT_NE(log.find("M particle-steps/s"), std::string::npos);
  EXPECT_NE(log.find("fluid_forces"), std::string::npos);
  fs::remove_all(out);
}

TEST(Output, FilesIdenticalForOneAndTwoThreads) {
  const Scene sc = load_scene(test::config("taylor_green.yaml"),
                              {"time.steps=60", "output.every_steps=30"});
  const fs::path a = fresh_dir("t1"), b = fresh_dir("t2");
  RunOptions opt;
  opt.quiet = true;
  opt.outdir = a.string();
  opt.threads = 1;
  ASSERT_EQ(run_scene(sc, opt), kExitOk);
  opt.outdir = b.string();
  opt.threads = 2;
  ASSERT_EQ(run_scene(sc, opt), kExitOk);
  EXPECT_EQ(slurp(a / "thermo.csv"), slurp(b / "thermo.csv"));
  int frames = 0;
  for (const auto& f : fs::directory_iterator(a / "frames")) {
    EXPECT_EQ(slurp(f.path()), slurp(b / "frames" / f.path().filename())) << f.path();
    ++frames;
  }
  EXPECT_EQ(frames, 3);
  fs::remove_all(a);
  fs::remove_all(b);
}

// output.compression: the three encodings hold the same values (VTK's reader decodes each), the
// files differ, and LZ4 and none are larger than zlib.
TEST(Output, FrameCompressionsHoldTheSameValues) {
  std::map<std::string, fs::path> file;
  std::map<std::string, std::uintmax_t> bytes;
  for (const std::string c : {"zlib", "lz4", "none"}) {
    const Scene sc = load_scene(test::config("dam_break.yaml"), {"time.steps=20", "output.every_steps=20",
                                                                 "output.compression=" + c});
    const fs::path out = fresh_dir("compression_" + c);
    RunOptions opt;
    opt.outdir = out.string();
    opt.quiet = true;
    ASSERT_EQ(run_scene(sc, opt), kExitOk) << c;
    file[c] = out / "frames" / "particles_000001.vtu";
    bytes[c] = fs::file_size(file[c]);
  }
  auto read = [](const fs::path& f) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(f.string().c_str());
    reader->Update();
    vtkSmartPointer<vtkUnstructuredGrid> g = reader->GetOutput();
    return g;
  };
  const vtkSmartPointer<vtkUnstructuredGrid> ref = read(file["zlib"]);
  ASSERT_EQ(ref->GetNumberOfPoints(), 3035);
  for (const std::string c : {"lz4", "none"}) {
    const vtkSmartPointer<vtkUnstructuredGrid> g = read(file[c]);
    ASSERT_EQ(g->GetNumberOfPoints(), ref->GetNumberOfPoints()) << c;
    EXPECT_NE(slurp(file[c]), slurp(file["zlib"])) << c;
    EXPECT_GT(bytes[c], bytes["zlib"]) << c;
    for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) {
      double a[3], b[3];
      g->GetPoint(i, a);
      ref->GetPoint(i, b);
      ASSERT_EQ(a[0], b[0]) << c << " point " << i;
      ASSERT_EQ(a[1], b[1]) << c << " point " << i;
    }
    for (const char* name : {"velocity", "density", "pressure", "phase", "id"}) {
      vtkDataArray* x = g->GetPointData()->GetArray(name);
      vtkDataArray* y = ref->GetPointData()->GetArray(name);
      ASSERT_NE(x, nullptr) << c << " " << name;
      ASSERT_NE(y, nullptr) << name;
      ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues()) << c << " " << name;
      for (vtkIdType k = 0; k < x->GetNumberOfValues(); ++k)
        ASSERT_EQ(x->GetVariantValue(k).ToDouble(), y->GetVariantValue(k).ToDouble()) << c << " " << name << " " << k;
    }
  }
  for (const auto& [c, f] : file) fs::remove_all(f.parent_path().parent_path());
}

// Issue 4, acceptance 5: a far too large dt stops the run with exit code 3 and a message naming
// step, particle and quantity; no frame on disk holds a NaN; the last good state is a
// checkpoint that a run with a sane dt can continue from.
TEST(Output, BlowUpStopsWithCode3AndWritesNoNaN) {
  const Scene sc = load_scene(test::config("dam_break.yaml"),
                              {"time.dt=3.0", "time.steps=300", "output.every_steps=1"});
  const fs::path out = fresh_dir("blowup");
  RunOptions opt;
  opt.outdir = out.string();
  opt.quiet = true;
  ASSERT_EQ(run_scene(sc, opt), kExitNumerical);
  const std::string log = slurp(out / "log.txt");
  EXPECT_TRUE(std::regex_search(log, std::regex("error: numerical failure at step [0-9]+ \\(t = [^)]+\\): particle id [0-9]+ "
                                                "(position|velocity|acceleration|density|speed)")))
      << log;
  int frames = 0;
  for (const auto& f : fs::directory_iterator(out / "frames")) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(f.path().string().c_str());
    reader->Update();
    vtkUnstructuredGrid* g = reader->GetOutput();
    ASSERT_GT(g->GetNumberOfPoints(), 0) << f.path();
    for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) {
      double x[3];
      g->GetPoint(i, x);
      ASSERT_TRUE(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])) << f.path();
    }
    vtkPointData* pd = g->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
      vtkDataArray* arr = pd->GetArray(a);
      for (vtkIdType i = 0; i < arr->GetNumberOfTuples(); ++i)
        for (int c = 0; c < arr->GetNumberOfComponents(); ++c)
          ASSERT_TRUE(std::isfinite(arr->GetComponent(i, c))) << f.path() << " " << arr->GetName();
    }
    ++frames;
  }
  EXPECT_GE(frames, 3);  // frames before the failure, and last_good.vtu
  EXPECT_TRUE(fs::exists(out / "frames" / "last_good.vtu"));
  EXPECT_EQ(run_status(out.string()), "failed");
  // The last good state is a checkpoint: continue from it with a smaller dt (time goes on from
  // the checkpoint's, with the new step).
  const auto files = list_checkpoints(out.string());
  ASSERT_EQ(files.size(), 1u);
  const Checkpoint ck = read_checkpoint(files[0]);
  RunOptions again;
  again.quiet = true;
  EXPECT_EQ(restart_run(out.string(), {"time.dt=0.01", "time.steps=" + std::to_string(ck.run.step + 2)}, again),
            kExitOk);
  EXPECT_EQ(run_status(out.string()), "finished");
  const std::string thermo = slurp(out / "thermo.csv");
  const std::string last = thermo.substr(thermo.rfind('\n', thermo.size() - 2) + 1);
  EXPECT_NEAR(std::stod(last.substr(last.find(',') + 1)), ck.run.time + 0.02, 1e-12) << last;
  fs::remove_all(out);
}

}  // namespace
}  // namespace rheo

namespace rheo {
namespace {

TEST(Output, BondsAsVtkLines) {
  const Scene sc = load_scene(test::config("ice_cubes.yaml"),
                              {"time.steps=2", "output.every_steps=1", "output.bonds_as_lines=true"});
  const fs::path out = fresh_dir("bonds");
  RunOptions opt;
  opt.outdir = out.string();
  opt.quiet = true;
  ASSERT_EQ(run_scene(sc, opt), kExitOk);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((out / "frames" / "bonds_000000.vtu").string().c_str());
  reader->Update();
  // Three 10 x 10 cubes bonded to nearest and diagonal neighbours: 3 x (180 + 162) bonds.
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 1026);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 2052);
  EXPECT_NE(slurp(out / "bonds.pvd").find("frames/bonds_000002.vtu"), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace rheo
