#pragma once
// The one owner of particle data: a structure of arrays.
//
// Core fields always exist. Optional fields are empty vectors until an enabled effect asks for
// them (Particles::allocate), so a scene that does not need density carries no density array.
// Every field is listed exactly once, in for_each_field(); reordering, halo copies and state
// snapshots all go through that list, so a new field cannot be forgotten by one of them.
//
// Indices [0, n_local) are owned particles; [n_local, size()) are halo copies (periodic images
// now, another rank's particles later). Loops that compute per-particle results run over owned
// particles only and read halo copies as neighbours.
#include <array>
#include <cstdint>
#include <vector>

#include "solver/types.hpp"

namespace rheo {

enum class Field {
  density,        // rho, and its rate drho
  pressure,       // P
  velocity_grad,  // grad_v
  density_grad,   // grad_rho
  viscosity,      // eta (per particle, from the material's viscosity law)
  surface,        // divr, normal, surface class
  coordination,   // neighbour count
  shifting,       // shift velocity
  interface,      // chi (same-phase fraction) for walls
  rk,             // reproducing-kernel coefficients and fallback marks
  thermal,        // specific energy e, its rate de, temperature T, held-temperature marks
  bonds,          // bond lists (partner ids and rest lengths)
  bond_phase,     // the phase each particle's bonds were last updated for (what froze or melted)
  curvature,      // kappa, the free surface's curvature (surface_tension)
  skin,           // oxide-skin bond lists (partner ids, rest lengths, ages) and the depth under the surface
  grad_correction,  // L, the kernel-gradient correction of the pressure pairs (pressure.corrected_gradient)
};

// The field's name in declarations and help texts.
const char* field_name(Field f);
// A set of optional fields as a bit mask (bit f for Field f).
constexpr std::uint32_t field_bit(Field f) { return 1u << static_cast<unsigned>(f); }
constexpr std::uint32_t kAllFields = ~0u;

// A particle's bonds: partners by id (ids survive reordering), with rest lengths. Bonds are
// stored on both ends, so each end computes its own force (gather-only loops).
struct BondList {
  static constexpr int kCapacity = 24;  // 3D cubic lattice bonded to r = 1.5 dx needs 18
  int count = 0;
  std::array<std::int64_t, kCapacity> partner{};
  std::array<double, kCapacity> rest{};
  int find(std::int64_t id) const {
    for (int k = 0; k < count; ++k)
      if (partner[static_cast<std::size_t>(k)] == id) return k;
    return -1;
  }
  // Removes entry k, keeping the others in order.
  void erase(int k) {
    for (int m = k; m + 1 < count; ++m) {
      partner[static_cast<std::size_t>(m)] = partner[static_cast<std::size_t>(m + 1)];
      rest[static_cast<std::size_t>(m)] = rest[static_cast<std::size_t>(m + 1)];
    }
    --count;
  }
};

// A particle's oxide-skin bonds (oxide_skin): partners by id, stored on both ends like BondList;
// `rest` is 0 while a bond is forming and its length at formation after; `age` is how long both
// ends have been eligible. `depth` is the particle's distance under the free surface (its own
// value, read by neighbours from the halo).
struct SkinList {
  static constexpr int kCapacity = 24;
  int count = 0;
  double depth = 0.0;
  std::array<std::int64_t, kCapacity> partner{};
  std::array<double, kCapacity> rest{};
  std::array<double, kCapacity> age{};
  int find(std::int64_t id) const {
    for (int k = 0; k < count; ++k)
      if (partner[static_cast<std::size_t>(k)] == id) return k;
    return -1;
  }
  // Whether any of the bonds has formed.
  bool formed() const {
    for (int k = 0; k < count; ++k)
      if (rest[static_cast<std::size_t>(k)] > 0.0) return true;
    return false;
  }
  // Removes entry k, keeping the others in order.
  void erase(int k) {
    for (int m = k; m + 1 < count; ++m) {
      const auto a = static_cast<std::size_t>(m), b = static_cast<std::size_t>(m + 1);
      partner[a] = partner[b];
      rest[a] = rest[b];
      age[a] = age[b];
    }
    --count;
  }
};

struct RKCoefficients {
  // Rows 0..d of the inverse moment matrix M^-1, columns over the basis (at most 10 in 3D RK2).
  Eigen::Matrix<double, 4, 10> c;
};

struct Particles {
  Particles();
  int dim = 2;
  std::size_t n_local = 0;

  // --- core fields: always present ---
  std::vector<Vec> x, v, a;  // position, velocity, acceleration
  std::vector<double> m;     // mass
  std::vector<std::int64_t> id;
  std::vector<int> material;
  std::vector<Phase> phase;
  std::vector<Motion> motion;

  // --- optional fields: empty unless allocated ---
  std::vector<double> rho, drho;
  std::vector<double> P;
  std::vector<Mat> grad_v;
  std::vector<Vec> grad_rho;
  std::vector<double> eta;
  std::vector<double> divr;
  std::vector<Vec> normal;
  std::vector<SurfaceClass> surface;
  std::vector<int> coordination;
  std::vector<Vec> shift;
  std::vector<double> chi;
  std::vector<RKCoefficients> rk;
  std::vector<std::uint8_t> rk_fallback;
  std::vector<double> e, de, T;
  std::vector<std::uint8_t> hold_T;  // 1: energy held fixed (a fixed-temperature boundary)
  std::vector<BondList> bonds;
  std::vector<Phase> bond_phase;
  std::vector<double> curvature;
  std::vector<SkinList> skin;
  std::vector<Mat> L;

  std::size_t size() const { return x.size(); }
  bool has(Field f) const;
  void allocate(Field f);

  // Visits every field vector (core and optional). The visitor gets (name, vector&).
  template <class Visitor>
  void for_each_field(Visitor&& visit) {
    visit("x", x); visit("v", v); visit("a", a); visit("m", m); visit("id", id);
    visit("material", material); visit("phase", phase); visit("motion", motion);
    visit("rho", rho); visit("drho", drho); visit("P", P); visit("grad_v", grad_v);
    visit("grad_rho", grad_rho); visit("eta", eta); visit("divr", divr); visit("normal", normal);
    visit("surface", surface); visit("coordination", coordination); visit("shift", shift);
    visit("chi", chi); visit("rk", rk); visit("rk_fallback", rk_fallback);
    visit("e", e); visit("de", de); visit("T", T); visit("hold_T", hold_T); visit("bonds", bonds);
    visit("bond_phase", bond_phase); visit("curvature", curvature); visit("skin", skin);
    visit("L", L);
  }

  // Visits the fields that pack() selects, as (vector&).
  template <class Visitor>
  void for_each_selected(bool all, std::uint32_t fields, Visitor&& visit) {
    if (all) {
      for_each_field([&](const char*, auto& f) {
        if (f.capacity() > 0) visit(f);
      });
      return;
    }
    visit(x); visit(v); visit(a); visit(m); visit(id); visit(material); visit(phase); visit(motion);
    for_each_optional_field([&](Field field, auto& f) {
      if (field != Field::rk && (fields & field_bit(field)) && f.capacity() > 0) visit(f);
    });
  }

  // Visits every optional field vector with the Field it belongs to: (Field, vector&). The
  // core vectors and these are together every vector of for_each_field (a test checks it).
  template <class Visitor>
  void for_each_optional_field(Visitor&& visit) {
    visit(Field::density, rho); visit(Field::density, drho); visit(Field::pressure, P);
    visit(Field::velocity_grad, grad_v); visit(Field::density_grad, grad_rho); visit(Field::viscosity, eta);
    visit(Field::surface, divr); visit(Field::surface, normal); visit(Field::surface, surface);
    visit(Field::coordination, coordination); visit(Field::shifting, shift); visit(Field::interface, chi);
    visit(Field::rk, rk); visit(Field::rk, rk_fallback);
    visit(Field::thermal, e); visit(Field::thermal, de); visit(Field::thermal, T); visit(Field::thermal, hold_T);
    visit(Field::bonds, bonds); visit(Field::bond_phase, bond_phase); visit(Field::curvature, curvature);
    visit(Field::skin, skin); visit(Field::grad_correction, L);
  }

  // Appends one owned particle with core fields set; optional fields get zero/default values.
  void add(const Vec& pos, const Vec& vel, double mass, int mat, Phase ph, Motion mo);

  // Drops halo copies (indices >= n_local) from every field.
  void drop_halo();
  // Becomes a copy of src's owned particles (no halo), field by field in parallel, keeping
  // this object's capacity: the per-step snapshot of the last good state.
  void assign_owned(const Particles& src);
  // Applies a permutation to the owned particles: new index k holds old index order[k].
  void reorder(const std::vector<std::size_t>& order);
  // Keeps only the owned particles keep[0..] (ascending indices), in that order, and deletes the
  // bonds and skin bonds to those removed, on the ends that stay; the halo is dropped.
  void keep_owned(const std::vector<std::size_t>& keep);
  // Resizes every allocated field to n_local + count and copies halo entry g from src[g];
  // positions get the periodic shift added.
  void copy_to_halo(const std::vector<std::size_t>& src, const std::vector<Vec>& shift_by);
  // Refreshes the existing halo entries from their sources: the core fields, and the optional
  // fields in `fields` (field_bit mask; the RK coefficients never: they are read for owned
  // particles only).
  void refresh_halo(const std::vector<std::size_t>& src, const std::vector<Vec>& shift_by,
                    std::uint32_t fields = kAllFields);

  // Removes the owned particles not in keep (ascending indices), keeping the order of the rest;
  // bonds are left as they are (the particles removed live on, on another rank). The halo is
  // dropped.
  void take_owned(const std::vector<std::size_t>& keep);

  // Messages between ranks (and halo copies within one): the values of particles idx, in that
  // order, field by field, appended to out. `all`: every allocated field (a halo build, a
  // migration); otherwise the core fields and the optional fields in `fields` but the RK
  // coefficients (a halo refresh). Positions get `shift` added (components that are zero are
  // not added, so a position is copied bit for bit, sign of zero included).
  void pack(const std::vector<std::size_t>& idx, std::vector<char>& out, bool all, std::uint32_t fields,
            const Vec& shift) const;
  // The reverse of pack: `count` particles from `in`, written to entries at .. at + count - 1,
  // which are appended when at == size(). Returns the bytes read.
  std::size_t unpack(const char* in, std::size_t count, std::size_t at, bool all, std::uint32_t fields);

  // Bytes held by all field vectors (capacity), for memory reports and allocation tests.
  std::size_t bytes() const;
};

}  // namespace rheo
