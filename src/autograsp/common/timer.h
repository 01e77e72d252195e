#pragma once
/// Wall-clock and thread-CPU stopwatches for stage timings (milliseconds).
#include <chrono>
#include <ctime>

namespace autograsp {

/// Measures elapsed wall time since construction or Reset().
class WallTimer {
 public:
  WallTimer() { Reset(); }
  void Reset() { start_ = std::chrono::steady_clock::now(); }
  /// Elapsed wall time, ms.
  double ElapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// Measures CPU time of the calling thread (one core), ms. Stage timings use
/// this so that a loaded shared machine inflates them less than wall time.
class ThreadCpuTimer {
 public:
  ThreadCpuTimer() { Reset(); }
  void Reset() { start_ = Now(); }
  double ElapsedMs() const { return Now() - start_; }

 private:
  static double Now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  }
  double start_;
};

}  // namespace autograsp
