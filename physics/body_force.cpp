// Body forces: gravity and per-material accelerations.
#include <algorithm>

#include "physics/effects.hpp"
#include "solver/loops.hpp"
#include "physics/registry.hpp"

namespace rheo {

bool BodyForce::applies_to(int material) const {
  return picks(s_.materials, material);
}

void BodyForce::force(State& st) {
  Particles& p = st.p;
  for_each_owned(p, [&](std::size_t i) {
    if (p.motion[i] == Motion::free && applies_to(p.material[i])) p.a[i] += s_.acceleration;
  });
}

// ---- declarations ------------------------------------------------------------------------
namespace {
EffectSpec body_force_like(const std::string& name) {
  EffectSpec s;
  s.name = name;
  s.in_scene_order = true;
  s.stages = kForce;
  s.options = {vector_option("acceleration", "length/time^2", "The acceleration.")};
  s.create = [name](const SceneFacts&, const OptionValues* o, const std::vector<int>&) {
    BodyForceSettings b;
    b.label = name;
    b.acceleration = o->at("acceleration").vec;
    if (o->has("materials")) b.materials = o->at("materials").materials;  // else every material
    return std::make_unique<BodyForce>(b);
  };
  return s;
}
}  // namespace

EffectSpec gravity_spec() {
  EffectSpec s = body_force_like("gravity");
  s.summary = "A constant acceleration on every free particle.";
  return s;
}

EffectSpec body_force_spec() {
  EffectSpec s = body_force_like("body_force");
  s.summary = "A constant acceleration on the free particles of some materials.";
  s.options.push_back(materials_option("materials", "Materials it acts on."));
  return s;
}

}  // namespace rheo
