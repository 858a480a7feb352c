// Free-surface detection (MODEL.md section 7): divergence of position and coordination.
#include <algorithm>

#include "physics/effects.hpp"
#include "solver/dim.hpp"
#include "solver/loops.hpp"

namespace rheo {

template <int D>
void SurfaceDetection::classify(State& st) {
  using V = VecD<D>;
  Particles& p = st.p;
  const auto grad = KernelGradient::plain_kernel(st.kernel, st.neighbors);
  const int dim = st.dim();
  const double threshold = s_.divr_threshold > 0.0 ? s_.divr_threshold : (dim == 2 ? 1.5 : 2.5);
  const int splash = s_.splash_coordination >= 0 ? s_.splash_coordination : (dim == 2 ? 4 : 8);
  st.volumes(volume_);
  const std::vector<double>& vol = volume_;
  for_each_owned(p, [&](std::size_t i) {
    double divr = 0.0;
    V gradC = V::Zero();
    const V xi = head<D>(p.x[i]);
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      const std::uint32_t j = st.neighbors.j(i, q);
      const V xij = xi - head<D>(p.x[j]);
      const V g = grad.factor(q, xij.squaredNorm()) * xij;  // the plain kernel
      const double Vj = vol[j];
      divr -= Vj * g.dot(xij);
      gradC += Vj * g;
    }
    const int z = static_cast<int>(st.neighbors.count(i));
    p.divr[i] = divr;
    p.coordination[i] = z;
    const double norm = gradC.norm();
    p.normal[i] = norm > 0.0 ? widen<D>(V(-gradC / norm)) : Vec(Vec::Zero());
    p.surface[i] = z < splash           ? SurfaceClass::splash
                   : divr < threshold ? SurfaceClass::surface
                                      : SurfaceClass::bulk;
  });
}

void SurfaceDetection::pre_force(State& st) {
  dispatch_dim(st.dim(), [&](auto d) { classify<decltype(d)::value>(st); });
  Particles& p = st.p;
  st.halo.refresh(p);
  // Bulk particles with a surface neighbour form the layer.
  std::vector<SurfaceClass> cls(p.surface.begin(), p.surface.begin() + static_cast<std::ptrdiff_t>(p.n_local));
  for_each_owned(p, [&](std::size_t i) {
    if (p.surface[i] != SurfaceClass::bulk) return;
    for (std::size_t q = st.neighbors.begin(i); q < st.neighbors.end(i); ++q) {
      if (p.surface[st.neighbors.j(i, q)] == SurfaceClass::surface) {
        cls[i] = SurfaceClass::layer;
        break;
      }
    }
  });
  std::copy(cls.begin(), cls.end(), p.surface.begin());
}

void SurfaceDetection::diagnostics(const State& st, Diagnostics& d) const {
  const Particles& p = st.p;
  std::size_t surface = 0, splash = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::fluid) continue;
    surface += p.surface[i] == SurfaceClass::surface;
    splash += p.surface[i] == SurfaceClass::splash;
  }
  d.emplace_back("surface_particles", static_cast<double>(surface));
  d.emplace_back("splash_particles", static_cast<double>(splash));
}

}  // namespace rheo
