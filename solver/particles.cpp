#include "solver/particles.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace rheo {

bool Particles::has(Field f) const {
  // An optional field is allocated when its vector has capacity (alloc reserves at least 1),
  // so an allocated field of an empty store still counts.
  switch (f) {
    case Field::density: return rho.capacity() > 0;
    case Field::pressure: return P.capacity() > 0;
    case Field::velocity_grad: return grad_v.capacity() > 0;
    case Field::density_grad: return grad_rho.capacity() > 0;
    case Field::viscosity: return eta.capacity() > 0;
    case Field::surface: return divr.capacity() > 0;
    case Field::coordination: return coordination.capacity() > 0;
    case Field::shifting: return shift.capacity() > 0;
    case Field::interface: return chi.capacity() > 0;
    case Field::rk: return rk.capacity() > 0;
    case Field::thermal: return e.capacity() > 0;
    case Field::bonds: return bonds.capacity() > 0;
    case Field::bond_phase: return bond_phase.capacity() > 0;
    case Field::curvature: return curvature.capacity() > 0;
    case Field::grad_correction: return L.capacity() > 0;
    case Field::skin: return skin.capacity() > 0;
  }
  return false;
}

const char* field_name(Field f) {
  switch (f) {
    case Field::density: return "density (rho, drho)";
    case Field::pressure: return "pressure (P)";
    case Field::velocity_grad: return "velocity_gradient (grad_v)";
    case Field::density_grad: return "density_gradient (grad_rho)";
    case Field::viscosity: return "viscosity (eta)";
    case Field::surface: return "surface (divr, normal, class)";
    case Field::coordination: return "coordination";
    case Field::shifting: return "shift";
    case Field::interface: return "interface (chi)";
    case Field::rk: return "rk (coefficients, fallback)";
    case Field::thermal: return "thermal (e, de, T, hold_T)";
    case Field::bonds: return "bonds";
    case Field::bond_phase: return "bond_phase";
    case Field::curvature: return "curvature (kappa)";
    case Field::grad_correction: return "gradient correction (L)";
    case Field::skin: return "skin (oxide-skin bonds, depth)";
  }
  return "?";
}

Particles::Particles() {
  x.reserve(1); v.reserve(1); a.reserve(1); m.reserve(1); id.reserve(1);
  material.reserve(1); phase.reserve(1); motion.reserve(1);
}

namespace {
template <class T>
void alloc(std::vector<T>& f, std::size_t n, const T& value) {
  // capacity >= 1 marks "allocated" even for an empty store.
  f.reserve(std::max<std::size_t>(n, 1));
  f.assign(n, value);
}
}  // namespace

void Particles::allocate(Field f) {
  if (has(f)) return;
  const std::size_t n = size();
  switch (f) {
    case Field::density: alloc(rho, n, 0.0); alloc(drho, n, 0.0); break;
    case Field::pressure: alloc(P, n, 0.0); break;
    case Field::velocity_grad: alloc(grad_v, n, Mat(Mat::Zero())); break;
    case Field::density_grad: alloc(grad_rho, n, Vec(Vec::Zero())); break;
    case Field::viscosity: alloc(eta, n, 0.0); break;
    case Field::surface:
      alloc(divr, n, 0.0); alloc(normal, n, Vec(Vec::Zero())); alloc(surface, n, SurfaceClass::bulk);
      break;
    case Field::coordination: alloc(coordination, n, 0); break;
    case Field::shifting: alloc(shift, n, Vec(Vec::Zero())); break;
    case Field::interface: alloc(chi, n, 1.0); break;
    case Field::rk: {
      RKCoefficients zero;
      zero.c.setZero();
      alloc(rk, n, zero);
      alloc(rk_fallback, n, std::uint8_t{0});
      break;
    }
    case Field::thermal:
      alloc(e, n, 0.0); alloc(de, n, 0.0); alloc(T, n, 0.0); alloc(hold_T, n, std::uint8_t{0});
      break;
    case Field::bonds: alloc(bonds, n, BondList{}); break;
    case Field::bond_phase: alloc(bond_phase, n, Phase::fluid); break;
    case Field::curvature: alloc(curvature, n, 0.0); break;
    case Field::grad_correction: alloc(L, n, Mat(Mat::Identity())); break;
    case Field::skin: alloc(skin, n, SkinList{}); break;
  }
}

namespace {
// Optional fields are "allocated" when their capacity is non-zero; only those are resized.
template <class T>
bool allocated(const std::vector<T>& f) { return f.capacity() > 0; }

template <class T>
T zero_value() {
  if constexpr (std::is_same_v<T, Vec> || std::is_same_v<T, Mat>) {
    return T::Zero();
  } else if constexpr (std::is_same_v<T, RKCoefficients>) {
    RKCoefficients c;
    c.c.setZero();
    return c;
  } else {
    return T{};
  }
}
}  // namespace

void Particles::add(const Vec& pos, const Vec& vel, double mass, int mat, Phase ph, Motion mo) {
  drop_halo();
  const auto next_id = static_cast<std::int64_t>(n_local);
  for_each_field([&](const char*, auto& f) {
    using Value = typename std::decay_t<decltype(f)>::value_type;
    if (allocated(f)) f.push_back(zero_value<Value>());
  });
  const std::size_t k = x.size() - 1;
  x[k] = pos; v[k] = vel; a[k] = Vec::Zero(); m[k] = mass; id[k] = next_id;
  material[k] = mat; phase[k] = ph; motion[k] = mo;
  if (!chi.empty()) chi[k] = 1.0;
  n_local = x.size();
}

void Particles::drop_halo() {
  for_each_field([&](const char*, auto& f) {
    if (f.size() > n_local) f.resize(n_local);
  });
}

void Particles::assign_owned(const Particles& src) {
  dim = src.dim;
  n_local = src.n_local;
  Particles& from_all = const_cast<Particles&>(src);  // for_each_field is non-const; only read
  // Pairs the k-th field of this with the k-th of src and calls copy(dst, from) on each pair.
  auto each_pair = [&](auto&& copy) {
    int k = 0;
    for_each_field([&](const char*, auto& dst) {
      int index = 0;
      from_all.for_each_field([&](const char*, auto& from) {
        if (index++ != k) return;
        if constexpr (std::is_same_v<std::decay_t<decltype(dst)>, std::decay_t<decltype(from)>>) copy(dst, from);
      });
      ++k;
    });
  };
  each_pair([&](auto& dst, const auto& from) { dst.resize(from.empty() ? 0 : n_local); });
  // One parallel region for all fields: a region per field costs more than the copy itself
  // in small scenes.
#pragma omp parallel
  each_pair([&](auto& dst, const auto& from) {
    const auto n = static_cast<std::ptrdiff_t>(dst.size());
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t i = 0; i < n; ++i) dst[static_cast<std::size_t>(i)] = from[static_cast<std::size_t>(i)];
  });
}

void Particles::reorder(const std::vector<std::size_t>& order) {
  drop_halo();
  for_each_field([&](const char*, auto& f) {
    if (f.empty()) return;
    std::decay_t<decltype(f)> out(f.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = f[order[k]];
    f.swap(out);
  });
}

void Particles::take_owned(const std::vector<std::size_t>& keep) {
  drop_halo();
  for_each_field([&](const char*, auto& f) {
    if (f.empty()) return;
    for (std::size_t k = 0; k < keep.size(); ++k) f[k] = f[keep[k]];
    f.resize(keep.size());
  });
  n_local = keep.size();
}

void Particles::pack(const std::vector<std::size_t>& idx, std::vector<char>& out, bool all, std::uint32_t fields,
                     const Vec& by) const {
  auto& self = const_cast<Particles&>(*this);  // for_each_selected is non-const; only read
  self.for_each_selected(all, fields, [&](auto& f) {
    // Every field's values are plain data (numbers, fixed-size Eigen matrices, fixed arrays).
    using Value = typename std::decay_t<decltype(f)>::value_type;
    const std::size_t at = out.size();
    out.resize(at + idx.size() * sizeof(Value));
    char* to = out.data() + at;
    if constexpr (std::is_same_v<Value, Vec>) {
      if (&f == &x) {
        for (std::size_t k = 0; k < idx.size(); ++k) {
          Vec y = f[idx[k]];
          for (int c = 0; c < 3; ++c)
            if (by[c] != 0.0) y[c] += by[c];
          std::memcpy(to + k * sizeof(Value), static_cast<const void*>(&y), sizeof(Value));
        }
        return;
      }
    }
    for (std::size_t k = 0; k < idx.size(); ++k)
      std::memcpy(to + k * sizeof(Value), static_cast<const void*>(&f[idx[k]]), sizeof(Value));
  });
}

std::size_t Particles::unpack(const char* in, std::size_t count, std::size_t at, bool all, std::uint32_t fields) {
  std::size_t read = 0;
  const bool append = at == size();
  for_each_selected(all, fields, [&](auto& f) {
    using Value = typename std::decay_t<decltype(f)>::value_type;
    if (append || f.size() < at + count) f.resize(at + count);
    std::memcpy(static_cast<void*>(f.data() + at), in + read, count * sizeof(Value));
    read += count * sizeof(Value);
  });
  return read;
}

namespace {
// Deletes from each list the entries whose partner id is in `gone` (sorted).
template <class List>
void drop_partners(std::vector<List>& lists, const std::vector<std::int64_t>& gone) {
  for (List& l : lists)
    for (int k = l.count; k-- > 0;)
      if (std::binary_search(gone.begin(), gone.end(), l.partner[static_cast<std::size_t>(k)])) l.erase(k);
}
}  // namespace

void Particles::keep_owned(const std::vector<std::size_t>& keep) {
  std::vector<std::int64_t> gone;
  for (std::size_t i = 0, k = 0; i < n_local; ++i) {
    if (k < keep.size() && keep[k] == i) ++k;
    else gone.push_back(id[i]);
  }
  take_owned(keep);
  std::sort(gone.begin(), gone.end());
  drop_partners(bonds, gone);
  drop_partners(skin, gone);
}

void Particles::copy_to_halo(const std::vector<std::size_t>& src, const std::vector<Vec>& shift_by) {
  drop_halo();
  const std::size_t total = n_local + src.size();
  for_each_field([&](const char*, auto& f) {
    if (!allocated(f)) return;
    f.resize(total);
    for (std::size_t g = 0; g < src.size(); ++g) f[n_local + g] = f[src[g]];
  });
  for (std::size_t g = 0; g < src.size(); ++g) x[n_local + g] += shift_by[g];
}

void Particles::refresh_halo(const std::vector<std::size_t>& src, const std::vector<Vec>& shift_by,
                             std::uint32_t fields) {
  const auto n = static_cast<std::ptrdiff_t>(src.size());
  auto copy = [&](auto& f) {
    if (f.size() != n_local + src.size() || f.empty()) return;
#pragma omp parallel for schedule(static) if (n > 4096)
    for (std::ptrdiff_t g = 0; g < n; ++g) f[n_local + static_cast<std::size_t>(g)] = f[src[static_cast<std::size_t>(g)]];
  };
  copy(v); copy(a); copy(m); copy(id); copy(material); copy(phase); copy(motion);
  for_each_optional_field([&](Field field, auto& f) {
    // The RK coefficients (320 bytes a particle) are read for the particle whose sums they
    // correct, an owned one, never for a neighbour: copies of them in the halo would be stale
    // but unread. (copy_to_halo, at each halo build, still copies them.)
    if (field != Field::rk && (fields & field_bit(field))) copy(f);
  });
  for (std::size_t g = 0; g < src.size(); ++g) x[n_local + g] = x[src[g]] + shift_by[g];
}

std::size_t Particles::bytes() const {
  std::size_t total = 0;
  const_cast<Particles*>(this)->for_each_field([&](const char*, auto& f) {
    total += f.capacity() * sizeof(typename std::decay_t<decltype(f)>::value_type);
  });
  return total;
}

}  // namespace rheo
