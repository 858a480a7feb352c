#include "solver/thread_governor.hpp"

#include <dirent.h>
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rheo {

namespace {
// A window of at least this long (and whole steps) gives one measurement.
constexpr double kWindowSeconds = 0.2;
// Waiting for a core this share of the threads' wall time or more: too many threads.
constexpr double kCrowded = 0.2;
// A probe of one more thread is kept when the wait stays below this share.
constexpr double kFree = 0.08;
constexpr double kMaxProbeInterval = 16.0;

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

std::uint64_t process_run_delay_ns() {
  // /proc/self/task/<tid>/schedstat: "<on-cpu ns> <run-queue wait ns> <timeslices>".
  DIR* dir = ::opendir("/proc/self/task");
  if (!dir) return 0;
  std::uint64_t total = 0;
  while (const dirent* e = ::readdir(dir)) {
    if (e->d_name[0] == '.') continue;
    char path[64];
    std::snprintf(path, sizeof path, "/proc/self/task/%.20s/schedstat", e->d_name);
    if (std::FILE* f = std::fopen(path, "r")) {
      unsigned long long run = 0, wait = 0;
      if (std::fscanf(f, "%llu %llu", &run, &wait) == 2) total += wait;
      std::fclose(f);
    }
  }
  ::closedir(dir);
  return total;
}

ThreadGovernor::ThreadGovernor(int max_threads, bool adapt)
    : max_(std::max(1, max_threads)), threads_(max_), adapt_(adapt && max_ > 1) {
  std::FILE* f = std::fopen("/proc/self/schedstat", "r");
  available_ = f != nullptr;
  if (f) std::fclose(f);
  adapt_ = adapt_ && available_;
  set(max_);
  start_window();
  next_probe_ = window_start_;
}

void ThreadGovernor::set(int n) {
  threads_ = n;
  omp_set_num_threads(n);
}

void ThreadGovernor::start_window() {
  window_start_ = Clock::now();
  delay_start_ns_ = process_run_delay_ns();
}

std::string ThreadGovernor::after_step() {
  if (!adapt_) return "";
  const auto now = Clock::now();
  const double wall = seconds(now - window_start_);
  if (wall < kWindowSeconds) return "";
  const double waited = 1e-9 * static_cast<double>(process_run_delay_ns() - delay_start_ns_);
  const double share = waited / (wall * threads_);
  std::string line;
  const int before = threads_;
  if (probing_) {
    probing_ = false;
    if (share < kFree) {
      probe_interval_s_ = 1.0;
      line = fmt::format("threads: {} -> {} (cores free again: {:.0f} % of the time waiting for a core)", before - 1,
                         before, 100.0 * share);
    } else {
      set(before - 1);
      probe_interval_s_ = std::min(2.0 * probe_interval_s_, kMaxProbeInterval);
    }
    next_probe_ = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(probe_interval_s_));
  } else if (share >= kCrowded && threads_ > 1) {
    // As many threads as got a core on average, at least one fewer.
    const int n = std::clamp(static_cast<int>(std::floor(threads_ * (1.0 - share) + 0.5)), 1, threads_ - 1);
    set(n);
    line = fmt::format("threads: {} -> {} (the cores are shared: {:.0f} % of the time waiting for a core)", before, n,
                       100.0 * share);
    next_probe_ = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(probe_interval_s_));
  } else if (threads_ < max_ && now >= next_probe_) {
    probing_ = true;  // one more thread for a window, kept if the wait stays low
    set(threads_ + 1);
  }
  start_window();
  return line;
}

}  // namespace rheo
