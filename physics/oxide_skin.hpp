#pragma once
// Oxide skins on free surfaces: the fix rheo/oxidation + bond_style rheo/shell model of the RHEO
// reference implementation (Clemmer et al. 2024, "A hybrid smoothed-particle hydrodynamics model
// of oxide skins on molten aluminum", Appl. Math. Model. 130, 310), with this solver's bond law.
//
// A fluid particle of the chosen materials is eligible while it is free, not splash, and within
// `depth` of the free surface (its distance to the nearest particle `surface` classes as
// surface; 0 for those); with `anchor`, solid particles are eligible too. Every pair of eligible
// particles within `cutoff` of each other, not both solid, gets a skin bond that first *forms*:
// it exerts no force and is removed as soon as either end stops being eligible or the pair is
// farther apart than `cutoff`. Once both ends have been eligible for `formation_time`, the bond
// forms with its length then as rest length r0 and acts as a bond spring (BondLaw, the
// bpm/spring form of `bonds`): F_i = [k (r0 - r) - gamma (e_ij . v_ij)] w e_ij,
// w = 1 - (eps / eps_c)^8, eps = (r - r0) / r0. A formed bond stays when its particles leave the
// surface (a skin folded under stays a skin, as in the reference) and breaks for good beyond the
// critical strain eps_c. Particles with a formed skin bond are not shifted.
//
// Each bond is stored on both ends (SkinList, as BondList), and each end decides alone, from
// values both ends see alike (positions, the depths in the halo), so both ends agree on any
// number of ranks. Fixed and driven solids (walls) hold no list: a bond to one is stored and
// counted on its fluid end only, and the wall takes no force.
#include <limits>
#include <vector>

#include "physics/solids.hpp"

namespace rheo {

struct OxideSkinSettings {
  std::vector<int> materials;  // the fluids that oxidise (empty: every material)
  bool anchor = true;          // bond to solid particles too
  double cutoff = 0.0;         // largest length of a new bond
  double depth = 0.0;          // eligible within this distance of the free surface
  double formation_time = 0.0;
  BondLaw law;
  double c_spring = 0.1;  // dt bound c_spring sqrt(m / k)
};

class OxideSkin final : public Effect {
 public:
  explicit OxideSkin(OxideSkinSettings s) : s_(std::move(s)) {}
  std::string name() const override { return "oxide_skin"; }
  unsigned stages() const override { return kPreForce | kForce; }
  bool reads_fixed_solid_rows(bool) const override { return false; }
  void allocate(Particles& p) const override { p.allocate(Field::skin); }
  // Depths, then each holder's list: forming bonds aged, formed or removed; new pairs added.
  void pre_force(State& st) override;
  // Spring forces of the formed bonds; a bond past its critical strain is removed, each end
  // from its own list.
  void force(State& st) override;
  // c_spring sqrt(m / k) over the holders with a formed bond.
  void dt_bounds(const State& st, std::vector<DtBound>& b) const override;
  void diagnostics(const State& st, std::vector<double>& d) const override;
  void save_state(Diagnostics& d) const override;
  void load_state(const Diagnostics& d) override;
  void resume(State& st) override { index_.rebuild(st.p); }  // diagnostics may come before a step

 private:
  // A particle that holds its own list: a free fluid of the chosen materials, or (with anchor)
  // a free solid.
  bool holder(const Particles& p, std::size_t i) const;
  // Whether particle i may be one end of a skin bond now (depths current).
  bool eligible(const Particles& p, std::size_t i) const;
  // Whether i's side counts the bond to j (each bond once: the smaller id, or the only holder).
  bool counts(const Particles& p, std::size_t i, std::size_t j) const {
    return !holder(p, j) || p.id[i] < p.id[j];
  }
  void update_depths(State& st) const;
  void update_lists(State& st);

  OxideSkinSettings s_;
  PartnerIndex index_;
  std::size_t broken_ = 0;
};

}  // namespace rheo
