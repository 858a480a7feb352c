#pragma once
// Solid particles (MODEL.md section 9): bond springs and rheo/solid contact between solid
// particles that are not bonded. Formulas first, as small structs testable on two particles.
#include <cmath>
#include <string>
#include <vector>

#include "solver/effect.hpp"

namespace rheo {

// rheo/solid contact: for r < r_c, F_i = [k (r_c - r) - gamma w (e_ij . v_ij)] e_ij with
// w = 1 - (r/r_c)^8; conservative part from U = k (r_c - r)^2 / 2.
struct ContactLaw {
  double k = 0.0, r_c = 0.0, gamma = 0.0;
  // Force on i along e_ij (positive: repulsive) for separation r and approach rate e_ij . v_ij.
  double force(double r, double closing) const {
    if (r >= r_c) return 0.0;
    const double q = r / r_c, q2 = q * q, q4 = q2 * q2;
    const double w = 1.0 - q4 * q4;
    return k * (r_c - r) - gamma * w * closing;
  }
  double energy(double r) const { return r >= r_c ? 0.0 : 0.5 * k * (r_c - r) * (r_c - r); }
};

// Bond spring (bpm/spring form): strain eps = (r - r0)/r0; broken for good beyond eps_c;
// F_i = [k_b (r0 - r) - gamma_b (e_ij . v_ij)] w e_ij with w = 1 - (eps/eps_c)^8 when smoothed.
// The normalised form replaces k_b (r0 - r) by -k_b eps.
struct BondLaw {
  double k = 0.0, critical_strain = 1.0, gamma = 0.0;
  bool smooth = true, normalised = false;
  bool breaks(double r, double r0) const { return std::abs((r - r0) / r0) > critical_strain; }
  double force(double r, double r0, double closing) const {
    const double eps = (r - r0) / r0;
    double w = 1.0;
    if (smooth) {
      const double q = eps / critical_strain, q2 = q * q, q4 = q2 * q2;
      w = 1.0 - q4 * q4;
    }
    const double spring = normalised ? -k * eps : k * (r0 - r);
    return (spring - gamma * closing) * w;
  }
  // Energy of the unsmoothed spring (the smoothing changes it by O(eps/eps_c)^8).
  double energy(double r, double r0) const {
    return normalised ? 0.5 * k * (r - r0) * (r - r0) / r0 : 0.5 * k * (r - r0) * (r - r0);
  }
};

// Per pair of materials: the contact coefficients, from the scene or mixed.
struct ContactTable {
  int n = 0;
  std::vector<ContactLaw> laws;  // n x n, symmetric
  std::vector<unsigned char> set;
  const ContactLaw& at(int a, int b) const { return laws[static_cast<std::size_t>(a * n + b)]; }
  double max_cutoff() const;
  // Unset cross pairs: k and gamma geometric means; r_c geometric or arithmetic.
  void mix(bool arithmetic_cutoff);
};

// Every copy of each particle id in the store (the owned particle, its periodic images, another
// rank's particle in the halo), to find a bond's partner by id after reordering.
class PartnerIndex {
 public:
  void rebuild(const Particles& p);
  // The copy of particle `id` nearest to particle i within `reach`, or -1.
  std::int64_t nearest(const Particles& p, std::size_t i, std::int64_t id, double reach) const;

 private:
  std::vector<std::int64_t> first_, next_;
};

struct BondSettings {
  std::vector<BondLaw> laws;        // per material
  std::vector<double> bond_radius;  // per material
  std::vector<std::string> material_names;
  std::vector<int> initial_body;    // per particle id: body index (solid bodies start bonded)
  bool thermal_bonding = false;     // bonds made on freezing, deleted on melting
};

// Bonds: forces, breaking, and (with phase change) creation on freezing and deletion on melting.
class Bonds final : public Effect {
 public:
  explicit Bonds(BondSettings s) : s_(std::move(s)) {}
  std::string name() const override { return "bonds"; }
  unsigned stages() const override { return kPostDrift | kForce; }
  void allocate(Particles& p) const override {
    p.allocate(Field::bonds);
    p.allocate(Field::bond_phase);
  }
  void post_drift(State& st) override;  // phase-driven creation and deletion, after phase change
  void force(State& st) override;
  void dt_bounds(const State& st, std::vector<DtBound>& b) const override;
  void diagnostics(const State& st, std::vector<double>& d) const override;
  // Bonds every pair of solid particles of the same body within the bond radius (at setup).
  void bond_initial_bodies(State& st);
  void initialize(State& st) override { bond_initial_bodies(st); }
  void save_state(Diagnostics& d) const override;
  void load_state(const Diagnostics& d) override;
  void resume(State& st) override;  // bonds and bond phases come from the checkpoint

  double c_spring = 0.1;

 private:
  // The index of the copy of particle `id` nearest to owned particle i within the support
  // radius, or -1 (index_.rebuild first).
  std::int64_t partner(const State& st, std::size_t i, std::int64_t id) const;
  void add_bond(Particles& p, std::size_t i, std::size_t j, double r0) const;
  // Adds to i's list the solid neighbours within both bond radii: of i's initial body (at
  // setup), every one (i froze), or those that froze this step.
  enum class Partners { same_body, every_solid, frozen_now };
  void bond_to_neighbours(State& st, std::size_t i, Partners which) const;
  BondSettings s_;
  PartnerIndex index_;
  std::size_t broken_ = 0;
};

// rheo/solid contact between solid particles that are not bonded.
class SolidContact final : public Effect {
 public:
  explicit SolidContact(ContactTable t) : t_(std::move(t)) {}
  std::string name() const override { return "rheo_solid"; }
  unsigned stages() const override { return kForce; }
  void force(State& st) override;
  void dt_bounds(const State& st, std::vector<DtBound>& b) const override;
  void diagnostics(const State& st, std::vector<double>& d) const override;
  double c_spring = 0.1;

 private:
  ContactTable t_;
};

}  // namespace rheo
