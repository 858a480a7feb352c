#include "solver/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "solver/loops.hpp"

namespace rheo {

void StageTimers::add(const std::string& name, double seconds) {
  auto it = index_.find(name);
  if (it == index_.end()) {
    index_[name] = entries_.size();
    entries_.emplace_back(name, seconds);
  } else {
    entries_[it->second].second += seconds;
  }
}

double StageTimers::close(double seconds) {
  const double inner = nested_.back();
  nested_.pop_back();
  if (!nested_.empty()) nested_.back() += seconds;
  return inner;
}

double StageTimers::total() const {
  double t = 0.0;
  for (const auto& e : entries_) t += e.second;
  return t;
}

namespace {
class ScopedTimer {
 public:
  ScopedTimer(StageTimers& t, std::string name) : t_(t), name_(std::move(name)), start_(omp_get_wtime()) {
    t_.open();
  }
  ~ScopedTimer() {
    const double seconds = omp_get_wtime() - start_;
    t_.add(name_, seconds - t_.close(seconds));
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  StageTimers& t_;
  std::string name_;
  double start_;
};
}  // namespace

Simulation::Simulation(State state, std::vector<std::unique_ptr<Effect>> effects, TimeSettings time,
                       NumericsSettings numerics)
    : st_(std::move(state)), effects_(std::move(effects)), time_(time), numerics_(numerics) {
  for (auto& e : effects_) {
    e->allocate(st_.p);
    if (e->stages() & kPreDrift) pre_drift_.push_back(e.get());
    if (e->stages() & kPostDrift) post_drift_.push_back(e.get());
    if (e->stages() & kPreForce) pre_force_.push_back(e.get());
    if (e->stages() & kForce) force_.push_back(e.get());
    needs_neighbors_ = needs_neighbors_ || e->needs_neighbors();
    if (e->needs_neighbors() && e->reads_fixed_solid_rows(st_.neighbors.keeps_kernel_values()))
      skip_fixed_solid_rows_ = false;
    density_in_kicks_ = density_in_kicks_ || (e->stages() & kDensityRate);
  }
  // < 0: no speed limit (the scene reader resolves its default from the sound speeds).
  max_speed_ = numerics_.max_speed < 0.0 ? std::numeric_limits<double>::infinity() : numerics_.max_speed;
  st_.dt = time_.dt;
  st_.bulk_fast_path = numerics_.bulk_fast_path;
  columns_ = make_thermo_columns();  // the effects' columns are set when they are created
  initial_particles_ = st_.p.n_local;
}

bool Simulation::remove_lost_particles() {
  Particles& p = st_.p;
  const Domain& d = st_.domain;
  std::vector<std::size_t> keep;
  keep.reserve(p.n_local);
  for (std::size_t i = 0; i < p.n_local; ++i) {
    bool inside = true;
    for (int a = 0; a < d.dim; ++a)
      if (!d.periodic(a)) inside = inside && !(p.x[i][a] < d.lo[a]) && !(p.x[i][a] > d.hi[a]);
    if (inside) keep.push_back(i);
  }
  if (keep.size() == p.n_local) return false;
  p.keep_owned(keep);
  return true;
}

void Simulation::refresh_halo() {
  ScopedTimer t(timers_, "halo exchange");
  st_.halo.refresh(st_.p, *st_.comm);
}

void Simulation::rebuild_neighbors(bool renumbered, bool rebalance) {
  ScopedTimer t(timers_, "neighbors");
  Particles& p = st_.p;
  const double h = st_.kernel.support();
  if (!needs_neighbors_) {
    for (std::size_t i = 0; i < p.n_local; ++i) st_.domain.wrap(p.x[i]);
    return;
  }
  // Verlet lists: the candidates are the pairs within h + skin, valid until some particle has
  // moved half the skin since the build (two particles closing in then cover the whole skin);
  // every step the list the effects see is refiltered to the pairs within h.
  const double skin = numerics_.neighbor_skin * h;
  const Comm& comm = *st_.comm;
  if (!renumbered && !rebalance && skin > 0.0 && x_at_build_.size() == p.n_local) {
    double max2 = 0.0;
    const auto n = static_cast<std::ptrdiff_t>(p.n_local);
#pragma omp parallel for schedule(static) reduction(max : max2)
    for (std::ptrdiff_t i = 0; i < n; ++i) max2 = std::max(max2, (p.x[i] - x_at_build_[i]).squaredNorm());
    max2 = comm.max(max2);  // every rank rebuilds at the same step
    if (4.0 * max2 < skin * skin) {
      refresh_halo();  // same images, current positions and fields
      // The pairs within the support now, from the candidates, with their kernel factors.
      st_.neighbors.compact(p, h, kernel_factors());
      st_.mark_neighbourhoods();
      return;
    }
  }
  // What each particle cost since the last build, from its row in the lists (read before the
  // halo goes). Not after a removal, which renumbered the particles (`renumbered` is the same
  // on every rank, so all weigh alike).
  std::vector<std::int64_t> cost;
  if (comm.size() > 1 && !renumbered && st_.neighbors.rows() == p.n_local) cost = pair_costs(p, st_.neighbors);
  p.drop_halo();
  for (std::size_t i = 0; i < p.n_local; ++i) st_.domain.wrap(p.x[i]);
  if (comm.size() > 1) {
    // Particles go to the rank whose brick holds them; the bricks move first when the weighted
    // counts have drifted apart (or at every build, with a tolerance of 0).
    Decomposition& dec = st_.decomposition;
    ScopedTimer migration(timers_, "migration");
    if (!dec.balanced_once() || rebalance || dec.imbalance(p, comm, cost) > 1.0 + numerics_.rebalance_tolerance) {
      dec.balance(p, st_.domain, h + skin, comm, cost);
      ++rebalances_;
    }
    migrate(p, dec, comm);
  }
  if (numerics_.reorder_every > 0 && builds_ % numerics_.reorder_every == 0)
    p.reorder(NeighborList::cell_order(p, h + skin));
  n_global_ = static_cast<std::size_t>(comm.sum(static_cast<std::int64_t>(p.n_local)));
  ++builds_;
  build_lists();
  st_.mark_neighbourhoods();
  x_at_build_.assign(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(p.n_local));
}

std::function<void(const double*, float*, double*, std::size_t)> Simulation::kernel_factors() const {
  const Kernel& k = st_.kernel;
  return [&k](const double* r2, float* factor, double* value, std::size_t n) { k.pair_values(r2, factor, value, n); };
}

void Simulation::build_lists() {
  const double h = st_.kernel.support();
  const double cutoff = h + numerics_.neighbor_skin * h;
  st_.halo.build(st_.p, st_.domain, cutoff, st_.decomposition, *st_.comm);
  st_.neighbors.set_order(st_.halo.order_keys(st_.p));
  if (skip_fixed_solid_rows_) {
    // Fixed particles never change phase (PhaseChange moves free ones only): the rows stay
    // those of this order until the next reorder, which is followed by a build.
    const Particles& p = st_.p;
    std::vector<std::uint8_t> rows(p.n_local);
    for (std::size_t i = 0; i < p.n_local; ++i)
      rows[i] = p.phase[i] == Phase::solid && p.motion[i] == Motion::fixed;
    st_.neighbors.skip_values_of(std::move(rows));
  }
  st_.neighbors.build(st_.p, cutoff, h, kernel_factors());
}

RunState Simulation::run_state() const {
  RunState rs;
  rs.step = st_.step;
  rs.time = st_.time;
  rs.dt = st_.dt;
  rs.neighbor_builds = builds_;
  rs.particle_steps = particle_steps_;
  rs.active_bound = active_bound_;
  rs.x_at_build = x_at_build_;
  rs.time_origin = time_origin_;
  rs.step_origin = step_origin_;
  for (const auto& e : effects_) {
    Diagnostics d;
    e->save_state(d);
    rs.effects.push_back(std::move(d));
  }
  return rs;
}

void Simulation::resume(const RunState& rs) {
  Particles& p = st_.p;
  st_.step = rs.step;
  st_.time = rs.time;
  // A restart may change dt (a --set after a failure): fixed, the scene's dt from here on;
  // adaptive, never above the scene's largest.
  st_.dt = time_.adaptive ? std::min(rs.dt, time_.dt) : time_.dt;
  time_origin_ = rs.time_origin;
  step_origin_ = rs.step_origin;
  if (!time_.adaptive && rs.dt != time_.dt) {
    time_origin_ = rs.time;
    step_origin_ = rs.step;
  }
  builds_ = rs.neighbor_builds;
  particle_steps_ = rs.particle_steps;
  active_bound_ = rs.active_bound;
  const bool exact = rs.x_at_build.size() == p.n_local;
  const std::vector<std::size_t> mine = distribute();
  if (needs_neighbors_) {
    // The candidate lists and images are a function of the positions at the last build:
    // rebuilt from those (on any number of ranks: the pairs are ordered by id), then refiltered
    // at the current positions, they are the lists the interrupted run had.
    p.drop_halo();
    std::vector<Vec> now(p.x.begin(), p.x.end());
    if (exact)
      for (std::size_t k = 0; k < mine.size(); ++k) p.x[k] = rs.x_at_build[mine[k]];
    const Comm& comm = *st_.comm;
    if (comm.size() > 1) {
      const double h = st_.kernel.support();
      st_.decomposition.balance(p, st_.domain, h + numerics_.neighbor_skin * h, comm);
      ++rebalances_;
      migrate(p, st_.decomposition, comm, &now);
    }
    build_lists();
    x_at_build_.assign(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(p.n_local));
    std::copy(now.begin(), now.end(), p.x.begin());
    refresh_halo();
    st_.neighbors.compact(p, st_.kernel.support(), kernel_factors());
    st_.mark_neighbourhoods();
    if (!exact) x_at_build_ = now;
  }
  for (std::size_t k = 0; k < effects_.size(); ++k) {
    // The counters are the run's totals (summed over ranks when saved): the root rank carries
    // them on, the others count from zero.
    if (k < rs.effects.size() && st_.comm->root()) effects_[k]->load_state(rs.effects[k]);
    effects_[k]->resume(st_);
  }
  last_good_.assign_owned(p);
  last_good_time_ = st_.time;
  last_good_step_ = st_.step;
}

void Simulation::compute_forces() {
  for (Effect* e : pre_force_) {
    ScopedTimer t(timers_, e->name());
    e->pre_force(st_);
    refresh_halo();
  }
  {
    ScopedTimer t(timers_, "integrate");
    Particles& p = st_.p;
    const bool thermal = !p.de.empty();
    for_each_owned(p, [&](std::size_t i) {
      p.a[i].setZero();
      if (thermal) p.de[i] = 0.0;
    });
  }
  for (Effect* e : force_) {
    ScopedTimer t(timers_, e->name());
    e->force(st_);
  }
}

std::vector<DtBound> Simulation::dt_bounds() const {
  std::vector<DtBound> bounds;
  for (const auto& e : effects_) e->dt_bounds(st_, bounds);
  if (!force_.empty()) {
    double a_max = 0.0;
    const Particles& p = st_.p;
    const auto n = static_cast<std::ptrdiff_t>(p.n_local);
#pragma omp parallel for schedule(static) reduction(max : a_max)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      if (p.motion[i] == Motion::free) a_max = std::max(a_max, p.a[i].norm());
    a_max = st_.comm->max(a_max);
    if (a_max > 0.0)
      bounds.push_back({"force", time_.c_force * std::sqrt(st_.kernel.smoothing_length() / a_max)});
  }
  // The effects' bounds are over all ranks already; one that no particle sets is infinite.
  bounds.erase(std::remove_if(bounds.begin(), bounds.end(), [](const DtBound& b) { return !std::isfinite(b.dt); }),
               bounds.end());
  return bounds;
}

void Simulation::choose_dt() {
  const auto bounds = dt_bounds();
  double smallest = std::numeric_limits<double>::infinity();
  std::string name = "dt_max";
  for (const auto& b : bounds)
    if (b.dt < smallest) { smallest = b.dt; name = b.name; }
  if (!time_.adaptive) {
    active_bound_ = smallest < st_.dt ? "fixed (exceeds " + name + ")" : "fixed";
    return;
  }
  // Adaptive: the smallest bound, never above the scene's dt, and never growing by more
  // than 10 % per step so the Verlet scheme sees a smooth dt history.
  double dt = std::min(time_.dt, smallest);
  if (st_.step > 0) dt = std::min(dt, 1.1 * st_.dt);
  active_bound_ = dt >= time_.dt ? "dt_max" : name;
  if (dt < time_.dt_min || !(dt > 0.0)) {
    std::ostringstream os;
    os << "step " << st_.step << ": time step collapsed to " << dt << " (bound '" << name << "')";
    throw NumericalFailure(os.str());
  }
  st_.dt = dt;
}

std::vector<std::size_t> Simulation::distribute() {
  // Every rank starts with every particle (each reads the scene, or the checkpoint); each keeps
  // a share until the first build places the bricks and moves particles to their owners.
  const Comm& comm = *st_.comm;
  n_global_ = st_.p.n_local;
  std::vector<std::size_t> keep;
  const auto P = static_cast<std::size_t>(comm.size());
  for (std::size_t i = static_cast<std::size_t>(comm.rank()); i < st_.p.n_local; i += P) keep.push_back(i);
  if (P > 1) st_.p.take_owned(keep);
  return keep;
}

void Simulation::setup() {
  const double start = omp_get_wtime();
  distribute();
  rebuild_neighbors(true);
  // The first bricks weigh particles by kind; placed again by what each costs in these lists
  // (a build the serial run does not make, so not counted: the counts agree).
  if (st_.comm->size() > 1 && needs_neighbors_) {
    rebuild_neighbors(false, true);
    --builds_;
  }
  for (auto& e : effects_) e->initialize(st_);
  compute_forces();
  choose_dt();
  check_health();
  last_good_.assign_owned(st_.p);
  // The stage table is for the steps; the first build and forces are one "setup" entry.
  timers_ = StageTimers{};
  timers_.add("setup", omp_get_wtime() - start);
}

void Simulation::step() {
  const double start = omp_get_wtime();
  const CommTally comm_start = st_.comm->tally();
  Particles& p = st_.p;
  const double dt = st_.dt;
  const bool density = density_in_kicks_ && !p.drho.empty();
  const bool thermal = !p.de.empty();
  {
    ScopedTimer t(timers_, "integrate");
    for_each_owned(p, [&](std::size_t i) {
      if (p.motion[i] == Motion::free) p.v[i] += 0.5 * dt * p.a[i];
      if (thermal && !p.hold_T[i]) p.e[i] += 0.5 * dt * p.de[i];
    });
  }
  // Each pre-drift effect reads its neighbours' current values, those the one before it
  // computed included (shifting's density gradient, which continuity reads): the halo is
  // refreshed before each.
  for (Effect* e : pre_drift_) {
    refresh_halo();
    ScopedTimer t(timers_, e->name());
    e->pre_drift(st_);
  }
  {
    ScopedTimer t(timers_, "integrate");
    for_each_owned(p, [&](std::size_t i) {
      // An anchored particle's velocity is zero (phase_change sets it when it anchors one).
      if (p.motion[i] != Motion::fixed) p.x[i] += dt * p.v[i];
      if (density && p.phase[i] == Phase::fluid) p.rho[i] += 0.5 * dt * p.drho[i];
    });
  }
  for (Effect* e : post_drift_) {
    ScopedTimer t(timers_, e->name());
    e->post_drift(st_);
  }
  // Removed particles change every index: the lists and images are built anew.
  rebuild_neighbors(st_.comm->any(numerics_.remove_lost && remove_lost_particles()));
  compute_forces();
  {
    ScopedTimer t(timers_, "integrate");
    for_each_owned(p, [&](std::size_t i) {
      if (p.motion[i] == Motion::free) p.v[i] += 0.5 * dt * p.a[i];
      if (density && p.phase[i] == Phase::fluid) p.rho[i] += 0.5 * dt * p.drho[i];
      if (thermal && !p.hold_T[i]) p.e[i] += 0.5 * dt * p.de[i];
    });
  }
  ++st_.step;
  // With a fixed dt, time is step x dt from its origin (no drift from summing); adaptive steps
  // add up.
  st_.time = time_.adaptive ? st_.time + dt
                            : time_origin_ + static_cast<double>(st_.step - step_origin_) * dt;
  particle_steps_ += static_cast<std::int64_t>(n_global_);
  pair_steps_ += static_cast<double>(st_.neighbors.pairs());
  if (numerics_.check_every > 0 && st_.step % numerics_.check_every == 0) {
    ScopedTimer t(timers_, "health check");
    check_health();
    last_good_.assign_owned(p);
    last_good_time_ = st_.time;
    last_good_step_ = st_.step;
  }
  {
    ScopedTimer t(timers_, "dt control");
    choose_dt();
  }
  step_seconds_ += omp_get_wtime() - start;
  step_comm_ += st_.comm->tally() - comm_start;
}

bool Simulation::finished() const {
  if (time_.steps >= 0) return st_.step >= time_.steps;
  return st_.time >= time_.end_time - 1e-6 * st_.dt;
}

void Simulation::check_health() const {
  const Particles& p = st_.p;
  const Domain& d = st_.domain;
  // The scan runs in parallel and finds the lowest particle id that fails any check, over all
  // ranks; the rank that owns it words the message and every rank throws it (the same particle
  // and message for any number of threads and ranks).
  const auto n = static_cast<std::ptrdiff_t>(p.n_local);
  std::int64_t first_bad = std::numeric_limits<std::int64_t>::max();
  const bool density = !p.rho.empty(), energy = !p.e.empty();
  // The bounds of the box, open along periodic axes; the tests below are combined without
  // branches (x - x is 0 for a finite x and NaN otherwise), the same verdict as the wording.
  Vec lo = Vec::Constant(-std::numeric_limits<double>::infinity()), hi = -lo;
  for (int a = 0; a < d.dim; ++a)
    if (!d.periodic(a)) {
      lo[a] = d.lo[a];
      hi[a] = d.hi[a];
    }
#pragma omp parallel for schedule(static) reduction(min : first_bad)
  for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const Vec& x = p.x[i];
    double zero = (x - x).sum() + (p.v[i] - p.v[i]).sum() + (p.a[i] - p.a[i]).sum();
    if (energy) zero += p.e[i] - p.e[i];
    bool bad = !(zero == 0.0) | !(p.v[i].norm() <= max_speed_);
    for (int a = 0; a < 3; ++a) bad |= (x[a] < lo[a]) | (x[a] > hi[a]);
    if (density) {
      const double ratio = p.rho[i] / st_.rho0(i);
      bad |= (p.phase[i] == Phase::fluid) & !((ratio >= numerics_.density_low) & (ratio <= numerics_.density_high));
    }
    if (bad) first_bad = std::min(first_bad, p.id[i]);
  }
  const Comm& comm = *st_.comm;
  const std::int64_t worst = comm.min(first_bad);
  if (worst == std::numeric_limits<std::int64_t>::max()) return;
  std::string message;
  int owner = -1;
  for (std::size_t i = 0; i < p.n_local; ++i)
    if (p.id[i] == worst) {
      message = unhealthy(i);
      owner = comm.rank();
    }
  owner = static_cast<int>(comm.max(static_cast<double>(owner)));
  throw NumericalFailure(comm.broadcast(message, owner));
}

std::string Simulation::unhealthy(std::size_t i) const {
  const Particles& p = st_.p;
  const Domain& d = st_.domain;
  std::ostringstream os;
  os << "step " << st_.step << " (t = " << st_.time << "): particle id " << p.id[i] << " ";
  if (!p.x[i].allFinite()) return os.str() + "position is not finite";
  if (!p.v[i].allFinite()) return os.str() + "velocity is not finite";
  if (!p.e.empty() && !std::isfinite(p.e[i])) return os.str() + "specific energy is not finite";
  if (!p.a[i].allFinite()) return os.str() + "acceleration is not finite";
  for (int a = 0; a < d.dim; ++a) {
    if (d.periodic(a)) continue;
    if (p.x[i][a] < d.lo[a] || p.x[i][a] > d.hi[a]) {
      os << "left the domain: position " << "xyz"[a] << " = " << p.x[i][a] << " outside [" << d.lo[a] << ", "
         << d.hi[a] << "]";
      return os.str();
    }
  }
  if (p.v[i].norm() > max_speed_) {
    os << "speed " << p.v[i].norm() << " exceeds numerics.max_speed = " << max_speed_;
    return os.str();
  }
  if (p.rho.empty()) return os.str() + "is out of bounds";
  const double ratio = p.rho[i] / st_.rho0(i);
  if (!std::isfinite(ratio)) return os.str() + "density is not finite";
  os << "density " << p.rho[i] << " is " << ratio << " x rest density, outside the band [" << numerics_.density_low
     << ", " << numerics_.density_high << "]";
  return os.str();
}

std::vector<Column> Simulation::make_thermo_columns() const {
  std::vector<Column> c = {
      {"step", "", "steps taken"},
      {"time", "time", "simulated time"},
      {"dt", "time", "the step that led here"},
      {"particles", "", "owned particles"},
      {"kinetic_energy", "mass length^2/time^2", "sum of m v^2 / 2"},
      {"momentum_x", "mass length/time", "momentum of the free particles, x"},
      {"momentum_y", "mass length/time", "momentum of the free particles, y"},
      {"momentum_z", "mass length/time", "momentum of the free particles, z"},
      {"mass", "mass", "total mass"}};
  if (numerics_.remove_lost) c.push_back({"lost_particles", "", "particles removed past an open face"});
  for (const auto& e : effects_) c.insert(c.end(), e->columns().begin(), e->columns().end());
  bool stored = false;
  for (const Column& col : c) stored = stored || col.stored_energy;
  if (stored) c.push_back({"total_energy", "mass length^2/time^2", "kinetic plus every stored energy"});
  return c;
}

Diagnostics Simulation::diagnostics() const {
  const Particles& p = st_.p;
  const Comm& comm = *st_.comm;
  ExactSum ke, mass;
  std::array<ExactSum, 3> mom;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    ke += 0.5 * p.m[i] * p.v[i].squaredNorm();
    mass += p.m[i];
    if (p.motion[i] == Motion::free)
      for (int a = 0; a < 3; ++a) mom[static_cast<std::size_t>(a)] += p.m[i] * p.v[i][a];
  }
  std::vector<double> values = {static_cast<double>(st_.step), st_.time, st_.dt, static_cast<double>(n_global_),
                                comm.sum(ke), comm.sum(mom[0]), comm.sum(mom[1]), comm.sum(mom[2]), comm.sum(mass)};
  if (numerics_.remove_lost) values.push_back(static_cast<double>(lost_particles()));
  double total = values[4];  // kinetic energy
  for (const auto& e : effects_) {
    const std::size_t before = values.size();
    e->diagnostics(st_, values);
    if (values.size() - before != e->columns().size())
      throw std::logic_error("effect '" + e->name() + "' reported " + std::to_string(values.size() - before) +
                             " thermo values for " + std::to_string(e->columns().size()) + " declared columns");
    for (std::size_t k = 0; k < e->columns().size(); ++k)
      if (e->columns()[k].stored_energy) total += values[before + k];
  }
  const std::vector<Column>& columns = columns_;
  if (columns.size() == values.size() + 1) values.push_back(total);  // total_energy
  Diagnostics d;
  d.reserve(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) d.emplace_back(columns[k].name, values[k]);
  return d;
}

}  // namespace rheo
