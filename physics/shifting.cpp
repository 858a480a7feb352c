// Particle shifting (MODEL.md section 7): Lind et al. 2012 form with the tensile correction of
// Monaghan 2000, scaled by |v_i|; surface particles keep only the tangential part.
#include <cmath>

#include "physics/effects.hpp"
#include "physics/gradient_pass.hpp"
#include "solver/dim.hpp"
#include "solver/loops.hpp"
#include "physics/registry.hpp"

namespace rheo {

void Shifting::allocate(Particles& p) const {
  p.allocate(Field::shifting);
  gradients_.allocate(p);
}

void Shifting::pre_drift(State& st) {
  dispatch_dim(st.dim(), [&](auto d) { shift_velocity<decltype(d)::value>(st); });
}

// The shift velocity, summed in the gradient pass's traversal (grad v, grad rho at x^n with the
// kicked velocity): one loop over the neighbours instead of two.
template <int D>
void Shifting::shift_velocity(State& st) {
  using V = VecD<D>;
  struct Hook {
    Particles& p;
    KernelGradient k;  // its plain factor and value: the list's stored kernel values
    double h, w_ref;
    bool have_surface, have_skin;  // a particle in a formed oxide skin is not shifted
    struct Acc {
      V dv = V::Zero();
      double speed = 0.0;
      bool eligible = false;
    };
    Acc start(std::size_t i) const {
      Acc a;
      a.eligible = p.phase[i] == Phase::fluid && p.motion[i] == Motion::free &&
                   !(have_surface && p.surface[i] == SurfaceClass::splash) && !(have_skin && p.skin[i].formed());
      if (a.eligible) a.speed = p.v[i].norm();
      return a;
    }
    void add(Acc& a, std::uint32_t, std::size_t slot, const V& xij, double r2, double Vj) const {
      if (!a.eligible) return;
      const double ratio = k.value(slot, r2) / w_ref;
      const double r4 = ratio * ratio * ratio * ratio;
      a.dv += a.speed * Vj * (-2.0 * h / 3.0) * (1.0 + 0.2 * r4) * k.factor(slot, r2) * xij;
    }
    void finish(std::size_t i, Acc& a) const {
      if (a.eligible && have_surface && p.surface[i] == SurfaceClass::surface) {
        const V n = head<D>(p.normal[i]);
        if (a.dv.dot(n) > 0.0) a.dv -= a.dv.dot(n) * n;
      }
      p.shift[i] = widen<D>(a.dv);
    }
  };
  const double h = st.kernel.support();
  Hook hook{st.p, KernelGradient::plain_kernel(st.kernel, st.neighbors), h, st.kernel.W(h / 3.0),
            !st.p.surface.empty(), !st.p.skin.empty()};
  gradients_.compute<D>(st, hook);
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

// ---- declaration -------------------------------------------------------------------------
EffectSpec shifting_spec() {
  EffectSpec s;
  s.name = "shifting";
  s.summary = "Particle shifting (Lind et al. 2012 with Monaghan's tensile correction, scaled by the particle "
              "speed): after the drift, particles move by `dt` times a shift velocity, and their velocity and "
              "density are corrected with their gradients. Fluid, free particles only; with `surface` on, splash "
              "particles are not shifted and surface particles lose the outward normal part of the shift. No "
              "options.";
  s.stages = kPreDrift | kPostDrift;
  s.allocates = {Field::shifting, Field::velocity_grad, Field::density_grad};
  s.reads_from_neighbours = {Field::density};
  s.pair_sums = true;
  s.reads_kernel_values = true;
  s.create = [](const SceneFacts&, const OptionValues*, const std::vector<int>&) { return std::make_unique<Shifting>(); };
  return s;
}

}  // namespace rheo
