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

class Decomposition {
 public:
  // Cost weights in the balance: a fixed particle (a wall) skips most pair work (12 : 1 measured
  // better than 4 : 1 on the 3D dam break at 1e5 particles, docs/scaling.md).
  static constexpr int kWeightFree = 12, kWeightFixed = 1;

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
  void balance(const Particles& p, const Domain& d, double min_width, const Comm& comm);
  // Largest brick weight over the mean (1: perfectly even). Collective.
  double imbalance(const Particles& p, const Comm& comm) const;
  bool balanced_once() const { return chosen_; }
  const std::vector<double>& cuts(int axis) const { return cuts_[static_cast<std::size_t>(axis)]; }

 private:
  void choose_grid(const Domain& d, double min_width, int ranks);
  std::array<int, 3> grid_{1, 1, 1}, coord_{0, 0, 0};
  // Interior cut positions along each axis (grid - 1 of them, ascending).
  std::array<std::vector<double>, 3> cuts_;
  bool chosen_ = false;
};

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
