#pragma once
// How the domain is split among ranks: a grid of bricks, px x py (x pz), each owned by one rank.
// The cuts between bricks are placed so that every brick holds about the same weighted particle
// count, and moved again when the counts drift (rebalance). One rank: one brick, the domain.
//
// A brick is at least one halo cutoff wide along every split axis, so a rank's halo comes from
// its face neighbours alone (one hop per face, as periodic images do).
#include <array>
#include <vector>

#include "solver/comm.hpp"
#include "solver/particles.hpp"

namespace rheo {

struct Domain;
class NeighborList;

class Decomposition {
 public:
  // Cost weights in the balance before the first neighbour lists (pair_costs after): a fixed
  // particle (a wall) skips most pair work.
  static constexpr int kWeightFree = 12, kWeightFixed = 1;
  // pair_costs: a particle's own work, in pair visits (4 balanced the 3D dam break's two ranks
  // to 1-2 % of their computing time, 16 left 7-13 %: docs/design-measurements.md).
  static constexpr int kCostPerParticle = 4;

  int ranks() const { return grid_[0] * grid_[1] * grid_[2]; }
  int grid(int axis) const { return grid_[static_cast<std::size_t>(axis)]; }
  int coord(int axis) const { return coord_[static_cast<std::size_t>(axis)]; }
  bool split(int axis) const { return grid(axis) > 1; }
  // This rank's brick.
  Vec lo(const Domain& d) const;
  Vec hi(const Domain& d) const;
  // The rank of the brick that holds x (positions outside the domain go to the nearest brick).
  int owner(const Vec& x) const;
  // The rank beside this one along `axis` on side `dir` (-1 below, +1 above), across the
  // periodic seam where the axis is periodic; -1 where there is none (a wall or open face).
  int neighbour(int axis, int dir, const Domain& d) const;
  // Whether this brick touches the domain's low (dir -1) or high (dir +1) face along axis.
  bool at_face(int axis, int dir) const;

  // Chooses the grid (the first time) and places the cuts so that each brick's weighted count
  // is as even as the grid allows, with every brick at least min_width wide. Collective. Throws
  // InputError when the domain cannot hold comm.size() bricks of that width.
  // `cost`: one weight per owned particle (pair_costs); empty: kWeightFree, kWeightFixed.
  void balance(const Particles& p, const Domain& d, double min_width, const Comm& comm,
               const std::vector<std::int64_t>& cost = {});
  // Largest brick weight over the mean (1: perfectly even). Collective.
  double imbalance(const Particles& p, const Comm& comm, const std::vector<std::int64_t>& cost = {}) const;
  bool balanced_once() const { return chosen_; }
  const std::vector<double>& cuts(int axis) const { return cuts_[static_cast<std::size_t>(axis)]; }

 private:
  void choose_grid(const Domain& d, double min_width, int ranks);
  std::array<int, 3> grid_{1, 1, 1}, coord_{0, 0, 0};
  // Interior cut positions along each axis (grid - 1 of them, ascending).
  std::array<std::vector<double>, 3> cuts_;
  bool chosen_ = false;
};

// What each owned particle costs a step, in pair visits, from its row of the current lists: a
// free particle visits all its pairs in every pair pass; a fixed one (a wall) only its pairs
// with free particles (the wall pass; its pairs with other walls are never refiltered), plus a
// per-particle share (integration, halo, neighbour search) for both.
std::vector<std::int64_t> pair_costs(const Particles& p, const NeighborList& nl);

// Sends every owned particle that lies outside this rank's brick to the rank whose brick holds
// it, and receives those that now belong here (appended after the owned ones, in rank order).
// The halo must be empty. `carry`, when given, holds one more value per owned particle, which
// travels with it. Collective.
void migrate(Particles& p, const Decomposition& dec, const Comm& comm, std::vector<Vec>* carry = nullptr);

// Every rank's owned particles, on the root rank, in ascending id (other ranks get none): what
// frames and checkpoints write, the same file for any number of ranks. `carry` (one value per
// owned particle) comes along, in the same order. Collective.
Particles gather_by_id(const Particles& p, const Comm& comm, std::vector<Vec>* carry = nullptr);

}  // namespace rheo
