#pragma once
// The time step, written once (MODEL.md section 10): velocity Verlet, kick-drift-kick, composed
// of the stages that the scene's effects join. A stage nobody joins is skipped.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "solver/effect.hpp"
#include "solver/state.hpp"

namespace rheo {

struct TimeSettings {
  double dt = 0.0;           // fixed step, or the first and largest step when adaptive
  bool adaptive = false;
  std::int64_t steps = -1;   // run length in steps, or
  double end_time = -1.0;    // run length in time
  double c_force = 0.25;     // dt <= c_force sqrt(hh / |a|max)
  double dt_min = 0.0;       // adaptive: a bound below this is a numerical failure
};

struct NumericsSettings {
  int reorder_every = 20;        // spatial reordering every N neighbour builds (0: never)
  double neighbor_skin = 0.15;   // Verlet skin as a fraction of the support radius (0: rebuild every step)
  int check_every = 1;           // health check interval in steps
  double density_low = 0.5;      // fluid rho/rho0 must stay inside [low, high]
  double density_high = 2.0;
  double max_speed = -1.0;       // |v| above this is a failure; < 0: no limit (make_simulation
                                 // sets 10 x the largest sound speed in a scene with pressure)
  bool remove_lost = false;      // a particle past an open boundary is removed (else a failure)
  // false: every pair pass takes its general loop, also for bulk particles (State::uniform_fluid);
  // the results are the same bit for bit (tests/unit/test_fast_paths.cpp).
  bool bulk_fast_path = true;
  // Several ranks: the bricks are placed anew at a neighbour build when the largest brick's
  // cost (pair_costs) exceeds the mean by more than this fraction (0: at every build).
  double rebalance_tolerance = 0.05;
};

// Wall-clock seconds spent in each stage or effect, in the order first seen. A timed section
// inside another (the halo exchange inside a neighbour update) counts for itself only: the
// entries add up to the time measured.
class StageTimers {
 public:
  void add(const std::string& name, double seconds);
  const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }
  double total() const;
  // For the timers of nested sections: open() starts one, close() returns the seconds its own
  // nested sections took (to be left out of it) and adds its whole time to the enclosing one's.
  void open() { nested_.push_back(0.0); }
  double close(double seconds);

 private:
  std::vector<std::pair<std::string, double>> entries_;
  std::map<std::string, std::size_t> index_;
  std::vector<double> nested_;
};

// Everything a run carries between steps outside the particle fields: with the owned particles
// (in storage order) it lets a run continue bit-identically (io/checkpoint.hpp writes it).
struct RunState {
  std::int64_t step = 0;
  double time = 0.0, dt = 0.0;
  int neighbor_builds = 0;
  std::int64_t particle_steps = 0;
  std::string active_bound;
  std::vector<Vec> x_at_build;  // owned positions at the last neighbour build (empty: none)
  std::vector<Diagnostics> effects;  // each effect's save_state, in effect order
  // Fixed dt: time = time_origin + (step - step_origin) dt (an origin other than 0 only after a
  // restart that changed dt).
  double time_origin = 0.0;
  std::int64_t step_origin = 0;
};

class Simulation {
 public:
  Simulation(State state, std::vector<std::unique_ptr<Effect>> effects, TimeSettings time,
             NumericsSettings numerics);

  // Neighbours, derived fields and forces at t = 0; the first dt.
  void setup();
  // Instead of setup(), after the particles have been replaced by a checkpoint's: restores the
  // clock and counters and rebuilds the neighbour lists exactly as they were, so the next
  // step is the one the interrupted run would have taken.
  void resume(const RunState& rs);
  RunState run_state() const;
  // One velocity-Verlet step. Throws NumericalFailure when the state goes bad.
  void step();
  bool finished() const;
  // Particles removed for leaving the domain through an open boundary (numerics.lost: remove).
  std::size_t lost_particles() const { return initial_particles_ - n_global_; }
  // Particles on all ranks.
  std::size_t particles() const { return n_global_; }
  // How often the bricks were placed (at the first build, then at each rebalance).
  int rebalances() const { return rebalances_; }

  State& state() { return st_; }
  const State& state() const { return st_; }
  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  bool uses_neighbors() const { return needs_neighbors_; }

  // The thermo.csv columns: the engine's (step, time, dt, particles, kinetic_energy, momentum,
  // mass, lost_particles where removed), each effect's declared ones, and total_energy when an
  // effect declares a stored energy. Known before the first step.
  const std::vector<Column>& thermo_columns() const { return columns_; }
  // The current value of every column of thermo_columns(), named.
  Diagnostics diagnostics() const;
  // The time-step bounds at the current state; the smallest is the active one.
  std::vector<DtBound> dt_bounds() const;
  const std::string& active_bound() const { return active_bound_; }
  const StageTimers& timers() const { return timers_; }
  std::int64_t particle_steps() const { return particle_steps_; }
  // Neighbour-list entries (ordered pairs within the support) summed over this process's steps.
  double pair_steps() const { return pair_steps_; }
  // This rank's seconds inside step(), and its communication in them (the seconds include
  // waiting for other ranks): the difference, compared over ranks, shows the load balance.
  double step_seconds() const { return step_seconds_; }
  const CommTally& step_comm() const { return step_comm_; }
  int neighbor_builds() const { return builds_; }
  // What the lists store per pair for this scene's kernel (NeighborList::build, compact).
  std::function<void(const double*, float*, double*, std::size_t)> kernel_factors() const;

  // Throws NumericalFailure naming step, particle id and quantity if the state is unhealthy.
  void check_health() const;
  // The state at the last successful health check (owned particles only).
  const Particles& last_good() const { return last_good_; }
  double last_good_time() const { return last_good_time_; }
  std::int64_t last_good_step() const { return last_good_step_; }

 private:
  // Keeps this rank's share of the particles every rank has read (every rank-th), returning
  // their indices.
  std::vector<std::size_t> distribute();
  // Builds the lists anew when the skin is used up; always when `renumbered` (particles were
  // removed: the lists' indices are stale) or `rebalance` (the bricks are placed again, by what
  // each particle cost in the current lists).
  void rebuild_neighbors(bool renumbered = false, bool rebalance = false);
  // What is wrong with owned particle i (the health check's message).
  std::string unhealthy(std::size_t i) const;
  void build_lists();
  void compute_forces();
  void choose_dt();
  void refresh_halo();
  // Removes the owned particles past a non-periodic face of the domain; true if any were.
  bool remove_lost_particles();

  State st_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::vector<Effect*> pre_drift_, post_drift_, pre_force_, force_;
  TimeSettings time_;
  NumericsSettings numerics_;
  bool needs_neighbors_ = false;
  bool skip_fixed_solid_rows_ = true;  // no effect reads a fixed solid's pair values
  bool density_in_kicks_ = false;  // an effect declares kDensityRate
  int builds_ = 0;
  std::vector<Vec> x_at_build_;  // owned positions at the last neighbour build
  double max_speed_ = 0.0;
  std::vector<Column> columns_;  // thermo_columns(), fixed for the run
  std::vector<Column> make_thermo_columns() const;
  std::string active_bound_ = "fixed";
  StageTimers timers_;
  std::int64_t particle_steps_ = 0;
  double pair_steps_ = 0.0;
  double step_seconds_ = 0.0;
  CommTally step_comm_;
  double time_origin_ = 0.0;
  std::int64_t step_origin_ = 0;
  std::size_t initial_particles_ = 0;
  std::size_t n_global_ = 0;  // particles on all ranks, counted at each build
  int rebalances_ = 0;  // as set up from the scene (restarts construct the same)
  Particles last_good_;
  double last_good_time_ = 0.0;
  std::int64_t last_good_step_ = 0;
};

}  // namespace rheo
