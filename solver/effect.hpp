#pragma once
// An effect is a piece of physics a scene switches on by name. It declares the fields it needs
// and joins the fixed stages of the step (MODEL.md section 10) by overriding their hooks; the
// step calls a hook only on the effects that declare that stage.
#include <string>
#include <utility>
#include <vector>

#include "solver/state.hpp"

namespace rheo {

enum Stage : unsigned {
  kPreDrift = 1u << 0,   // after the first half kick, at x^n (shifting computes its velocity)
  kPostDrift = 1u << 1,  // after x += dt v (shifting moves particles)
  kPreForce = 1u << 2,   // derived fields at x^{n+1}: density, P, walls, gradients, surface
  kForce = 1u << 3,      // accelerations and rates
  // Not a stage but a promise: this effect's force stage fills p.drho, and the kicks integrate
  // it, rho += dt/2 drho before and after the forces (MODEL.md section 10 as written). An
  // effect that advances rho itself (Continuity, at the drift) does not set it.
  kDensityRate = 1u << 4,
};

struct DtBound {
  std::string name;
  double dt;
};

using Diagnostics = std::vector<std::pair<std::string, double>>;

// A thermo.csv column that an effect fills.
struct Column {
  std::string name, unit, doc;
  bool stored_energy = false;  // summed into total_energy (kinetic plus every stored energy)
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string name() const = 0;
  virtual unsigned stages() const = 0;
  virtual bool needs_neighbors() const { return true; }
  // Whether a pair loop of this effect reads the kernel values the neighbour list stores for the
  // pairs of a fixed solid particle i (i's own slots; `values_kept`: the list keeps W as well as
  // dW/dr / r). When no effect of a scene does, the list skips those rows' values (a tank's
  // walls: a third of the dam break's pairs). The default is the safe answer.
  virtual bool reads_fixed_solid_rows(bool /*values_kept*/) const { return true; }

  virtual void allocate(Particles&) const {}
  // Once, at setup, after the first neighbour build and before the first forces.
  virtual void initialize(State&) {}
  virtual void pre_drift(State&) {}
  virtual void post_drift(State&) {}
  virtual void pre_force(State&) {}
  virtual void force(State&) {}
  virtual void dt_bounds(const State&, std::vector<DtBound>&) const {}
  // Its thermo.csv columns, from its declaration (the registry sets them when it creates the
  // effect); diagnostics() appends one value per column, in this order.
  const std::vector<Column>& columns() const { return columns_; }
  void set_columns(std::vector<Column> c) { columns_ = std::move(c); }
  virtual void diagnostics(const State&, std::vector<double>& /*values*/) const {}

  // Restart. What the effect carries from step to step outside the particle fields: counters,
  // as named numbers, each this rank's share of the run's total (a checkpoint holds their sum
  // over ranks; a restart gives it to the root rank). `resume` replaces `initialize` when a run
  // continues from a checkpoint.
  virtual void save_state(Diagnostics&) const {}
  virtual void load_state(const Diagnostics&) {}
  virtual void resume(State&) {}

 private:
  std::vector<Column> columns_;
};

}  // namespace rheo
