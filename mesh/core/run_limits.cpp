#include "mesh/core/run_limits.h"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "mesh/core/enum_names.h"

namespace tetopt {
namespace {

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// MiB to bytes; +infinity, NaN and huge values mean no limit.
std::int64_t MemoryLimitBytes(double mb) {
  constexpr double kMaxMb = 1e12;  // far above any machine; keeps the product in range
  if (!(mb < kMaxMb)) return std::numeric_limits<std::int64_t>::max();
  if (mb <= 0.0) return 0;
  return static_cast<std::int64_t>(mb * 1048576.0);
}

}  // namespace

const char* ToString(StopReason reason) {
  switch (reason) {
    case StopReason::kNone:
      return "none";
    case StopReason::kTimeLimit:
      return "time-limit";
    case StopReason::kMemoryLimit:
      return "memory-limit";
    case StopReason::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

bool FromString(std::string_view name, StopReason* reason) {
  return FromStringAmong(
      name, {StopReason::kNone, StopReason::kTimeLimit, StopReason::kMemoryLimit, StopReason::kInterrupted},
      reason);
}

StopCheck::StopCheck(RunLimits limits)
    : limits_(std::move(limits)),
      start_ns_(NowNs()),
      last_memory_ns_(std::numeric_limits<std::int64_t>::min()),
      memory_limit_bytes_(MemoryLimitBytes(limits_.max_memory_mb)) {}

double StopCheck::ElapsedSeconds() const { return 1e-9 * static_cast<double>(NowNs() - start_ns_); }

bool StopCheck::CheckClockAndMemory() {
  const std::int64_t now = NowNs();
  if (1e-9 * static_cast<double>(now - start_ns_) >= limits_.time_limit_seconds) {
    reason_ = StopReason::kTimeLimit;
    return true;
  }
  if (memory_limit_bytes_ == std::numeric_limits<std::int64_t>::max()) return false;
  const bool first = last_memory_ns_ == std::numeric_limits<std::int64_t>::min();
  if (!first && 1e-9 * static_cast<double>(now - last_memory_ns_) < kMemoryPeriodSeconds) return false;
  last_memory_ns_ = now;
  const std::int64_t rss = ResidentSetBytes();
  if (rss > peak_resident_bytes_) peak_resident_bytes_ = rss;
  if (rss > memory_limit_bytes_) {
    reason_ = StopReason::kMemoryLimit;
    return true;
  }
  return false;
}

std::int64_t ResidentSetBytes() {
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return -1;
  char buffer[128];
  const ssize_t n = ::read(fd, buffer, sizeof(buffer) - 1);
  ::close(fd);
  if (n <= 0) return -1;
  buffer[n] = '\0';
  // "size resident shared text lib data dt", in pages.
  char* end = nullptr;
  std::strtoll(buffer, &end, 10);
  const long long resident = std::strtoll(end, &end, 10);
  const long page = ::sysconf(_SC_PAGESIZE);
  if (resident <= 0 || page <= 0) return -1;
  return static_cast<std::int64_t>(resident) * page;
}

}  // namespace tetopt
