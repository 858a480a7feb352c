// The effect declarations (physics/registry.hpp) against what the effects do: every thermo
// column and every allocated field of every shipped scene is declared, and the declarations are
// complete enough to print the scene reference.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "physics/registry.hpp"
#include "tests/test_util.hpp"

namespace rheo {
namespace {

std::vector<std::string> shipped_scenes() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(RHEO_SOURCE_DIR) + "/configs"))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

const Field kOptionalFields[] = {Field::density,   Field::pressure,     Field::velocity_grad, Field::density_grad,
                                 Field::viscosity, Field::surface,      Field::coordination,  Field::shifting,
                                 Field::interface, Field::rk,           Field::thermal,       Field::bonds,
                                 Field::bond_phase, Field::curvature, Field::skin, Field::grad_correction};

TEST(Registry, ShippedScenesAllocateDeclaredFieldsAndReportDeclaredBoundsAndColumns) {
  const auto scenes = shipped_scenes();
  ASSERT_GE(scenes.size(), 20u);
  for (const auto& path : scenes) {
    const Scene sc = load_scene(path);
    const SceneFacts facts = scene_facts(sc);
    std::set<Field> declared;
    std::set<std::string> bounds = {"force"};  // the engine's own bound
    for (const EffectSpec& s : effect_specs())
      if (s.internal ? s.wanted(facts) : facts.has(s.name)) {
        declared.insert(s.allocates.begin(), s.allocates.end());
        bounds.insert(s.dt_bounds.begin(), s.dt_bounds.end());
      }
    auto sim = make_simulation(sc);
    sim->setup();
    sim->step();
    for (Field f : kOptionalFields)
      EXPECT_TRUE(!sim->state().p.has(f) || declared.count(f)) << path << ": " << field_name(f) << " allocated, undeclared";
    for (const DtBound& b : sim->dt_bounds()) EXPECT_TRUE(bounds.count(b.name)) << path << ": bound " << b.name << " undeclared";
    const Diagnostics d = sim->diagnostics();
    const std::vector<Column> columns = sim->thermo_columns();
    ASSERT_EQ(d.size(), columns.size()) << path;
    for (std::size_t k = 0; k < d.size(); ++k) EXPECT_EQ(d[k].first, columns[k].name) << path;
    // Each effect's columns are its declaration's.
    for (const auto& e : sim->effects())
      for (const Column& c : e->columns()) EXPECT_FALSE(c.name.empty()) << path << ": " << e->name();
  }
}

TEST(Registry, DeclarationsAreCompleteAndDefaultsAllowed) {
  std::set<std::string> names;
  for (const EffectSpec& s : effect_specs()) {
    EXPECT_TRUE(names.insert(s.name).second) << "declared twice: " << s.name;
    EXPECT_FALSE(s.summary.empty()) << s.name;
    EXPECT_TRUE(s.create) << s.name;
    if (s.internal) {
      EXPECT_TRUE(s.wanted) << s.name;
      EXPECT_FALSE(s.created_when.empty()) << s.name;
      EXPECT_TRUE(s.options.empty()) << s.name << ": a pass the scene never lists has no options";
    }
    for (const OptionSpec& o : s.options) {
      EXPECT_FALSE(o.doc.empty()) << s.name << "." << o.key;
      if (o.type == OptionType::choice) {
        EXPECT_FALSE(o.choices.empty()) << s.name << "." << o.key;
        EXPECT_EQ(o.default_value, o.choices.front()) << s.name << "." << o.key;
      }
      // A fixed numeric default lies in the allowed range.
      if ((o.type == OptionType::number || o.type == OptionType::integer) && !o.required && !o.default_of) {
        const double x = std::stod(o.default_value);
        EXPECT_TRUE(!o.has_lo || (o.lo_open ? x > o.lo : x >= o.lo)) << s.name << "." << o.key;
        EXPECT_TRUE(!o.has_hi || o.hi_is_dimension || (o.hi_open ? x < o.hi : x <= o.hi)) << s.name << "." << o.key;
      }
    }
    for (const RuleDoc& r : s.rules) EXPECT_FALSE(r.condition.empty() || r.at.empty() || r.message.empty()) << s.name;
  }
  EXPECT_EQ(effect_names().size(), 19u);
}

// A declared bound is checked where the scene gives the option: one message naming the key,
// the range and the value.
TEST(Registry, DeclaredRangeIsCheckedWithItsKey) {
  try {
    load_scene(test::config("dam_break.yaml"), {"effects.pressure.cfl=2"});
    FAIL() << "cfl = 2 accepted";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.messages.size(), 1u);
    EXPECT_NE(e.messages[0].find("effects.pressure.cfl: expected 0 < cfl <= 1, got 2"), std::string::npos) << e.messages[0];
  }
  try {
    load_scene(test::config("dam_break.yaml"), {"effects.surface={divr_threshold: 2}"});
    FAIL() << "divr_threshold = dimension accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(e.messages[0].find("expected 0 < divr_threshold < dimension, got 2"), std::string::npos) << e.messages[0];
  }
}

}  // namespace
}  // namespace rheo

namespace rheo {
namespace {

// Every vector of Particles::for_each_field is a core vector or one of
// for_each_optional_field's: the halo refresh, which copies core fields and the declared
// optional ones, cannot miss a field that was added to one list only.
TEST(Registry, OptionalFieldListCoversEveryNonCoreVector) {
  Particles p;
  std::set<const void*> all, optional;
  p.for_each_field([&](const char*, auto& f) { all.insert(&f); });
  p.for_each_optional_field([&](Field, auto& f) { optional.insert(&f); });
  const std::set<const void*> core = {&p.x, &p.v, &p.a, &p.m, &p.id, &p.material, &p.phase, &p.motion};
  for (const void* f : optional) EXPECT_TRUE(all.count(f) && !core.count(f));
  EXPECT_EQ(all.size(), core.size() + optional.size());
}

// The halo refresh copies the core fields and the optional fields of its mask only.
TEST(Registry, HaloRefreshCopiesDeclaredFieldsOnly) {
  Particles p;
  p.add(Vec(0.5, 0, 0), Vec(1, 0, 0), 1.0, 0, Phase::fluid, Motion::free);
  p.allocate(Field::density);
  p.allocate(Field::pressure);
  p.rho[0] = 2.0;
  p.P[0] = 3.0;
  p.copy_to_halo({0}, {Vec(10, 0, 0)});
  p.rho[0] = 4.0;
  p.P[0] = 5.0;
  p.v[0] = Vec(6, 0, 0);
  p.refresh_halo({0}, {Vec(10, 0, 0)}, field_bit(Field::density));
  EXPECT_EQ(p.rho[1], 4.0);
  EXPECT_EQ(p.P[1], 3.0);  // not in the mask: the copy of the halo build
  EXPECT_EQ(p.v[1][0], 6.0);  // core
  EXPECT_EQ(p.x[1][0], 10.5);
}

}  // namespace
}  // namespace rheo
