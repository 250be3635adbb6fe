// SIGINT (Ctrl-C) during a long command: while a ScopedInterruptFlag is
// alive, the first SIGINT only sets a flag that the command polls at its
// safe points (mesh/core/run_limits.h); a second SIGINT has the default effect
// and ends the process at once.
#pragma once

#include <signal.h>

namespace tetopt::app {

/// Installs the SIGINT handler for its lifetime and restores the previous
/// one after. One at a time.
class ScopedInterruptFlag {
 public:
  ScopedInterruptFlag();
  ~ScopedInterruptFlag();
  ScopedInterruptFlag(const ScopedInterruptFlag&) = delete;
  ScopedInterruptFlag& operator=(const ScopedInterruptFlag&) = delete;

  /// True once SIGINT has arrived. Also drives the test hook: if the
  /// environment variable TETOPT_TEST_SIGINT_AFTER=K (K >= 1) is set, the
  /// K-th call raises SIGINT itself, so that tests interrupt a run at a
  /// fixed point instead of after a delay.
  bool Interrupted();

 private:
  struct sigaction previous_ {};
  long long calls_ = 0;
  long long raise_after_ = 0;  // 0: no test hook
};

}  // namespace tetopt::app
