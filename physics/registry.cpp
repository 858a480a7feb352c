#include "physics/registry.hpp"

#include "physics/material.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

// RHEO_WITH_THERMAL_SOLIDS=0 (CMake option RHEO_WITH_THERMAL_SOLIDS=OFF) builds a fluid-only
// rheo: the heat and solid effects are left out of the registry. It exists to show that an effect a
// scene does not list costs nothing (docs/accuracy-cost.md compares the two builds).
#ifndef RHEO_WITH_THERMAL_SOLIDS
#define RHEO_WITH_THERMAL_SOLIDS 1
#endif

namespace rheo {

// Each effect's declaration, `EffectSpec NAME_spec()`, is defined in the effect's own file;
// physics/effect_list.inc lists them, one line each, in the order of the step.
#define RHEO_EFFECT(name) EffectSpec name##_spec();
#include "physics/effect_list.inc"
#undef RHEO_EFFECT

const std::vector<EffectSpec>& effect_specs() {
  static const std::vector<EffectSpec> specs = {
#define RHEO_EFFECT(name) name##_spec(),
#include "physics/effect_list.inc"
#undef RHEO_EFFECT
  };
  return specs;
}

const std::vector<std::string>& effects_not_built() {
  static const std::vector<std::string> names =
#if RHEO_WITH_THERMAL_SOLIDS
      {};
#else
      {"buoyancy", "heat_conduction", "heating", "surface_heat", "phase_change", "bonds", "rheo_solid"};
#endif
  return names;
}

const EffectSpec* find_effect(const std::string& name) {
  for (const EffectSpec& s : effect_specs())
    if (!s.internal && s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> effect_names() {
  std::vector<std::string> names;
  for (const EffectSpec& s : effect_specs())
    if (!s.internal) names.push_back(s.name);
  return names;
}

// ---- options -------------------------------------------------------------------------------
OptionSpec number_option(std::string key, std::string unit, std::string default_value, std::string doc) {
  OptionSpec o;
  o.key = std::move(key);
  o.unit = std::move(unit);
  o.doc = std::move(doc);
  o.default_value = std::move(default_value);
  return o;
}

OptionSpec required_number(std::string key, std::string unit, std::string doc) {
  OptionSpec o = number_option(std::move(key), std::move(unit), "", std::move(doc));
  o.required = true;
  return o;
}

OptionSpec integer_option(std::string key, std::string unit, std::string default_value, std::string doc) {
  OptionSpec o = number_option(std::move(key), std::move(unit), std::move(default_value), std::move(doc));
  o.type = OptionType::integer;
  return o;
}

OptionSpec boolean_option(std::string key, bool default_value, std::string doc) {
  OptionSpec o = number_option(std::move(key), "", default_value ? "true" : "false", std::move(doc));
  o.type = OptionType::boolean;
  return o;
}

OptionSpec choice_option(std::string key, std::vector<std::string> choices, std::string doc) {
  OptionSpec o = number_option(std::move(key), "", choices.front(), std::move(doc));
  o.type = OptionType::choice;
  o.choices = std::move(choices);
  return o;
}

OptionSpec vector_option(std::string key, std::string unit, std::string doc) {
  OptionSpec o = number_option(std::move(key), std::move(unit), "", std::move(doc));
  o.type = OptionType::vector;
  o.required = true;
  return o;
}

OptionSpec materials_option(std::string key, std::string doc) {
  OptionSpec o = number_option(std::move(key), "", "[]", std::move(doc));
  o.type = OptionType::materials;
  o.default_doc = "`[]` (every material)";
  o.range_doc = "names under `materials`";
  return o;
}

std::string OptionSpec::range_text() const {
  if (type == OptionType::choice) {
    std::string s;
    for (std::size_t k = 0; k < choices.size(); ++k)
      s += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k];
    return s;
  }
  const std::string hi_text = hi_is_dimension ? "dimension" : fmt::format("{}", hi);
  if (has_lo && (has_hi || hi_is_dimension))
    return fmt::format("{} {} {} {} {}", lo, lo_open ? "<" : "<=", key, hi_open ? "<" : "<=", hi_text);
  if (has_lo) return fmt::format("{} {}", lo_open ? ">" : ">=", lo);
  if (has_hi || hi_is_dimension) return fmt::format("{} {}", hi_open ? "<" : "<=", hi_text);
  return "";
}

const OptionValue& OptionValues::at(const std::string& key) const {
  const auto it = values.find(key);
  if (it == values.end()) throw std::logic_error("option '" + key + "' was not declared");
  return it->second;
}

// ---- scene facts ---------------------------------------------------------------------------
const OptionValues* SceneFacts::options(const std::string& effect) const {
  for (const ListedEffect& e : effects)
    if (e.name == effect) return &e.options;
  return nullptr;
}

bool SceneFacts::needs(Field f) const {
  for (const ListedEffect& e : effects)
    if (const EffectSpec* s = find_effect(e.name))
      for (Field g : s->allocates)
        if (g == f) return true;
  return false;
}

bool SceneFacts::has_body(Phase phase) const {
  for (const BodyFacts& b : bodies)
    if (b.phase == phase) return true;
  return false;
}

std::vector<bool> SceneFacts::can_be_solid() const {
  std::vector<bool> solid(materials.size(), false);
  const bool freezes = has("phase_change");
  for (const BodyFacts& b : bodies)
    if (b.material >= 0 && static_cast<std::size_t>(b.material) < materials.size() && changes_phase(b.motion) &&
        (b.phase == Phase::solid || freezes))
      solid[static_cast<std::size_t>(b.material)] = true;
  return solid;
}

std::vector<bool> SceneFacts::can_be_fluid() const {
  std::vector<bool> fluid(materials.size(), false);
  const bool melts = has("phase_change");
  for (const BodyFacts& b : bodies) {
    if (b.material < 0 || static_cast<std::size_t>(b.material) >= materials.size() || !changes_phase(b.motion)) continue;
    const auto m = static_cast<std::size_t>(b.material);
    if (b.phase == Phase::fluid || (melts && m < melt_temperature_given.size() && melt_temperature_given[m]))
      fluid[m] = true;
  }
  return fluid;
}

bool SceneFacts::any_can_be_fluid(const std::vector<int>& chosen) const {
  const std::vector<bool> fluid = can_be_fluid();
  for (std::size_t k = 0; k < fluid.size(); ++k)
    if (fluid[k] && picks(chosen, static_cast<int>(k))) return true;
  return false;
}

std::vector<bool> SceneFacts::free_materials() const {
  std::vector<bool> free(materials.size(), false);
  for (const BodyFacts& b : bodies)
    if (b.material >= 0 && static_cast<std::size_t>(b.material) < materials.size() && changes_phase(b.motion))
      free[static_cast<std::size_t>(b.material)] = true;
  return free;
}

std::vector<bool> SceneFacts::walls() const {
  std::vector<bool> wall(materials.size(), false);
  for (const BodyFacts& b : bodies)
    if (b.material >= 0 && static_cast<std::size_t>(b.material) < materials.size() && b.motion != Motion::free &&
        b.phase == Phase::solid)
      wall[static_cast<std::size_t>(b.material)] = true;
  return wall;
}

bool keeps_kernel_values(const SceneFacts& scene) {
  for (const EffectSpec& s : effect_specs())
    if (s.reads_kernel_values && (s.internal ? s.wanted(scene) : scene.has(s.name))) return true;
  return false;
}

std::uint32_t halo_fields(const SceneFacts& scene) {
  std::uint32_t mask = 0;
  for (const EffectSpec& s : effect_specs())
    if (s.internal ? s.wanted(scene) : scene.has(s.name))
      for (Field f : s.reads_from_neighbours) mask |= field_bit(f);
  return mask;
}

Vec body_acceleration(const SceneFacts& scene, int material) {
  Vec g = Vec::Zero();
  for (const ListedEffect& e : scene.effects) {
    if (e.name != "gravity" && e.name != "body_force") continue;
    const std::vector<int> every;
    const auto& only = e.options.has("materials") ? e.options.at("materials").materials : every;
    if (only.empty() || std::find(only.begin(), only.end(), material) != only.end())
      g += e.options.at("acceleration").vec;
  }
  return g;
}

// ---- rules and creation --------------------------------------------------------------------
void check_effects(const SceneFacts& scene, RuleReport& report) {
  for (const ListedEffect& e : scene.effects)
    if (const EffectSpec* s = find_effect(e.name); s && s->check) s->check(scene, e.options, report);
}

std::vector<std::unique_ptr<Effect>> create_effects(const SceneFacts& scene, const std::vector<int>& body_of_id) {
  std::vector<std::unique_ptr<Effect>> out;
  auto add = [&](const EffectSpec& spec, const OptionValues* options) {
    std::unique_ptr<Effect> e = spec.create(scene, options, body_of_id);
    if (!e) return;
    e->set_columns(spec.columns);
    out.push_back(std::move(e));
  };
  const std::vector<EffectSpec>& specs = effect_specs();
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const EffectSpec& spec = specs[k];
    if (spec.internal) {
      if (spec.wanted(scene)) add(spec, nullptr);
      continue;
    }
    if (!spec.in_scene_order) {
      if (const OptionValues* o = scene.options(spec.name); o && spec.create) add(spec, o);
      continue;
    }
    // A run of specs created in the order of the scene file.
    std::size_t end = k;
    while (end < specs.size() && specs[end].in_scene_order) ++end;
    for (const ListedEffect& e : scene.effects)
      for (std::size_t q = k; q < end; ++q)
        if (specs[q].name == e.name && specs[q].create) add(specs[q], &e.options);
    k = end - 1;
  }
  return out;
}

}  // namespace rheo
