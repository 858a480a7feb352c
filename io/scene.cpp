// Scene reading and validation. The keys read here are documented in configs/README.md.
#include "io/scene.hpp"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "io/expression.hpp"
#include "io/generate.hpp"
#include "io/reader.hpp"
#include "io/vtk_output.hpp"
#include "physics/registry.hpp"

namespace rheo {

SceneError::SceneError(const std::vector<std::string>& m)
    : InputError([&] {
        std::string s;
        for (const auto& x : m) s += x + "\n";
        return s;
      }()),
      messages(m) {}

bool ShapeSpec::contains(const Vec& x, int dim) const {
  bool in = false;
  switch (type) {
    case Type::box: {
      in = true;
      for (int a = 0; a < dim; ++a) in = in && x[a] >= lo[a] && x[a] <= hi[a];
      break;
    }
    case Type::disc:
    case Type::sphere: {
      Vec d = x - center;
      if (dim == 2) d[2] = 0.0;
      in = d.squaredNorm() <= radius * radius;
      break;
    }
  }
  if (!in) return false;
  for (const auto& e : exclude)
    if (e.contains(x, dim)) return false;
  return true;
}

void ShapeSpec::bounds(int dim, Vec& lo_out, Vec& hi_out) const {
  lo_out = Vec::Zero();
  hi_out = Vec::Zero();
  if (type == Type::box) {
    lo_out = lo;
    hi_out = hi;
  } else {
    for (int a = 0; a < dim; ++a) {
      lo_out[a] = center[a] - radius;
      hi_out[a] = center[a] + radius;
    }
  }
}

double LatticeSpec::cell_volume(int dim) const {
  if (type == Type::hex) return std::sqrt(3.0) / 2.0 * spacing * spacing;
  return std::pow(spacing, dim);
}

namespace {

// Numbers in messages as the user would write them: -2, 0.5, 1e-05.
std::string num(double x) { return fmt::format("{:g}", x); }

// A --set key path as messages write it: list indices in brackets (bodies.0.shape -> bodies[0].shape).
std::string bracketed(const std::string& path) {
  std::string out;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    if (!part.empty() && part.find_first_not_of("0123456789") == std::string::npos) out += "[" + part + "]";
    else out += (out.empty() ? "" : ".") + part;
  }
  return out;
}

// "1.5 GB", "12 TB": sizes in messages.
std::string bytes_text(double b) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (b >= 1000.0 && u < 5) {
    b /= 1000.0;
    ++u;
  }
  return fmt::format("{:.3g} {}", b, units[u]);
}

// The memory a run may use, in words for messages: the machine's physical memory, or less where
// this process's address space or data segment is limited (ulimit -v, -d).
std::pair<double, std::string> usable_memory() {
  double bytes = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  std::string what = "this machine has";
  for (int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit lim {};
    if (::getrlimit(resource, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY && static_cast<double>(lim.rlim_cur) < bytes) {
      bytes = static_cast<double>(lim.rlim_cur);
      what = resource == RLIMIT_AS ? "this process's address space is limited to (ulimit -v)"
                                   : "this process's data is limited to (ulimit -d)";
    }
  }
  return {bytes, what};
}

// A particle's share of a run's memory: its fields and about 8 B per neighbour candidate (within
// 1.15 support radii). At 1e6 particles with three spacings per support radius this gives 900 B
// in 2D and 2000 B in 3D, at or above the measured 830-920 and 1550-1770 (docs/performance.md).
double bytes_per_particle(int dim, double support_over_spacing, double sites) {
  const double r = 1.15 * std::max(support_over_spacing, 1.0);
  const double candidates = dim == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
  return 600.0 + 8.0 * std::min(candidates, sites);
}

// ---- overrides: key.path=value, value parsed as YAML; !key.path removes the key -------------
std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  return parts;
}

// The item of list `list` that path part `part` names, or false with the error (`what` is the
// option and its path, as the messages show it).
bool list_item(const YAML::Node& list, const std::string& part, const std::string& what, std::size_t& idx,
               ErrorList& errors) {
  const YAML::Mark none = YAML::Mark::null_mark();
  try {
    idx = std::stoul(part);
  } catch (...) {
    errors.add(none, what, "'" + part + "' must be a list index");
    return false;
  }
  if (idx >= list.size()) {
    errors.add(none, what, "index " + part + " is past the end of the list");
    return false;
  }
  return true;
}

// Walks to the parent of the last part (through list items too) and removes that map key.
void apply_removal(YAML::Node root, const std::string& path, ErrorList& errors) {
  const std::vector<std::string> parts = split_path(path);
  const std::string what = "--unset " + path;
  YAML::Node cur = root;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const bool last = k + 1 == parts.size();
    if (cur.IsSequence() && !last) {
      std::size_t idx = 0;
      if (!list_item(cur, parts[k], what, idx, errors)) return;
      YAML::Node next = cur[idx];
      cur.reset(next);
      continue;
    }
    if (!cur.IsMap() || !cur[parts[k]].IsDefined()) {
      errors.add(YAML::Mark::null_mark(), what, "there is no key '" + parts[k] + "' to remove" +
                                                    (cur.IsSequence() ? " (list items cannot be removed)" : ""));
      return;
    }
    if (last) {
      cur.remove(parts[k]);
      return;
    }
    YAML::Node next = cur[parts[k]];
    cur.reset(next);
  }
}

void apply_override(YAML::Node root, const std::string& assignment, ErrorList& errors) {
  if (!assignment.empty() && assignment[0] == '!') {
    apply_removal(root, assignment.substr(1), errors);
    return;
  }
  const auto eq = assignment.find('=');
  const YAML::Mark none = YAML::Mark::null_mark();
  if (eq == std::string::npos || eq == 0) {
    errors.add(none, "--set " + assignment, "expected key.path=value");
    return;
  }
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& ex) {
    errors.add(none, "--set " + path, "value is not valid YAML: " + ex.msg);
    return;
  }
  const std::vector<std::string> parts = split_path(path);
  YAML::Node cur = root;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    const bool last = k + 1 == parts.size();
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      if (!list_item(cur, part, "--set " + path, idx, errors)) return;
      if (last) {
        cur[idx] = value;
        return;
      }
      YAML::Node next = cur[idx];
      cur.reset(next);
    } else {
      if (cur.IsScalar()) {
        errors.add(none, "--set " + path,
                   "'" + parts[k - 1] + "' holds the value '" + cur.Scalar() +
                       "', not a map of keys; set it as a whole (e.g. --set " +
                       path.substr(0, path.size() - part.size() - 1) + "={" + part + ": ...})");
        return;
      }
      if (last) {
        cur[part] = value;
        return;
      }
      if (!cur[part].IsDefined() || cur[part].IsNull()) cur[part] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[part];
      cur.reset(next);
    }
  }
}

// ---- pieces ----------------------------------------------------------------------------------
ShapeSpec read_shape(MapReader& r, int dim) {
  ShapeSpec s;
  const std::string type = r.choice("type", {"box", "disc", "sphere"}, "");
  if (type == "box") {
    s.type = ShapeSpec::Type::box;
    s.lo = r.vec("lo", true).value_or(Vec::Zero());
    s.hi = r.vec("hi", true).value_or(Vec::Zero());
    for (int a = 0; a < dim; ++a)
      r.require(s.hi[a] > s.lo[a], "hi", "expected hi > lo along every axis");
  } else if (type == "disc" || type == "sphere") {
    s.type = type == "disc" ? ShapeSpec::Type::disc : ShapeSpec::Type::sphere;
    r.require(!(type == "disc" && dim != 2), "type", "a disc needs dimension 2 (use sphere in 3D)");
    r.require(!(type == "sphere" && dim != 3), "type", "a sphere needs dimension 3 (use disc in 2D)");
    s.center = r.vec("center", true).value_or(Vec::Zero());
    const auto rad = r.number("radius");
    if (rad) {
      r.require(*rad > 0.0, "radius", "expected > 0, got " + num(*rad));
      s.radius = *rad;
    }
  }
  if (r.has("exclude")) {
    r.touch("exclude");
    const YAML::Node ex = r.raw("exclude");
    if (!ex.IsSequence()) {
      r.require(false, "exclude", "expected a list of shapes, got " + describe(ex));
    } else {
      YAML::Node out(YAML::NodeType::Sequence);
      for (std::size_t k = 0; k < ex.size(); ++k) {
        YAML::Node o(YAML::NodeType::Map);
        MapReader sub(r.errors(), ex[k], r.path("exclude") + "[" + num(k) + "]", o, dim);
        s.exclude.push_back(read_shape(sub, dim));
        sub.finish();
        out.push_back(o);
      }
      r.out()["exclude"] = out;
    }
  }
  return s;
}

LatticeSpec read_lattice(MapReader& r, int dim) {
  LatticeSpec l;
  const std::string type = r.choice("type", {"square", "hex", "cubic"}, dim == 2 ? "square" : "cubic");
  l.type = type == "hex" ? LatticeSpec::Type::hex
           : type == "cubic" ? LatticeSpec::Type::cubic
                             : LatticeSpec::Type::square;
  r.require(!(l.type == LatticeSpec::Type::hex && dim != 2), "type", "a hex lattice is 2D only");
  r.require(!(l.type == LatticeSpec::Type::square && dim != 2), "type",
            "a square lattice is 2D; use cubic in 3D");
  r.require(!(l.type == LatticeSpec::Type::cubic && dim != 3), "type",
            "a cubic lattice is 3D; use square or hex in 2D");
  if (r.has("number_density")) {
    const double n = r.number("number_density", 1.0);
    r.require(n > 0.0, "number_density", "expected > 0, got " + num(n));
    r.require(!r.has("spacing"), "spacing", "give spacing or number_density, not both");
    if (n > 0.0)
      l.spacing = l.type == LatticeSpec::Type::hex ? std::sqrt(2.0 / (std::sqrt(3.0) * n))
                                                   : std::pow(n, -1.0 / dim);
  } else {
    l.spacing = r.number("spacing").value_or(1.0);
    r.require(l.spacing > 0.0, "spacing", "expected > 0, got " + num(l.spacing));
  }
  l.offset = r.number("offset", 0.5);
  l.origin = r.vec("origin", false);
  l.jitter = r.number("jitter", 0.0);
  r.require(l.jitter >= 0.0 && (l.spacing <= 0.0 || l.jitter < 0.5 * l.spacing), "jitter",
            "expected 0 <= jitter < spacing/2, got " + num(l.jitter));
  l.seed = static_cast<unsigned long>(r.integer("seed", 1));
  return l;
}

VelocitySpec read_velocity(MapReader& body, int dim) {
  VelocitySpec v;
  if (!body.has("velocity")) {
    YAML::Node z(YAML::NodeType::Sequence);
    for (int a = 0; a < dim; ++a) z.push_back(0.0);
    z.SetStyle(YAML::EmitterStyle::Flow);
    body.out()["velocity"] = z;
    return v;
  }
  const YAML::Node raw = body.raw("velocity");
  if (raw.IsSequence()) {
    v.kind = VelocitySpec::Kind::constant;
    v.value = body.vec("velocity", true).value_or(Vec::Zero());
    return v;
  }
  body.touch("velocity");
  YAML::Node out(YAML::NodeType::Map);
  MapReader r(body.errors(), raw, body.path("velocity"), out, dim);
  if (r.has("preset")) {
    const std::string preset = r.choice("preset", {"taylor_green"}, "");
    if (preset == "taylor_green") {
      v.kind = VelocitySpec::Kind::taylor_green;
      v.amplitude = r.number("amplitude").value_or(0.0);
    }
  } else if (r.has("expression")) {
    v.kind = VelocitySpec::Kind::expression;
    v.expression = r.strings("expression", {});
    r.require(static_cast<int>(v.expression.size()) == dim, "expression",
              "expected " + num(dim) + " expressions, one per component");
    for (const auto& e : v.expression) {
      try {
        (void)Expression::parse(e);
      } catch (const std::exception& ex) {
        r.require(false, "expression", "cannot parse '" + excerpt(e) + "': " + ex.what());
      }
    }
  } else {
    r.require(false, "preset", "expected a list of numbers, or a map with 'preset' or 'expression'");
  }
  r.finish();
  body.out()["velocity"] = out;
  return v;
}

EquationOfState read_eos(MapReader& mat, double rho0, double c, bool thermal) {
  EquationOfState e;
  e.rho0 = rho0;
  e.c = c;
  const std::vector<std::string> types = {"linear", "cubic", "tait_water", "tait_general", "ideal_gas"};
  YAML::Node raw = mat.raw("eos");
  YAML::Node out(YAML::NodeType::Map);
  std::string type = "linear";
  if (raw.IsDefined() && raw.IsScalar()) {
    // Shorthand: eos: tait_water
    mat.touch("eos");
    YAML::Node wrapped(YAML::NodeType::Map);
    wrapped["type"] = raw;
    raw = wrapped;
  } else {
    mat.touch("eos");
  }
  MapReader r(mat.errors(), raw, mat.path("eos"), out, mat.dim());
  type = r.choice("type", types, "linear");
  e.background = r.number("background_pressure", 0.0);
  if (type == "linear") e.type = EosType::linear;
  if (type == "cubic") {
    e.type = EosType::cubic;
    e.A3 = r.number("A3").value_or(0.0);
    r.require(e.A3 >= 0.0, "A3", "expected >= 0 (a monotone law), got " + num(e.A3));
  }
  if (type == "tait_water") e.type = EosType::tait_water;
  if (type == "tait_general" || type == "ideal_gas") {
    e.type = type == "ideal_gas" ? EosType::ideal_gas : EosType::tait_general;
    e.gamma = r.number("gamma").value_or(7.0);
    r.require(e.gamma > (type == "ideal_gas" ? 1.0 : 0.0), "gamma",
              "expected > " + std::string(type == "ideal_gas" ? "1" : "0") + ", got " +
                  num(e.gamma));
    if (type == "tait_general") e.P_b = r.number("base_pressure", 0.0);
  }
  (void)thermal;  // ideal_gas needs thermal effects: checked once every section is read
  r.finish();
  mat.out()["eos"] = out;
  return e;
}

ViscosityLaw read_viscosity(MapReader& mat) {
  ViscosityLaw v;
  if (!mat.has("viscosity")) {
    mat.out()["viscosity"] = 0.0;
    return v;
  }
  YAML::Node raw = mat.raw("viscosity");
  if (raw.IsScalar()) {
    v.eta = mat.number("viscosity", 0.0);
    mat.require(v.eta >= 0.0, "viscosity", "expected >= 0, got " + num(v.eta));
    return v;
  }
  mat.touch("viscosity");
  YAML::Node out(YAML::NodeType::Map);
  MapReader r(mat.errors(), raw, mat.path("viscosity"), out, mat.dim());
  const std::string type = r.choice("type", {"constant", "power_law", "arrhenius", "table"}, "constant");
  if (type == "constant") {
    v.type = ViscosityType::constant;
    v.eta = r.number("eta").value_or(0.0);
    r.require(v.eta >= 0.0, "eta", "expected >= 0, got " + num(v.eta));
  } else if (type == "arrhenius") {
    v.type = ViscosityType::arrhenius;
    v.eta = r.number("eta").value_or(1.0);
    r.require(v.eta > 0.0, "eta", "expected > 0, got " + num(v.eta));
    v.T_ref = r.number("T_ref").value_or(1.0);
    v.activation = r.number("activation").value_or(0.0);
    r.require(v.activation >= 0.0, "activation", "expected >= 0 (E_a / R, in temperature units), got " + num(v.activation));
    v.T_zero = r.number("T_zero", 0.0);
    r.require(v.T_ref > v.T_zero, "T_ref",
              "expected above T_zero (" + num(v.T_zero) + ", the absolute zero on the scene's temperature scale)");
    v.eta_max = r.number("eta_max", 1000.0 * v.eta);
    r.require(v.eta_max >= v.eta, "eta_max", "expected >= eta (" + num(v.eta) + "), got " + num(v.eta_max));
  } else if (type == "table") {
    v.type = ViscosityType::table;
    v.table_T = r.numbers("T");
    v.table_eta = r.numbers("eta");
    const std::size_t n = v.table_T.size();
    if (n > 0 && v.table_eta.size() > 0) {
      r.require(n >= 2, "T", "expected at least two temperatures");
      r.require(v.table_eta.size() == n, "eta",
                "expected one viscosity per temperature (" + num(n) + "), got " + num(v.table_eta.size()));
      bool ascending = true, positive = true;
      for (std::size_t k = 1; k < n; ++k) ascending = ascending && v.table_T[k] > v.table_T[k - 1];
      for (double e : v.table_eta) positive = positive && e > 0.0;
      r.require(ascending, "T", "expected strictly ascending temperatures");
      r.require(positive, "eta", "expected every viscosity > 0 (interpolated in log(eta))");
    }
    if (n < 2 || v.table_eta.size() != n) v.table_T = {0.0, 1.0}, v.table_eta = {1.0, 1.0};  // after an error
  } else if (type == "power_law") {
    v.type = ViscosityType::power_law;
    v.eta0 = r.number("eta0").value_or(0.0);
    v.shear_rate0 = r.number("shear_rate0").value_or(1.0);
    v.K = r.number("K").value_or(0.0);
    v.n = r.number("n").value_or(1.0);
    r.require(v.eta0 >= 0.0, "eta0", "expected >= 0");
    r.require(v.shear_rate0 > 0.0, "shear_rate0", "expected > 0");
    r.require(v.K >= 0.0, "K", "expected >= 0");
    r.require(v.n > 0.0, "n", "expected > 0");
    const double tau0 = v.eta0 * v.shear_rate0 - v.K * std::pow(v.shear_rate0, v.n);
    r.require(tau0 >= 0.0, "K",
              "eta0*shear_rate0 - K*shear_rate0^n must be >= 0 (a non-negative yield stress)");
  }
  v.mushy_ratio = r.number("mushy_ratio", 1.0);
  r.require(v.mushy_ratio >= 1.0, "mushy_ratio",
            "expected >= 1 (the viscosity of a fluid particle with no liquid left, over the liquid's), got " +
                num(v.mushy_ratio));
  r.finish();
  mat.out()["viscosity"] = out;
  return v;
}

// The index of material `name`, or -1 with an error at `key` that offers the nearest name.
int material_index(MapReader& r, const std::string& key, const std::string& name, const std::vector<Material>& materials) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < materials.size(); ++k) {
    if (materials[k].name == name) return static_cast<int>(k);
    names.push_back(materials[k].name);
  }
  std::string msg = "unknown material '" + name + "'";
  const auto near = did_you_mean(name, names);
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  r.require(false, key, msg);
  return -1;
}

// Where each option given in the scene is, by key path (effects.continuity.form), for the
// messages of the rules.
using Marks = std::map<std::string, YAML::Mark>;

double number_default(const OptionSpec& o, const SceneFacts& facts) {
  const std::string text = o.default_of ? o.default_of(facts) : o.default_value;
  return text.empty() ? 0.0 : std::stod(text);
}

bool in_range(const OptionSpec& o, double x, int dim) {
  const double hi = o.hi_is_dimension ? dim : o.hi;
  if (o.has_lo && (o.lo_open ? !(x > o.lo) : !(x >= o.lo))) return false;
  if (o.has_hi && (o.hi_open ? !(x < hi) : !(x <= hi))) return false;
  return true;
}

void read_options(MapReader& r, const std::vector<OptionSpec>& specs, const SceneFacts& facts, OptionValues& values,
                  Marks& marks);

// One option, by its declared type: default filled in, range checked.
void read_option(MapReader& r, const OptionSpec& o, const SceneFacts& facts, OptionValue& v, Marks& marks) {
  const std::string& key = o.key;
  if (r.has(key)) marks[r.path(key)] = r.mark(key);
  auto check_range = [&](double x) {
    if (r.has(key) && !in_range(o, x, facts.dim)) r.require(false, key, "expected " + o.range_text() + ", got " + num(x));
  };
  switch (o.type) {
    case OptionType::number:
      v.number = o.required ? r.number(key).value_or(0.0) : r.number(key, number_default(o, facts));
      check_range(v.number);
      break;
    case OptionType::integer:
      v.integer = r.integer(key, static_cast<long long>(number_default(o, facts)));
      check_range(static_cast<double>(v.integer));
      break;
    case OptionType::boolean:
      v.flag = r.boolean(key, o.default_value == "true");
      break;
    case OptionType::choice:
      v.word = r.choice(key, o.choices, o.default_of ? o.default_of(facts) : o.default_value);
      break;
    case OptionType::vector:
      v.vec = r.vec(key, o.required).value_or(Vec::Zero());
      break;
    case OptionType::materials: {
      if (o.required && !r.has(key)) r.require(false, key, "missing required key (a list of material names)");
      for (const auto& name : r.strings(key, {})) {
        const int m = material_index(r, key, name, facts.materials);
        if (m >= 0) v.materials.push_back(m);
      }
      if (o.list_size > 0 && r.has(key) && r.raw(key).IsSequence() && r.raw(key).size() != o.list_size)
        r.require(false, key, "expected " + num(static_cast<double>(o.list_size)) + " material names");
      break;
    }
    case OptionType::auto_or_number: {
      // `auto` is kept as the word in the resolved scene, so it reads back as it was.
      const YAML::Node given = r.raw(key);
      double x = 0.0;
      if (!r.has(key) || (given.IsScalar() && given.Scalar() == "auto")) {
        r.touch(key);
        v.automatic = true;
        r.out()[key] = "auto";
      } else if (given.IsScalar() && YAML::convert<double>::decode(given, x)) {
        v.number = r.maybe_number(key).value_or(0.0);
        check_range(v.number);
      } else {
        r.touch(key);
        r.require(false, key, "expected auto (" + o.auto_means + ") or a number " +
                                  o.range_text() + ", got " + describe(given));
      }
      break;
    }
    case OptionType::table: {
      r.touch(key);
      const YAML::Node rows = r.raw(key);
      YAML::Node out(YAML::NodeType::Sequence);
      if (!rows.IsSequence()) {
        std::string keys;
        for (const OptionSpec& c : o.row) keys += (keys.empty() ? "" : ", ") + c.key;
        r.require(false, key, "expected a list of {" + keys + "}");
      } else {
        for (std::size_t q = 0; q < rows.size(); ++q) {
          YAML::Node ro(YAML::NodeType::Map);
          MapReader row(r.errors(), rows[q], r.path(key) + "[" + num(static_cast<double>(q)) + "]", ro, r.dim());
          v.rows.emplace_back();
          read_options(row, o.row, facts, v.rows.back(), marks);
          row.finish();
          out.push_back(ro);
        }
      }
      r.out()[key] = out;
      break;
    }
  }
}

void read_options(MapReader& r, const std::vector<OptionSpec>& specs, const SceneFacts& facts, OptionValues& values,
                  Marks& marks) {
  for (const OptionSpec& o : specs) read_option(r, o, facts, values.values[o.key], marks);
}

// The effects section: a map name -> options, or a list of names and one-key maps. Each entry
// is read by the options its declaration lists (physics/registry.hpp). `where`: each effect's
// key; `marks`: each option given.
void read_effects(MapReader& top, Scene& sc, SceneFacts& facts, std::map<std::string, YAML::Mark>& where, Marks& marks) {
  if (!top.has("effects")) {
    top.out()["effects"] = YAML::Node(YAML::NodeType::Map);
    return;
  }
  top.touch("effects");
  const YAML::Node raw = top.raw("effects");
  std::vector<std::pair<YAML::Node, YAML::Node>> entries;
  if (raw.IsMap()) {
    MapReader dup(top.errors(), raw, "effects", YAML::Node(YAML::NodeType::Map));  // duplicates
    for (const auto& kv : raw) entries.emplace_back(kv.first, kv.second);
  } else if (raw.IsSequence()) {
    for (const auto& item : raw) {
      if (item.IsScalar()) {
        entries.emplace_back(item, YAML::Node());
      } else if (item.IsMap() && item.size() == 1) {
        for (const auto& kv : item) entries.emplace_back(kv.first, kv.second);
      } else {
        top.errors().add(item.Mark(), "effects", "expected an effect name or 'name: {options}'");
      }
    }
  } else if (!raw.IsNull()) {
    top.errors().add(raw.Mark(), "effects", "expected a map or list of effects, got " + describe(raw));
  }
  // Every name first: a default may depend on which other effects are listed.
  for (const auto& [key, opts] : entries)
    if (find_effect(key.Scalar()) && !where.count(key.Scalar())) {
      where[key.Scalar()] = key.Mark();
      facts.effects.push_back({key.Scalar(), {}});
    }
  where.clear();
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& [key, opts] : entries) {
    const std::string name = key.Scalar();
    const std::string path = "effects." + name;
    if (where.count(name)) {
      top.errors().add(key.Mark(), path, "effect listed twice");
      continue;
    }
    const EffectSpec* spec = find_effect(name);
    if (!spec) {
      const auto& missing = effects_not_built();
      std::string msg = "unknown effect";
      if (std::find(missing.begin(), missing.end(), name) != missing.end()) {
        msg = "this rheo was built without heat and solids (RHEO_WITH_THERMAL_SOLIDS=OFF)";
      } else if (const auto near = did_you_mean(name, effect_names()); !near.empty()) {
        msg += " (did you mean '" + near + "'?)";
      }
      top.errors().add(key.Mark(), path, msg);
      continue;
    }
    where[name] = key.Mark();
    YAML::Node o(YAML::NodeType::Map);
    MapReader r(top.errors(), opts, path, o, sc.dim);
    ListedEffect listed{name, {}};
    read_options(r, spec->options, facts, listed.options, marks);
    r.finish();
    out[name] = o;
    for (ListedEffect& e : facts.effects)
      if (e.name == name) e.options = listed.options;
    sc.effects.push_back(std::move(listed));
  }
  top.out()["effects"] = out;
}

// Refuses a body whose lattice puts no point inside its shape, and two bodies that fill the same
// space (lattice points of one inside the other's shape) unless one of them has allow_overlap;
// then only particles at the very same point. Only bodies whose shape and lattice were read
// without errors are checked.
// An initial field given as an expression (a velocity component or the temperature), where the
// scene gives it: each must be finite at every particle.
struct FieldExpression {
  std::string text, path;
  YAML::Mark mark;
  bool pressure = false;  // an initial pressure: its density under the body's material must be > 0
};

// The density a body's initial pressure P (above the background) gives, and whether the
// material can hold it (finite and positive: a linear law goes negative below -rho0 c^2).
double density_of_pressure(const Material& m, double P, std::string& why) {
  const double rho = m.eos.density(m.eos.background + P);
  if (!(std::isfinite(rho) && rho > 0.0))
    why = fmt::format("pressure {} gives density {} under the material's equation of state: expected a pressure "
                      "that leaves the density positive",
                      P, rho);
  return rho;
}

void check_body_points(const Scene& sc, const std::vector<bool>& ok, const std::vector<YAML::Mark>& shape_at,
                       const std::vector<std::vector<FieldExpression>>& fields, ErrorList& errors) {
  const std::size_t n = sc.bodies.size();
  std::vector<std::vector<Vec>> pts(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!ok[k]) continue;
    // Empty when the shape holds no lattice point at all (points dropped on the upper face of a
    // periodic axis do not count: a body can be emptied that way on purpose).
    std::size_t in_shape = 0;
    pts[k] = body_points(sc.bodies[k], sc.domain, &in_shape);
    if (in_shape == 0)
      errors.add(shape_at[k], "bodies[" + num(k) + "].shape",
                 "no lattice point falls inside the shape (lattice spacing " +
                     num(sc.bodies[k].lattice.spacing) + "): the body would have no particles");
    for (const FieldExpression& f : fields[k]) {
      const Expression e = Expression::parse(f.text);
      for (const Vec& x : pts[k]) {
        const double v = e(x[0], x[1], x[2]);
        std::string why;
        if (std::isfinite(v) && f.pressure)
          (void)density_of_pressure(sc.materials[static_cast<std::size_t>(sc.bodies[k].material)], v, why);
        if (!why.empty()) {
          errors.add(f.mark, f.path,
                     fmt::format("'{}' at the particle at ({}): {}", f.text, fmt::join(x.data(), x.data() + sc.dim, ", "), why));
          break;
        }
        if (std::isfinite(v)) continue;
        errors.add(f.mark, f.path,
                   fmt::format("'{}' is {} at the particle at ({}): expected a finite value at every particle",
                               f.text, std::isnan(v) ? "NaN" : v > 0 ? "inf" : "-inf", fmt::join(x.data(), x.data() + sc.dim, ", ")));
        break;
      }
    }
  }
  // Positions on a grid much finer than any spacing, to find particles on top of each other.
  auto cell = [](const Vec& x, double tol) {
    return std::array<long long, 3>{std::llround(x[0] / tol), std::llround(x[1] / tol),
                                    std::llround(x[2] / tol)};
  };
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < j; ++i) {
      const BodySpec &bi = sc.bodies[i], &bj = sc.bodies[j];
      if (!ok[i] || !ok[j]) continue;
      if (bi.allow_overlap || bj.allow_overlap) {
        // Allowed to overlap, but two particles at one point (before jitter) give r = 0 in every
        // pair term: refused.
        if (bi.lattice.jitter > 0.0 || bj.lattice.jitter > 0.0) continue;
        const double tol = 1e-6 * std::min(bi.lattice.spacing, bj.lattice.spacing);
        std::set<std::array<long long, 3>> at;
        for (const auto& x : pts[i]) at.insert(cell(x, tol));
        std::size_t same = 0;
        for (const auto& x : pts[j]) same += at.count(cell(x, tol));
        if (same > 0)
          errors.add(shape_at[j], "bodies[" + num(j) + "].shape",
                     std::to_string(same) + " particles would sit exactly on particles of bodies[" +
                         num(i) + "] ('" + bi.name + "'), even with allow_overlap: shift one " +
                         "lattice (offset, origin) or give it jitter");
        continue;
      }
      std::size_t inside = 0;
      for (const auto& x : pts[j]) inside += bi.shape.contains(x, sc.dim) ? 1 : 0;
      for (const auto& x : pts[i]) inside += bj.shape.contains(x, sc.dim) ? 1 : 0;
      if (inside > 0)
        errors.add(shape_at[j], "bodies[" + num(j) + "].shape",
                   "overlaps bodies[" + num(i) + "] ('" + bi.name + "'): " + std::to_string(inside) +
                       " particles would lie inside both shapes (set allow_overlap: true on one of "
                       "them if this is meant)");
    }
}

// Reads a scene section by section, each a method, then checks the rules between sections.
// Every problem goes to `errors`, and read() throws them all at once (SceneError).
class SceneReader {
 public:
  SceneReader(const YAML::Node& root, const std::string& file)
      : errors(file), resolved(YAML::NodeType::Map), top(errors, root, "", resolved, 1), unread(file) {
    sc.path = file;
  }

  Scene read() {
    read_dimension();
    read_domain();
    read_kernel();
    read_materials();  // before effects, so that effects can name them
    read_effect_section();
    read_bodies();
    read_time();
    read_output();
    read_numerics();
    top.finish();
    check_rules();
    if (!errors.empty()) throw SceneError(errors.messages());
    sc.resolved = resolved;
    return std::move(sc);
  }

 private:
  void read_dimension() {
    sc.dim = static_cast<int>(top.maybe_integer("dimension").value_or(0));
    if (!top.has("dimension")) top.require(false, "dimension", "missing required key (2 or 3)");
    else top.require(sc.dim == 2 || sc.dim == 3, "dimension", "expected 2 or 3");
    if (sc.dim != 2 && sc.dim != 3) sc.dim = 2;
    dim = sc.dim;
    top.text("title", "");
  }

  void read_domain() {
    YAML::Node o(YAML::NodeType::Map);
    if (!top.has("domain")) top.require(false, "domain", "missing required key (a map with lo, hi, boundary)");
    top.touch("domain");
    const std::size_t errors_before = errors.messages().size();
    MapReader r(top.has("domain") ? errors : unread, top.raw("domain"), "domain", o, dim);
    sc.domain.dim = dim;
    sc.domain.lo = r.vec("lo", true).value_or(Vec::Zero());
    sc.domain.hi = r.vec("hi", true).value_or(Vec::Ones());
    for (int a = 0; a < dim; ++a)
      r.require(sc.domain.hi[a] > sc.domain.lo[a], "hi", "expected hi > lo along every axis");
    domain_ok = top.has("domain") && errors.messages().size() == errors_before;
    std::vector<std::string> def(static_cast<std::size_t>(dim), "open");
    auto kinds = r.strings("boundary", def);
    if (static_cast<int>(kinds.size()) != dim) {
      r.require(false, "boundary", "expected " + num(dim) + " entries (periodic, wall or open)");
    } else {
      for (int a = 0; a < dim; ++a) {
        const std::string& k = kinds[static_cast<std::size_t>(a)];
        if (k == "periodic") sc.domain.boundary[a] = Boundary::periodic;
        else if (k == "wall") sc.domain.boundary[a] = Boundary::wall;
        else if (k == "open") sc.domain.boundary[a] = Boundary::open;
        else {
          std::string msg = "expected periodic, wall or open, got '" + k + "'";
          const auto near = did_you_mean(k, {"periodic", "wall", "open"});
          if (!near.empty()) msg += " (did you mean '" + near + "'?)";
          const YAML::Node given = r.raw("boundary");
          r.errors().add(given[static_cast<std::size_t>(a)].Mark(),
                         r.path("boundary") + "[" + num(a) + "]", msg);
        }
      }
    }
    r.finish();
    resolved["domain"] = o;
  }

  void read_kernel() {
    YAML::Node o(YAML::NodeType::Map);
    if (!top.has("kernel")) top.require(false, "kernel", "missing required key (a map with type, support_radius)");
    top.touch("kernel");
    MapReader r(top.has("kernel") ? errors : unread, top.raw("kernel"), "kernel", o, dim);
    const std::string type = r.choice("type", {"quintic", "wendland_c4", "rk0", "rk1", "rk2"}, "quintic");
    sc.kernel_base = type == "wendland_c4" ? KernelBase::wendland_c4 : KernelBase::quintic;
    sc.rk_order = type == "rk0" ? 0 : type == "rk1" ? 1 : type == "rk2" ? 2 : -1;
    // 0 marks "unknown" (missing or not a number: already reported) so dependent checks stay quiet.
    const auto hr = r.number("support_radius");
    sc.support_radius = hr.value_or(0.0);
    if (hr) r.require(*hr > 0.0, "support_radius", "expected > 0, got " + num(*hr));
    sc.z_min = static_cast<int>(r.integer("z_min", 0));
    r.require(sc.z_min >= 0, "z_min", "expected >= 0");
    r.finish();
    resolved["kernel"] = o;
    for (int a = 0; a < dim; ++a)
      if (sc.domain.periodic(a) && sc.support_radius > 0.0 &&
          sc.domain.hi[a] - sc.domain.lo[a] < 2.0 * sc.support_radius)
        errors.add(top.mark("domain"), "domain",
                   "a periodic axis must be at least twice the support radius long");
  }

  void read_materials() {
    YAML::Node o(YAML::NodeType::Map);
    top.touch("materials");
    const YAML::Node raw = top.raw("materials");
    if (!top.has("materials")) {
      top.require(false, "materials", "missing required key (a map of materials by name)");
    } else if (!raw.IsMap()) {
      top.require(false, "materials", "expected a map of materials by name, got " + describe(raw));
    } else {
      MapReader dup(errors, raw, "materials", YAML::Node(YAML::NodeType::Map));
      for (const auto& kv : raw) {
        Material m;
        m.name = kv.first.Scalar();
        YAML::Node mo(YAML::NodeType::Map);
        MapReader r(errors, kv.second, "materials." + m.name, mo, dim);
        if (!material_at.count(m.name)) material_at[m.name] = kv.first.Mark();
        {
          const YAML::Node eos = r.raw("eos");
          eos_type_at[m.name] = eos.IsMap() && eos["type"] ? eos["type"].Mark() : r.mark("eos");
        }
        m.rho0 = r.number("density").value_or(1.0);
        r.require(m.rho0 > 0.0, "density", "expected > 0, got " + num(m.rho0));
        m.c = r.number("sound_speed", 1.0);
        r.require(m.c > 0.0, "sound_speed", "expected > 0, got " + num(m.c));
        m.eos = read_eos(r, m.rho0, m.c, false);
        viscosity_at[m.name] = r.mark("viscosity");
        m.viscosity = read_viscosity(r);
        m.thermal.specific_heat = r.number("specific_heat", 1.0);
        r.require(m.thermal.specific_heat > 0.0, "specific_heat", "expected > 0, got " + num(m.thermal.specific_heat));
        m.thermal.conductivity = r.number("conductivity", 0.0);
        r.require(m.thermal.conductivity >= 0.0, "conductivity", "expected >= 0, got " + num(m.thermal.conductivity));
        if (r.has("melt_temperature")) melting_materials.insert(m.name);
        m.thermal.melt_temperature = r.number("melt_temperature", 0.0);
        m.thermal.latent_heat = r.number("latent_heat", 0.0);
        r.require(m.thermal.latent_heat >= 0.0, "latent_heat", "expected >= 0, got " + num(m.thermal.latent_heat));
        if (r.has("expansion")) {
          r.touch("expansion");
          YAML::Node xo(YAML::NodeType::Map);
          MapReader x(errors, r.raw("expansion"), r.path("expansion"), xo, dim);
          m.expansion.given = true;
          m.expansion.beta = x.number("beta", 0.0);
          m.expansion.beta2 = x.number("beta2", 0.0);
          m.expansion.T_ref = x.number("T_ref").value_or(0.0);
          x.require(m.expansion.beta != 0.0 || m.expansion.beta2 != 0.0, "beta",
                    "beta and beta2 are both 0: give the expansion coefficient");
          x.finish();
          mo["expansion"] = xo;
        }
        if (r.has("bond")) {
          r.touch("bond");
          YAML::Node bo(YAML::NodeType::Map);
          MapReader b(errors, r.raw("bond"), r.path("bond"), bo, dim);
          m.bond.stiffness = b.number("stiffness").value_or(0.0);
          b.require(m.bond.stiffness > 0.0, "stiffness", "expected > 0");
          m.bond.critical_strain = b.number("critical_strain", 1.0);
          b.require(m.bond.critical_strain > 0.0, "critical_strain", "expected > 0");
          m.bond.damping = b.number("damping", 0.0);
          b.require(m.bond.damping >= 0.0, "damping", "expected >= 0");
          m.bond.radius = b.number("radius").value_or(0.0);
          b.require(m.bond.radius > 0.0, "radius", "expected > 0");
          b.require(sc.support_radius <= 0.0 || m.bond.radius <= sc.support_radius, "radius",
                    "expected <= kernel.support_radius (bonds are made between neighbours)");
          m.bond.smooth = b.boolean("smooth", true);
          m.bond.normalised = b.boolean("normalised", false);
          b.finish();
          mo["bond"] = bo;
        }
        r.finish();
        o[m.name] = mo;
        sc.materials.push_back(m);
      }
    }
    resolved["materials"] = o;
  }

  void read_effect_section() {
    for (const Material& m : sc.materials) sc.melt_temperature_given.push_back(melting_materials.count(m.name) > 0);
    facts = scene_facts(sc);
    read_effects(top, sc, facts, effect_at, option_at);
    thermal = facts.needs(Field::thermal);
  }

  // What the bodies' readers gather for the checks made once every body is read.
  struct BodyTally {
    std::vector<bool> body_geometry_ok;
    std::vector<YAML::Mark> body_shape_at;
    std::vector<std::vector<FieldExpression>> body_fields;
    // The particles' memory must fit in the machine's (checked before any lattice point is made).
    double memory = 0.0;
    std::string memory_is;
    double lattice_sites_total = 0.0, lattice_bytes_total = 0.0, largest_sites = -1.0;
    YAML::Mark largest_lattice_at;
    std::string largest_lattice_path = "bodies";
    YAML::Node out{YAML::NodeType::Sequence};
  };

  void read_bodies() {
    BodyTally t;
    std::tie(t.memory, t.memory_is) = usable_memory();
    t.largest_lattice_at = top.mark("bodies");
    top.touch("bodies");
    const YAML::Node raw = top.raw("bodies");
    if (!top.has("bodies")) {
      top.require(false, "bodies", "missing required key (a list of bodies)");
    } else if (!raw.IsSequence()) {
      top.require(false, "bodies", "expected a list of bodies, got " + describe(raw));
    } else {
      for (std::size_t k = 0; k < raw.size(); ++k) read_body(k, raw[k], t);
    }
    resolved["bodies"] = t.out;
    if (!(t.lattice_bytes_total <= t.memory))
      errors.add(t.largest_lattice_at, t.largest_lattice_path,
                 fmt::format("the bodies' lattices would make up to {:.3g} particles, needing about {} of "
                             "memory; {} {}: use a coarser lattice or a smaller body",
                             t.lattice_sites_total, bytes_text(t.lattice_bytes_total), t.memory_is, bytes_text(t.memory)));
    check_body_points(sc, t.body_geometry_ok, t.body_shape_at, t.body_fields, errors);
  }

  void read_body(std::size_t k, const YAML::Node& node, BodyTally& tally) {
    BodySpec b;
    YAML::Node bo(YAML::NodeType::Map);
    const std::string path = "bodies[" + num(k) + "]";
    MapReader r(errors, node, path, bo, dim);
    b.name = r.text("name", "body" + num(k));
    if (const auto mat = r.text("material")) b.material = std::max(material_index(r, "material", *mat, sc.materials), 0);
    b.phase = r.choice("phase", {"fluid", "solid"}, "fluid") == "solid" ? Phase::solid : Phase::fluid;
    const std::string motion = r.choice("motion", {"free", "fixed", "prescribed", "anchored"}, "free");
    b.motion = motion == "fixed"        ? Motion::fixed
               : motion == "prescribed" ? Motion::prescribed
               : motion == "anchored"   ? Motion::anchored
                                        : Motion::free;
    read_body_geometry(r, path, b, bo, tally);
    b.allow_overlap = r.boolean("allow_overlap", false);
    tally.body_fields.emplace_back();
    read_body_initial_state(r, path, b, tally.body_fields.back());
    r.require(!(b.hydrostatic && !facts.has("gravity") && !facts.has("body_force")), "hydrostatic",
              "needs effect 'gravity' (or 'body_force') for the pressure profile");
    r.require(!(b.motion == Motion::fixed && b.velocity.kind == VelocitySpec::Kind::constant &&
                !b.velocity.value.isZero()),
              "velocity", "a fixed body cannot have a velocity; use motion: prescribed");
    if (b.motion == Motion::anchored) {
      r.require(b.velocity.kind == VelocitySpec::Kind::constant && b.velocity.value.isZero(), "velocity",
                "an anchored body is held where it is until it melts: it cannot have a velocity");
      r.require(b.phase == Phase::solid, "motion", "anchored holds a solid until it melts: give phase: solid");
      r.require(facts.has("phase_change"), "motion",
                "anchored bodies are freed when they melt, which needs effect 'phase_change' (without it use "
                "motion: fixed)");
    }
    if (domain_ok && tally.body_geometry_ok.back()) check_body_in_domain(r, b);
    r.finish();
    tally.out.push_back(bo);
    sc.bodies.push_back(b);
  }

  // Shape and lattice, and the tally of lattice sites against the machine's memory.
  void read_body_geometry(MapReader& r, const std::string& path, BodySpec& b, YAML::Node& bo, BodyTally& tally) {
    const std::size_t errors_before = errors.messages().size();
    {
      YAML::Node so(YAML::NodeType::Map);
      if (!r.has("shape")) r.require(false, "shape", "missing required key (box, disc or sphere)");
      r.touch("shape");
      MapReader s(r.has("shape") ? errors : unread, r.raw("shape"), r.path("shape"), so, dim);
      b.shape = read_shape(s, dim);
      s.finish();
      bo["shape"] = so;
    }
    std::string l_key = "spacing";
    YAML::Mark l_mark = r.mark("lattice");
    {
      YAML::Node lo(YAML::NodeType::Map);
      if (!r.has("lattice")) r.require(false, "lattice", "missing required key (type and spacing)");
      r.touch("lattice");
      MapReader l(r.has("lattice") ? errors : unread, r.raw("lattice"), r.path("lattice"), lo, dim);
      b.lattice = read_lattice(l, dim);
      if (sc.support_radius > 0.0 && b.lattice.spacing >= sc.support_radius) {
        if (l.has("number_density"))
          l.require(false, "number_density",
                    "gives spacing " + num(b.lattice.spacing) +
                        ", expected < kernel.support_radius (" + num(sc.support_radius) + ")");
        else
          l.require(false, "spacing",
                    "expected < kernel.support_radius (" + num(sc.support_radius) + "), got " +
                        num(b.lattice.spacing));
      }
      l.finish();
      bo["lattice"] = lo;
      l_key = l.has("number_density") ? "number_density" : "spacing";
      l_mark = l.mark(l_key);
    }
    // Shape and lattice without errors: lattice points can be made (checked later), once
    // their count is known to fit in memory.
    tally.body_geometry_ok.push_back(errors.messages().size() == errors_before);
    if (tally.body_geometry_ok.back()) {
      const double sites = lattice_sites(b, dim);
      tally.lattice_sites_total += sites;
      tally.lattice_bytes_total += sites * bytes_per_particle(dim, sc.support_radius / b.lattice.spacing, sites);
      if (sites > tally.largest_sites) {
        tally.largest_sites = sites;
        tally.largest_lattice_at = l_mark;
        tally.largest_lattice_path = path + ".lattice." + l_key;
      }
      if (!(tally.lattice_bytes_total <= tally.memory)) tally.body_geometry_ok.back() = false;
    }
    tally.body_shape_at.push_back(r.mark("shape"));
  }

  // A per-particle initial value: a number, or a map {expression: "..."} in x, y, z (parsed
  // here, and queued in `fields` to be checked finite at every particle).
  void read_scalar_field(MapReader& r, const char* key, double& value, std::string& expression,
                         std::vector<FieldExpression>& fields) {
    if (!r.raw(key).IsMap()) {
      value = r.number(key, value);
      return;
    }
    r.touch(key);
    YAML::Node out(YAML::NodeType::Map);
    MapReader t(errors, r.raw(key), r.path(key), out, dim);
    const auto expr = t.text("expression");
    if (expr) {
      try {
        (void)Expression::parse(*expr);
        expression = *expr;
        fields.push_back({*expr, t.path("expression"), t.mark("expression")});
      } catch (const std::exception& ex) {
        t.require(false, "expression", "cannot parse '" + excerpt(*expr) + "': " + ex.what());
      }
    }
    t.finish();
    r.out()[key] = out;
  }

  // Velocity, mass, hydrostatic profile or pressure and (with thermal effects) temperature; each field
  // given as an expression goes to `fields`, to be checked finite at every particle.
  void read_body_initial_state(MapReader& r, const std::string& path, BodySpec& b,
                               std::vector<FieldExpression>& fields) {
    b.velocity = read_velocity(r, dim);
    if (b.velocity.kind == VelocitySpec::Kind::expression) {
      const YAML::Node given = r.raw("velocity")["expression"];
      for (std::size_t a = 0; a < b.velocity.expression.size() && a < given.size(); ++a) {
        const std::string& text = b.velocity.expression[a];
        bool parses = true;
        try {
          (void)Expression::parse(text);
        } catch (const std::exception&) {
          parses = false;  // already reported
        }
        if (parses) fields.push_back({text, path + ".velocity.expression[" + num(a) + "]", given[a].Mark()});
      }
    }
    if (r.has("mass")) {
      b.mass = r.number("mass", -1.0);
      r.require(b.mass > 0.0, "mass", "expected > 0, got " + num(b.mass));
    }
    b.hydrostatic = r.boolean("hydrostatic", false);
    // Only where given: the resolved scene of a hydrostatic body must not gain a `pressure: 0`
    // that would then conflict with it.
    if (r.has("pressure")) {
      read_scalar_field(r, "pressure", b.pressure, b.pressure_expression, fields);
      if (b.pressure_expression.empty()) {
        std::string why;
        if (b.pressure != 0.0 && !sc.materials.empty())
          (void)density_of_pressure(sc.materials[static_cast<std::size_t>(b.material)], b.pressure, why);
        r.require(why.empty(), "pressure", why);
      } else {
        fields.back().pressure = true;
      }
      r.require(!b.hydrostatic, "pressure", "a body takes either 'pressure' or 'hydrostatic: true', not both");
    }
    if (!thermal) return;
    read_scalar_field(r, "temperature", b.temperature, b.temperature_expression, fields);
    b.hold_temperature = r.boolean("hold_temperature", false);
  }

  // Inside the domain along the axes that are not periodic.
  void check_body_in_domain(MapReader& r, const BodySpec& b) {
    Vec lo, hi;
    b.shape.bounds(dim, lo, hi);
    for (int a = 0; a < dim; ++a) {
      if (sc.domain.periodic(a)) continue;
      if (lo[a] < sc.domain.lo[a] - 1e-12 || hi[a] > sc.domain.hi[a] + 1e-12) {
        r.require(false, "shape", "body reaches outside the domain along " + std::string(1, "xyz"[a]) + ": it spans " +
                                      num(lo[a]) + " .. " + num(hi[a]) + ", the domain " + num(sc.domain.lo[a]) +
                                      " .. " + num(sc.domain.hi[a]));
        return;
      }
    }
  }

  void read_time() {
    YAML::Node o(YAML::NodeType::Map);
    if (!top.has("time")) top.require(false, "time", "missing required key (dt and steps or end_time)");
    top.touch("time");
    MapReader r(top.has("time") ? errors : unread, top.raw("time"), "time", o, dim);
    sc.time.dt = r.number("dt").value_or(1.0);
    r.require(sc.time.dt > 0.0, "dt", "expected > 0, got " + num(sc.time.dt));
    sc.time.adaptive = r.boolean("adaptive", false);
    const auto steps = r.maybe_integer("steps");
    const auto end = r.maybe_number("end_time");
    if (steps && end) r.require(false, "end_time", "give steps or end_time, not both");
    if (!steps && !end && !r.has("steps") && !r.has("end_time"))
      r.require(false, "steps", "missing required key (steps or end_time)");
    if (steps) {
      r.require(*steps >= 0, "steps", "expected >= 0, got " + std::to_string(*steps));
      sc.time.steps = *steps;
    }
    if (end) {
      r.require(*end > 0.0, "end_time", "expected > 0, got " + num(*end));
      sc.time.end_time = *end;
    }
    sc.time.c_force = r.number("c_force", 0.25);
    sc.time.dt_min = r.number("dt_min", sc.time.dt * 1e-6);
    // The adaptive step may shrink down to dt_min, so dt_min above dt stops the run at step 0.
    if (sc.time.dt > 0.0)
      r.require(sc.time.dt_min >= 0.0 && sc.time.dt_min <= sc.time.dt, "dt_min",
                "expected 0 <= dt_min <= dt (" + num(sc.time.dt) + "), got " + num(sc.time.dt_min));
    r.finish();
    resolved["time"] = o;
  }

  void read_output() {
    YAML::Node o(YAML::NodeType::Map);
    top.touch("output");
    MapReader r(errors, top.raw("output"), "output", o, dim);
    const auto es = r.maybe_integer("every_steps");
    const auto et = r.maybe_number("every_time");
    if (es && et) r.require(false, "every_time", "give every_steps or every_time, not both");
    if (es) {
      r.require(*es > 0, "every_steps", "expected > 0, got " + std::to_string(*es));
      sc.output.every_steps = *es;
    } else if (et) {
      r.require(*et > 0.0, "every_time", "expected > 0, got " + num(*et));
      sc.output.every_time = *et;
    } else {
      const std::int64_t steps = sc.time.steps > 0
                                     ? sc.time.steps
                                     : static_cast<std::int64_t>(sc.time.end_time / sc.time.dt);
      sc.output.every_steps = std::max<std::int64_t>(1, steps / 50);
      o["every_steps"] = sc.output.every_steps;
    }
    sc.output.thermo_every = r.integer("thermo_every", 10);
    r.require(sc.output.thermo_every > 0, "thermo_every",
              "expected > 0, got " + std::to_string(sc.output.thermo_every));
    sc.output.log_every = r.integer("log_every", -1);
    std::vector<std::string> default_fields = {"velocity", "density", "pressure", "phase", "material", "id"};
    if (thermal) default_fields.insert(default_fields.end(), {"temperature", "energy", "liquid_fraction"});
    if (facts.needs(Field::bonds)) default_fields.push_back("bond_count");
    if (facts.needs(Field::skin)) default_fields.push_back("skin_count");
    sc.output.fields = r.strings("fields", default_fields);
    sc.output.bonds_as_lines = r.boolean("bonds_as_lines", false);
    sc.output.pieces_per_rank = r.choice("vtu_pieces", {"one", "per_rank"}, "one") == "per_rank";
    sc.output.formats = r.strings("formats", {"vtu"});
    {
      const std::string c = r.choice("compression", {"zlib", "lz4", "none"}, "zlib");
      sc.output.compression = c == "lz4" ? FrameCompression::lz4 : c == "none" ? FrameCompression::none : FrameCompression::zlib;
    }
    for (const auto& f : sc.output.formats)
      r.require(f == "vtu" || f == "hdf5", "formats", "expected a list of vtu, hdf5, got '" + f + "'");
    r.require(!sc.output.formats.empty(), "formats", "expected at least one of vtu, hdf5");
    {
      YAML::Node co(YAML::NodeType::Map);
      r.touch("checkpoint");
      MapReader c(errors, r.raw("checkpoint"), "output.checkpoint", co, dim);
      sc.output.checkpoint_every_time = c.number("every_time", -1.0);
      sc.output.checkpoint_every_wall = c.number("every_wall", 600.0);
      sc.output.checkpoint_keep = static_cast<int>(c.integer("keep", 2));
      c.require(sc.output.checkpoint_keep >= 1, "keep", "expected >= 1");
      sc.output.checkpoint_at_end = c.boolean("at_end", true);
      c.finish();
      o["checkpoint"] = co;
    }
    r.require(!sc.output.bonds_as_lines || facts.needs(Field::bonds) || facts.needs(Field::skin), "bonds_as_lines",
              "needs effect 'bonds' or 'oxide_skin'");
    for (const auto& f : sc.output.fields) {
      const auto& known = known_output_fields();
      if (std::find(known.begin(), known.end(), f) == known.end()) {
        std::string msg = "unknown field '" + f + "'";
        const auto near = did_you_mean(f, known);
        if (!near.empty()) msg += " (did you mean '" + near + "'?)";
        r.require(false, "fields", msg);
      }
    }
    r.finish();
    resolved["output"] = o;
  }

  void read_numerics() {
    YAML::Node o(YAML::NodeType::Map);
    top.touch("numerics");
    MapReader r(errors, top.raw("numerics"), "numerics", o, dim);
    sc.numerics.reorder_every = static_cast<int>(r.integer("reorder_every", 20));
    r.require(sc.numerics.reorder_every >= 0, "reorder_every", "expected >= 0");
    sc.numerics.neighbor_skin = r.number("neighbor_skin", 0.15);
    r.require(sc.numerics.neighbor_skin >= 0.0 && sc.numerics.neighbor_skin <= 1.0, "neighbor_skin",
              "expected 0 <= neighbor_skin <= 1 (a fraction of kernel.support_radius)");
    sc.numerics.check_every = static_cast<int>(r.integer("check_every", 1));
    r.require(sc.numerics.check_every >= 1, "check_every", "expected >= 1");
    sc.numerics.density_low = r.number("density_low", 0.5);
    sc.numerics.density_high = r.number("density_high", 2.0);
    r.require(sc.numerics.density_low < 1.0 && sc.numerics.density_high > 1.0, "density_high",
              "expected density_low < 1 < density_high");
    sc.numerics.max_speed = r.number("max_speed", -1.0);
    sc.numerics.remove_lost = r.choice("lost", {"error", "remove"}, "error") == "remove";
    sc.numerics.bulk_fast_path = r.boolean("bulk_fast_path", true);
    sc.numerics.rebalance_tolerance = r.number("rebalance_tolerance", 0.05);
    r.require(sc.numerics.rebalance_tolerance >= 0.0, "rebalance_tolerance", "expected >= 0");
    bool open_face = false;
    for (int a = 0; a < dim; ++a) open_face = open_face || !sc.domain.periodic(a);
    r.require(!sc.numerics.remove_lost || open_face, "lost",
              "remove needs a domain face that is not periodic to leave through");
    r.finish();
    resolved["numerics"] = o;
  }

  // Contradictions and missing inputs.
  void check_rules() {
    // The rules of each listed effect (its declaration's check), placed at the key they are about:
    // an option given in the scene, the effect's name, a material's name, or the effects section.
    facts = scene_facts(sc);
    RuleReport report;
    report.add = [&](const std::string& path, const std::string& message) {
      YAML::Mark at = top.mark("effects");
      if (auto it = option_at.find(path); it != option_at.end()) {
        at = it->second;
      } else if (path.rfind("effects.", 0) == 0) {
        const std::string name = path.substr(8, path.find_first_of(".[", 8) - 8);
        if (auto e = effect_at.find(name); e != effect_at.end()) at = e->second;
      } else if (path.rfind("materials.", 0) == 0) {
        const std::string name = path.substr(10, path.find('.', 10) - 10);
        if (auto m = material_at.find(name); m != material_at.end()) at = m->second;
      }
      errors.add(at, path, message);
    };
    check_effects(facts, report);
    // A material law that needs an effect.
    const std::vector<bool> free_material = facts.free_materials();
    for (std::size_t k = 0; k < sc.materials.size(); ++k)
      if (free_material[k] && sc.materials[k].eos.type == EosType::ideal_gas && !thermal)
        errors.add(eos_type_at[sc.materials[k].name], "materials." + sc.materials[k].name + ".eos.type",
                   "ideal_gas needs the specific energy: add effect 'heat_conduction', 'phase_change' or 'heating'");
    for (const Material& m : sc.materials) {
      if (!facts.has("viscosity")) break;
      const ViscosityLaw& v = m.viscosity;
      const std::string at = "materials." + m.name + ".viscosity";
      if (v.depends_on_temperature() && !thermal)
        errors.add(viscosity_at[m.name], at + ".type",
                   "a viscosity that depends on temperature needs it: add effect 'heat_conduction', 'phase_change' "
                   "or 'heating'");
      if (v.depends_on_liquid_fraction() && !facts.has("phase_change"))
        errors.add(viscosity_at[m.name], at + ".mushy_ratio", "a mushy zone needs effect 'phase_change'");
      if (v.depends_on_liquid_fraction() && m.thermal.latent_heat <= 0.0)
        errors.add(viscosity_at[m.name], at + ".mushy_ratio",
                   "a mushy zone needs latent_heat > 0 (the band over which the liquid fraction goes from 0 to 1)");
    }
    if (sc.rk_order >= 0 && sc.kernel_base != KernelBase::quintic)
      errors.add(top.mark("kernel"), "kernel", "RK kernels correct the quintic spline");
  
  }

  Scene sc;
  ErrorList errors;
  YAML::Node resolved;
  MapReader top;
  // A missing section or sub-map is reported once; what its reader would say about the keys
  // inside it goes here, unread.
  ErrorList unread;
  int dim = 2;
  bool domain_ok = false;  // lo and hi read without errors: bodies are checked against them
  std::set<std::string> melting_materials;
  std::map<std::string, YAML::Mark> material_at, eos_type_at, viscosity_at;  // for the checks between sections
  std::map<std::string, YAML::Mark> effect_at;  // each listed effect's key
  Marks option_at;                              // each effect option the scene gives
  SceneFacts facts;
  bool thermal = false;  // a listed effect allocates the specific energy
};

Scene read_scene(const YAML::Node& root, const std::string& file) { return SceneReader(root, file).read(); }

// A YAML syntax error, in the user's terms where yaml-cpp's words are obscure. A tab in the
// indentation, which YAML forbids, is named at the tab rather than where the parser gave up.
std::string syntax_error(const std::string& text, const std::string& name, const YAML::Exception& ex) {
  int line = ex.mark.line, column = ex.mark.column;
  std::string msg = ex.msg;
  std::istringstream lines(text);
  int k = 0;
  for (std::string s; std::getline(lines, s) && k <= line; ++k) {
    const auto indent = s.find_first_not_of(" \t");
    const auto tab = s.find('\t');
    if (tab != std::string::npos && tab < indent && indent != std::string::npos && s[indent] != '#') {
      line = k;
      column = static_cast<int>(tab);
      msg = "tab in the indentation (YAML indents with spaces only)";
      break;
    }
  }
  // An unclosed '[' or '{': the parser notices it later, often on another line; name the opener.
  const bool seq = msg == "end of sequence flow not found", map = msg == "end of map flow not found";
  if (seq || map) {
    std::vector<std::pair<int, int>> open;  // line, column of each unclosed opener
    char quote = 0;
    int l = 0, c = 0;
    for (std::size_t i = 0; i < text.size() && (l < line || (l == line && c <= column)); ++i) {
      const char ch = text[i];
      if (ch == '\n') {
        ++l;
        c = 0;
        quote = 0;
        continue;
      }
      if (quote) {
        if (ch == quote) quote = 0;
      } else if (ch == '#' && (c == 0 || text[i - 1] == ' ')) {
        while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      } else if (ch == '"' || ch == '\'') {
        quote = ch;
      } else if (ch == '[' || ch == '{') {
        open.emplace_back(l, c);
      } else if ((ch == ']' || ch == '}') && !open.empty()) {
        open.pop_back();
      }
      ++c;
    }
    if (!open.empty()) {
      std::tie(line, column) = open.back();
      msg = std::string(seq ? "'['" : "'{'") + " is never closed (" + msg + ")";
    }
  }
  static const std::map<std::string, std::string> hints = {
      {"illegal map value", "check the indentation of this line and the one above"},
      {"end of map not found", "check the indentation"},
      {"end of sequence not found", "check the indentation"},
  };
  const auto hint = hints.find(msg);
  if (hint != hints.end()) msg += " (" + hint->second + ")";
  std::ostringstream os;
  os << name << ":" << line + 1 << ":" << column + 1 << ": error: " << msg;
  return os.str();
}

}  // namespace

Scene load_scene_text(const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& ex) {
    throw SceneError({syntax_error(text, name, ex)});
  }
  if (!root.IsMap()) {
    ErrorList errors(name);
    errors.add(root.IsDefined() && !root.IsNull() ? root.Mark() : YAML::Mark::null_mark(), "",
               "a scene must be a map of keys, got " + describe(root));
    throw SceneError(errors.messages());
  }
  ErrorList errors(name);
  for (const auto& o : overrides) apply_override(root, o, errors);
  if (!errors.empty()) throw SceneError(errors.messages());
  try {
    return read_scene(root, name);
  } catch (const SceneError& e) {
    // A key that came from --set has no place in the file: say where it came from instead.
    std::vector<std::string> messages = e.messages;
    // (The value's own position, if any, is that of the --set text, not of the file.)
    // Messages name list items as bodies[0], --set as bodies.0; a message is the override's
    // when its key path is the override's or lies below it.
    for (auto& m : messages)
      for (const auto& o : overrides) {
        const std::string set_path = o.substr(0, o.find('='));
        const auto at = m.find(": error: ");
        if (m.rfind(name, 0) != 0 || at == std::string::npos) continue;
        const std::string rest = m.substr(at + 9);
        // A number is a list index or a map key (materials.0): either form may be the message's.
        for (const std::string& key : {bracketed(set_path), set_path})
          if (rest.rfind(key, 0) == 0 && rest.size() > key.size() &&
              std::string(".[:").find(rest[key.size()]) != std::string::npos) {
            m = name + ": error: --set " + rest;
            break;
          }
      }
    throw SceneError(messages);
  }
}

const OptionValues* Scene::effect(const std::string& name) const {
  for (const ListedEffect& e : effects)
    if (e.name == name) return &e.options;
  return nullptr;
}

SceneFacts scene_facts(const Scene& sc) {
  SceneFacts f;
  f.dim = sc.dim;
  f.domain = sc.domain;
  f.kernel = sc.kernel_base;
  f.rk_order = sc.rk_order;
  f.z_min = sc.z_min;
  f.support_radius = sc.support_radius;
  f.materials = sc.materials;
  f.melt_temperature_given = sc.melt_temperature_given;
  // A body whose material is not one of the scene's has its error already; the effects' rules,
  // which look its material up, see the bodies that have one.
  for (const BodySpec& b : sc.bodies)
    if (b.material >= 0 && static_cast<std::size_t>(b.material) < sc.materials.size())
      f.bodies.push_back({b.material, b.phase, b.motion});
  f.effects = sc.effects;
  return f;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError({path + ": error: cannot open the scene file"});
  std::stringstream ss;
  ss << in.rdbuf();
  return load_scene_text(ss.str(), path, overrides);
}

}  // namespace rheo
