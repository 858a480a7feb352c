#pragma once
// A scene file, read and validated. Every key is read through io/scene.cpp's reader, which
// records defaults into `resolved` (written next to the results) and reports every problem at
// once as `file:line:col: error: key.path: message`.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "io/vtk_output.hpp"
#include "physics/material.hpp"
#include "physics/registry.hpp"
#include "solver/kernels.hpp"
#include "solver/neighbors.hpp"
#include "solver/simulation.hpp"

namespace rheo {

struct ShapeSpec {
  enum class Type { box, disc, sphere } type = Type::box;
  Vec lo = Vec::Zero(), hi = Vec::Zero();  // box
  Vec center = Vec::Zero();                // disc, sphere
  double radius = 0.0;
  std::vector<ShapeSpec> exclude;          // regions cut out of this shape

  bool contains(const Vec& x, int dim) const;
  void bounds(int dim, Vec& lo_out, Vec& hi_out) const;
};

struct LatticeSpec {
  enum class Type { square, hex, cubic } type = Type::square;
  double spacing = 1.0;
  double offset = 0.5;  // first point at origin + offset * spacing along each axis
  std::optional<Vec> origin;
  double jitter = 0.0;  // uniform random displacement in [-jitter, jitter] per axis
  unsigned long seed = 1;
  double cell_volume(int dim) const;
};

struct VelocitySpec {
  enum class Kind { constant, taylor_green, expression } kind = Kind::constant;
  Vec value = Vec::Zero();
  double amplitude = 0.0;                 // taylor_green
  std::vector<std::string> expression;    // per component, in x, y, z
};

struct BodySpec {
  std::string name;
  int material = 0;
  Phase phase = Phase::fluid;
  Motion motion = Motion::free;
  ShapeSpec shape;
  LatticeSpec lattice;
  VelocitySpec velocity;
  double mass = -1.0;          // < 0: rest density x lattice cell volume
  bool hydrostatic = false;    // initial density from the hydrostatic pressure under gravity
  double pressure = 0.0;       // initial pressure above the background (density from the EOS), or
  std::string pressure_expression;  // a field in x, y, z
  double temperature = 0.0;    // initial temperature (thermal effects), or
  std::string temperature_expression;  // a field in x, y, z
  bool hold_temperature = false;  // a fixed-temperature boundary
  bool allow_overlap = false;     // may share space with other bodies (refused otherwise)
};

struct OutputSpec {
  std::int64_t every_steps = -1;  // frame interval in steps, or
  double every_time = -1.0;       // in time
  std::int64_t thermo_every = 10; // thermo.csv row interval in steps
  std::int64_t log_every = -1;    // progress line interval in steps (< 0: about 20 lines a run)
  std::vector<std::string> fields;
  bool bonds_as_lines = false;  // also frames/bonds_NNNNNN.vtu and bonds.pvd
  bool pieces_per_rank = false;  // vtu frames as one piece per rank and a .pvtu (output.vtu_pieces)
  std::vector<std::string> formats{"vtu"};  // vtu: particles.pvd; hdf5: particles.xmf + .h5 frames
  FrameCompression compression = FrameCompression::zlib;  // of vtu frames (output.compression)
  // Checkpoints (io/checkpoint.hpp), in OUTDIR/checkpoints.
  double checkpoint_every_time = -1.0;  // simulated time between checkpoints (< 0: none)
  double checkpoint_every_wall = 600.0; // wall-clock seconds between checkpoints (<= 0: none)
  int checkpoint_keep = 2;              // the newest K are kept
  bool checkpoint_at_end = true;        // a last checkpoint when the run ends (to extend it)
};

struct Scene {
  std::string path;
  int dim = 2;
  Domain domain;
  KernelBase kernel_base = KernelBase::quintic;
  int rk_order = -1;
  double support_radius = 0.0;
  int z_min = 0;
  std::vector<Material> materials;
  std::vector<BodySpec> bodies;
  std::vector<ListedEffect> effects;         // as listed, with their options (physics/registry.hpp)
  std::vector<bool> melt_temperature_given;  // per material
  TimeSettings time;
  OutputSpec output;
  NumericsSettings numerics;
  YAML::Node resolved;

  // The options of a listed effect, or nullptr when the scene does not list it.
  const OptionValues* effect(const std::string& name) const;
};

// Thrown when a scene has errors; what() holds every message, one per line.
struct SceneError : InputError {
  explicit SceneError(const std::vector<std::string>& messages);
  std::vector<std::string> messages;
};

// Reads, applies the overrides in order (`key.path=value`, the value parsed as YAML; `!key.path`
// removes the key), validates.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene load_scene_text(const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides = {});

// What the effects may know of a scene (physics/registry.hpp).
SceneFacts scene_facts(const Scene& scene);

}  // namespace rheo
