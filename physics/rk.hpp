#pragma once
// Reproducing-kernel corrections RK0, RK1, RK2 (MODEL.md section 1).
//
// Each particle builds its moment matrix M_i = sum_j V_j W_ij H(xi) H(xi)^T over the scaled
// offsets xi = x_ij / h (itself included), factors it, and keeps rows 0..d of M_i^-1. The
// corrected gradient is then -W_ij (M_i^-1 H(xi))_{1+a} / h. RK0 has no gradient rows: its
// gradient is that of the Shepard-normalised kernel, W~ = W / S_i.
#include <cmath>
#include <cstdint>
#include <vector>

#include "solver/kernel_gradient.hpp"

namespace rheo {

struct RKSettings {
  int order = 1;
  int z_min = 0;            // fewer neighbours than this: fall back to the plain kernel
  double min_rcond = 1e-8;  // reciprocal condition estimate below this: fall back
  // > 0: a particle whose plain-kernel divergence of position, -sum_j V_j grad W_ij . x_ij
  // (about d in the bulk), is below this falls back: it is at a free surface. There the
  // neighbourhood is one-sided, the moment matrix is nearly singular (most of all for RK2),
  // and the corrected gradient is large and not antisymmetric, so the pressure force pushes
  // surface particles outwards and they are ejected (the RK2 dam break of
  // configs/stability/rk2_free_surface.yaml loses particles without this). The plain kernel
  // there keeps the surface forces pairwise antisymmetric. The registry sets it to the free-
  // surface threshold of the `surface` effect (1.5 in 2D, 2.5 in 3D by default).
  double surface_divr = 0.0;
};

// Computes the coefficients of every owned particle (V from the current density or rest
// density). Returns how many particles fell back to the plain kernel.
std::size_t compute_rk_coefficients(Particles& p, const std::vector<double>& volume,
                                    const class NeighborList& nbr, const Kernel& k,
                                    const RKSettings& s);

}  // namespace rheo
