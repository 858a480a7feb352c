#pragma once
// The effects a scene can list, each declared once, in its own file, by an EffectSpec: its
// name, options (typed, with default, unit, allowed range and a line of documentation), the
// fields it allocates and those it reads from neighbours, its stages, time-step bounds, thermo
// columns and rules against the rest of the scene, and how it is created. The scene reader,
// `rheo help effects`, configs/README.md's effect tables and the thermo header are made from
// these declarations; physics/effect_list.inc lists them, one line each, in the order of the step.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "physics/material.hpp"
#include "solver/effect.hpp"
#include "solver/kernels.hpp"
#include "solver/neighbors.hpp"

namespace rheo {

// ---- options ------------------------------------------------------------------------------
enum class OptionType {
  number,          // a real number, with optional bounds
  integer,         // a whole number, with optional bounds
  boolean,
  choice,          // one word of `choices`
  vector,          // `dimension` numbers
  materials,       // a list of material names (stored as material indices)
  auto_or_number,  // the word auto, or a number with optional bounds
  table,           // a list of maps, each with the keys of `row`
};

struct OptionSpec {
  std::string key;
  OptionType type = OptionType::number;
  std::string unit;  // of the number, e.g. "length^2/time"; "" for a pure number or a word
  std::string doc;   // one line
  bool required = false;
  // The default as the resolved scene writes it (YAML text), or from the scene (default_of),
  // described for the docs by default_doc.
  std::string default_value;
  std::string default_doc;
  std::function<std::string(const struct SceneFacts&)> default_of;
  // Bounds of a number: lo < x (lo_open) or lo <= x, and x < hi or x <= hi; hi_is_dimension:
  // hi is the scene's dimension.
  bool has_lo = false, has_hi = false, lo_open = false, hi_open = false, hi_is_dimension = false;
  double lo = 0.0, hi = 0.0;
  std::vector<std::string> choices;
  std::vector<OptionSpec> row;  // table
  std::size_t list_size = 0;    // materials: exactly this many names (0: any number)
  std::string auto_means;       // auto_or_number: what auto stands for, in a few words
  // Where the allowed range needs more words than the bounds (docs only).
  std::string range_doc;

  OptionSpec& above(double v) { return lower(v, true); }
  OptionSpec& at_least(double v) { return lower(v, false); }
  OptionSpec& below(double v) { return upper(v, true); }
  OptionSpec& at_most(double v) { return upper(v, false); }
  OptionSpec& below_dimension() {
    hi_is_dimension = has_hi = hi_open = true;
    return *this;
  }
  // The allowed range as a sentence fragment: "0 < cfl <= 1", ">= 0", "antuono or fluctuation".
  std::string range_text() const;

 private:
  OptionSpec& lower(double v, bool open) {
    has_lo = true, lo = v, lo_open = open;
    return *this;
  }
  OptionSpec& upper(double v, bool open) {
    has_hi = true, hi = v, hi_open = open;
    return *this;
  }
};

// Builders, so a declaration reads like a row of the scene reference.
OptionSpec number_option(std::string key, std::string unit, std::string default_value, std::string doc);
OptionSpec required_number(std::string key, std::string unit, std::string doc);
OptionSpec integer_option(std::string key, std::string unit, std::string default_value, std::string doc);
OptionSpec boolean_option(std::string key, bool default_value, std::string doc);
// The first choice is the default.
OptionSpec choice_option(std::string key, std::vector<std::string> choices, std::string doc);
OptionSpec vector_option(std::string key, std::string unit, std::string doc);  // required
OptionSpec materials_option(std::string key, std::string doc);               // default: every material

struct OptionValues;
struct OptionValue {
  double number = 0.0;
  std::int64_t integer = 0;
  bool flag = false;
  bool automatic = false;  // auto_or_number: the word auto
  std::string word;
  Vec vec = Vec::Zero();
  std::vector<int> materials;
  std::vector<OptionValues> rows;
};

// The values of one effect's options as the scene gave them, defaults filled in.
struct OptionValues {
  std::map<std::string, OptionValue> values;
  const OptionValue& at(const std::string& key) const;
  bool has(const std::string& key) const { return values.count(key) > 0; }
  double number(const std::string& key) const { return at(key).number; }
  std::int64_t integer(const std::string& key) const { return at(key).integer; }
  bool flag(const std::string& key) const { return at(key).flag; }
  const std::string& word(const std::string& key) const { return at(key).word; }
};

struct ListedEffect {
  std::string name;
  OptionValues options;
};

// ---- what an effect may know of its scene -------------------------------------------------
struct BodyFacts {
  int material = 0;
  Phase phase = Phase::fluid;
  Motion motion = Motion::free;
};

struct SceneFacts {
  int dim = 2;
  Domain domain;
  KernelBase kernel = KernelBase::quintic;
  int rk_order = -1;  // -1: plain kernel
  int z_min = 0;
  double support_radius = 0.0;
  std::vector<Material> materials;
  std::vector<bool> melt_temperature_given;  // per material
  std::vector<BodyFacts> bodies;
  std::vector<ListedEffect> effects;  // in the order of the scene file

  bool has(const std::string& effect) const { return options(effect) != nullptr; }
  const OptionValues* options(const std::string& effect) const;
  // Whether a listed effect declares that it allocates field f (e.g. the specific energy).
  bool needs(Field f) const;
  bool has_body(Phase phase) const;
  // Per material: whether it is, or can become, a free solid (a solid free or anchored body, or a
  // free fluid body that can freeze), and whether it forms a wall (a solid body that is not free;
  // an anchored solid is a wall until it melts).
  std::vector<bool> can_be_solid() const;
  // Per material: whether it is, or can become, a free fluid (a fluid free or anchored body, or a
  // solid one that can melt: phase_change and a melting temperature) with a surface to act on.
  std::vector<bool> can_be_fluid() const;
  // Whether any of `chosen` (empty: every material) can be a free fluid.
  bool any_can_be_fluid(const std::vector<int>& chosen) const;
  std::vector<bool> walls() const;
  // Per material: whether a free or anchored body is made of it (walls never change phase or flow).
  std::vector<bool> free_materials() const;
  // One law of every material, in material order (what an effect evaluates per particle).
  template <class Law>
  std::vector<Law> laws(Law Material::*law) const {
    std::vector<Law> out;
    for (const Material& m : materials) out.push_back(m.*law);
    return out;
  }
};

// ---- declarations -------------------------------------------------------------------------
// A rule's complaint: `path` is the key it is about ("effects.walls", "materials.wax.bond");
// the scene reader places it at that key's line.
struct RuleReport {
  std::function<void(const std::string& path, const std::string& message)> add;
};

// A rule as the scene reference states it: when the scene is refused, where, and why.
struct RuleDoc {
  std::string condition, at, message;
};

struct EffectSpec {
  std::string name;     // the scene's key (internal passes: their name in logs)
  std::string summary;  // one line
  // Internal passes are never listed in a scene: the registry creates them from the listed
  // effects (fluid_forces from pressure, viscosity, ...; gradients where one reads grad v).
  bool internal = false;
  // Specs that follow each other with this set are created in the order of the scene file
  // (gravity and body_force: their accelerations are summed in that order).
  bool in_scene_order = false;
  std::vector<OptionSpec> options;
  unsigned stages = 0;
  std::vector<Field> allocates;            // optional fields it (or a pass it makes) allocates
  std::vector<Field> reads_from_neighbours;  // the fields of neighbours its pair sums read
  bool pair_sums = false;                  // it (or a pass it makes) sums over neighbours
  bool reads_kernel_values = false;        // its pair sums read W itself (not only dW/dr)
  std::vector<std::string> dt_bounds;      // names of its time-step bounds
  std::vector<Column> columns;             // its thermo.csv columns, in order
  std::vector<RuleDoc> rules;              // for the docs; `check` enforces them
  std::string created_when;                // internal passes: when the registry creates it
  // Checks this listed effect against the scene.
  std::function<void(const SceneFacts&, const OptionValues&, RuleReport&)> check;
  // The engine effect, or nullptr (an effect whose terms another pass evaluates). `options` is
  // null for internal passes. body_of_id: each particle's body.
  std::function<std::unique_ptr<Effect>(const SceneFacts&, const OptionValues* options,
                                        const std::vector<int>& body_of_id)>
      create;
  // Internal passes: whether the scene needs it.
  std::function<bool(const SceneFacts&)> wanted;
};

// Every declared effect, listed ones and internal passes, in the order of the step (MODEL.md
// section 10): the order in which effects are created, so the order of each stage.
const std::vector<EffectSpec>& effect_specs();
const EffectSpec* find_effect(const std::string& name);  // listed effects only
std::vector<std::string> effect_names();                 // listed effects, for did-you-mean
// Names of effects declared but left out of this build (RHEO_WITH_THERMAL_SOLIDS=OFF).
const std::vector<std::string>& effects_not_built();

// Every rule of every listed effect.
void check_effects(const SceneFacts& scene, RuleReport& report);
// The engine effects of a scene, in the order of the step.
std::vector<std::unique_ptr<Effect>> create_effects(const SceneFacts& scene, const std::vector<int>& body_of_id);

// Whether an effect of the scene reads W per pair: the neighbour lists then keep it (8 bytes a
// pair slot) next to dW/dr / r.
bool keeps_kernel_values(const SceneFacts& scene);

// The optional fields the created effects read from neighbours (field_bit mask): what a halo
// must keep current.
std::uint32_t halo_fields(const SceneFacts& scene);

// The acceleration the listed body forces (gravity, body_force) give `material`, summed in the
// order of the scene file.
Vec body_acceleration(const SceneFacts& scene, int material);

}  // namespace rheo
