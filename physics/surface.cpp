// Free-surface detection (MODEL.md section 7): divergence of position and coordination.
#include <algorithm>

#include "physics/effects.hpp"
#include "solver/dim.hpp"
#include "solver/loops.hpp"
#include "physics/registry.hpp"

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

void SurfaceDetection::diagnostics(const State& st, std::vector<double>& d) const {
  const Particles& p = st.p;
  std::size_t surface = 0, splash = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.phase[i] != Phase::fluid) continue;
    surface += p.surface[i] == SurfaceClass::surface;
    splash += p.surface[i] == SurfaceClass::splash;
  }
  d.push_back(static_cast<double>(st.comm->sum(static_cast<std::int64_t>(surface))));
  d.push_back(static_cast<double>(st.comm->sum(static_cast<std::int64_t>(splash))));
}

// ---- declaration -------------------------------------------------------------------------
EffectSpec surface_spec() {
  EffectSpec s;
  s.name = "surface";
  s.summary = "Free-surface detection: classes each particle as bulk, layer, surface or splash, and computes "
              "`divr`, a normal and the neighbour count. It adds no force; `shifting`, `surface_heat` and `surface_tension` use its result.";
  OptionSpec threshold = number_option("divr_threshold", "", "",
                                       "A particle with divergence of position below this is a surface particle.");
  threshold.default_doc = "1.5 in 2D, 2.5 in 3D";
  threshold.default_of = [](const SceneFacts& sc) { return std::string(sc.dim == 2 ? "1.5" : "2.5"); };
  threshold.above(0).below_dimension();
  OptionSpec splash = integer_option("splash_coordination", "count", "",
                                     "A particle with fewer neighbours than this is a splash particle.");
  splash.default_doc = "4 in 2D, 8 in 3D";
  splash.default_of = [](const SceneFacts& sc) { return std::string(sc.dim == 2 ? "4" : "8"); };
  splash.range_doc = "not checked; a negative value means the default";
  s.options = {threshold, splash};
  s.stages = kPreForce;
  s.allocates = {Field::surface, Field::coordination};
  s.reads_from_neighbours = {Field::density, Field::surface};
  s.pair_sums = true;
  s.columns = {{"surface_particles", "", "particles classed as surface"},
               {"splash_particles", "", "particles classed as splash"}};
  s.create = [](const SceneFacts&, const OptionValues* o, const std::vector<int>&) {
    return std::make_unique<SurfaceDetection>(
        SurfaceSettings{o->number("divr_threshold"), static_cast<int>(o->integer("splash_coordination"))});
  };
  return s;
}

}  // namespace rheo
