// Particle shifting (MODEL.md section 7): Lind et al. 2012 form with the tensile correction of
// Monaghan 2000, scaled by |v_i|; surface particles keep only the tangential part.
#include <cmath>

#include "physics/effects.hpp"
#include "solver/dim.hpp"
#include "solver/loops.hpp"

namespace rheo {

void Shifting::allocate(Particles& p) const {
  p.allocate(Field::shifting);
  gradients_.allocate(p);
}

void Shifting::pre_drift(State& st) {
  gradients_.compute(st);  // grad v, grad rho at x^n with the kicked velocity
  dispatch_dim(st.dim(), [&](auto d) { shift_velocity<decltype(d)::value>(st); });
}

template <int D>
void Shifting::shift_velocity(State& st) {
  using V = VecD<D>;
  Particles& p = st.p;
  const Kernel& k = st.kernel;
  const double h = k.support();
  const double w_ref = k.W(h / 3.0);
  const bool have_surface = !p.surface.empty();
  st.volumes(volume_);
  const std::vector<double>& vol = volume_;
  for_each_owned(p, [&](std::size_t i) {
    V dv = V::Zero();
    const bool eligible = p.phase[i] == Phase::fluid && p.motion[i] == Motion::free &&
                          !(have_surface && p.surface[i] == SurfaceClass::splash);
    if (eligible) {
      const double speed = p.v[i].norm();
      const V xi = head<D>(p.x[i]);
      for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
        const std::uint32_t j = st.neighbors[q];
        const V xij = xi - head<D>(p.x[j]);
        const double r = xij.norm();
        const double ratio = k.W(r) / w_ref;
        const double r4 = ratio * ratio * ratio * ratio;
        dv += speed * vol[j] * (-2.0 * h / 3.0) * (1.0 + 0.2 * r4) * (k.dWdr(r) / r) * xij;
      }
      if (have_surface && p.surface[i] == SurfaceClass::surface) {
        const V n = head<D>(p.normal[i]);
        if (dv.dot(n) > 0.0) dv -= dv.dot(n) * n;
      }
    }
    p.shift[i] = widen<D>(dv);
  });
}

void Shifting::post_drift(State& st) {
  Particles& p = st.p;
  const double dt = st.dt;
  const bool rho = !p.rho.empty() && !p.grad_rho.empty();
  for_each_owned(p, [&](std::size_t i) {
    const Vec& dv = p.shift[i];
    if (dv.isZero(0.0)) return;
    p.x[i] += dt * dv;
    p.v[i] += dt * (p.grad_v[i] * dv);
    if (rho) p.rho[i] += dt * p.grad_rho[i].dot(dv);
  });
}

}  // namespace rheo
