#pragma once
// Chooses the OpenMP thread count between steps so that a run degrades gracefully when it
// shares its cores (a sweep, several jobs on a node, a loaded CI machine).
//
// A step has many parallel loops, each ending in a barrier. When another process holds a core,
// one of the run's threads is descheduled and the others wait at every barrier for it, so two
// runs sharing the cores each run many times slower than alone (docs/contention.md). The governor
// measures the time the run's threads spend runnable but waiting for a core (the kernel's run
// delay, /proc/self/task/*/schedstat); when that is a large share of the wall time it lowers
// the thread count, and it probes the higher count again now and then, keeping it when the
// wait has gone. The results do not depend on the thread count (every reduction is a min, a max
// or an integer count), so the choice changes speed only.
#include <chrono>
#include <cstdint>
#include <string>

namespace rheo {

class ThreadGovernor {
 public:
  // `max_threads`: the most threads the run may use (the --threads value, or every core);
  // `adapt` false keeps that count whatever the load.
  ThreadGovernor(int max_threads, bool adapt);

  // Called between steps. Returns a line for the log when the thread count changed, else "".
  std::string after_step();

  int threads() const { return threads_; }
  int max_threads() const { return max_; }
  // Whether the run-delay figures can be read on this system (else the governor does nothing).
  bool available() const { return available_; }

 private:
  using Clock = std::chrono::steady_clock;
  void set(int n);
  void start_window();

  int max_, threads_;
  bool adapt_, available_;
  Clock::time_point window_start_;
  std::uint64_t delay_start_ns_ = 0;
  bool probing_ = false;
  double probe_interval_s_ = 1.0;  // doubled after each failed probe, up to 16 s
  Clock::time_point next_probe_;
};

// Nanoseconds this process's threads have spent runnable but waiting for a core, summed over
// its threads (0 where the kernel does not report it).
std::uint64_t process_run_delay_ns();

}  // namespace rheo
