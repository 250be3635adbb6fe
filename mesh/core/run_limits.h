// Resource limits of a long run (tetopt improve --time-limit, --max-memory,
// Ctrl-C): a StopCheck is polled by the swapping and smoothing loops at
// their safe points, i.e. between two local operations (a face swap, a
// vertex move). Each local operation is atomic, so the mesh is valid at
// every safe point and a stopped run can still write it.
//
// The check is cheap enough to call once per operation: it polls the
// interrupt callback every call, reads the steady clock every
// kClockInterval calls, and reads the resident set size (/proc/self/statm,
// one small read) at most once per kMemoryPeriodSeconds of wall time.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string_view>

namespace tetopt {

/// Why a run stopped before finishing.
enum class StopReason {
  kNone,         ///< not stopped
  kTimeLimit,    ///< RunLimits::time_limit_seconds elapsed
  kMemoryLimit,  ///< the resident set size exceeded RunLimits::max_memory_mb
  kInterrupted,  ///< RunLimits::interrupted returned true (e.g. SIGINT in the CLI)
};

/// "none", "time-limit", "memory-limit" or "interrupted".
const char* ToString(StopReason reason);
/// Parses a name written by ToString; false (and *reason unchanged) otherwise.
bool FromString(std::string_view name, StopReason* reason);

struct RunLimits {
  /// Wall-clock seconds from the StopCheck's construction; +infinity: no limit.
  double time_limit_seconds = std::numeric_limits<double>::infinity();
  /// Resident set size in MiB (2^20 bytes); +infinity: no limit. A soft
  /// limit: memory allocated between two safe points is not bounded.
  double max_memory_mb = std::numeric_limits<double>::infinity();
  /// Polled at every check; returning true stops the run with kInterrupted.
  /// Empty: never interrupted. Must be cheap (e.g. read a flag).
  std::function<bool()> interrupted;
};

/// The stop condition of one run. Not thread-safe; one per run.
class StopCheck {
 public:
  /// Calls between two reads of the clock.
  static constexpr int kClockInterval = 16;
  /// Wall time between two reads of the resident set size, in seconds.
  static constexpr double kMemoryPeriodSeconds = 1e-3;

  /// Starts the clock of limits.time_limit_seconds.
  explicit StopCheck(RunLimits limits = {});

  /// True if the run must stop at this safe point. Once true, stays true
  /// (reason() says why); the first call always reads the clock and memory.
  /// Inline: the swapping loop asks once per face tried.
  bool ShouldStop() {
    if (reason_ != StopReason::kNone) return true;
    if (limits_.interrupted && limits_.interrupted()) {
      reason_ = StopReason::kInterrupted;
      return true;
    }
    if (--calls_until_clock_ > 0) return false;
    calls_until_clock_ = kClockInterval;
    return CheckClockAndMemory();
  }

  StopReason reason() const { return reason_; }
  bool stopped() const { return reason_ != StopReason::kNone; }
  /// Wall-clock seconds since construction.
  double ElapsedSeconds() const;
  /// The largest resident set size read by the checks, in bytes (0 if none was read).
  std::int64_t peak_resident_bytes() const { return peak_resident_bytes_; }

 private:
  bool CheckClockAndMemory();

  RunLimits limits_;
  std::int64_t start_ns_;
  std::int64_t last_memory_ns_;
  std::int64_t memory_limit_bytes_;
  std::int64_t peak_resident_bytes_ = 0;
  int calls_until_clock_ = 0;
  StopReason reason_ = StopReason::kNone;
};

/// The current resident set size of this process in bytes, from
/// /proc/self/statm (page granularity); -1 if it cannot be read.
std::int64_t ResidentSetBytes();

}  // namespace tetopt
