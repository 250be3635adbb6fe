#include "apps/interrupt.h"

#include <signal.h>

#include <csignal>
#include <cstdlib>

namespace tetopt::app {
namespace {

// A signal handler can only talk to the program through an object of
// static storage duration of type volatile std::sig_atomic_t (or a
// lock-free atomic), so this flag cannot be a member. It lives here in the
// CLI; the library only sees the RunLimits::interrupted callback.
volatile std::sig_atomic_t interrupt_flag = 0;

extern "C" void OnSigint(int) { interrupt_flag = 1; }

}  // namespace

ScopedInterruptFlag::ScopedInterruptFlag() {
  interrupt_flag = 0;
  if (const char* hook = std::getenv("TETOPT_TEST_SIGINT_AFTER")) raise_after_ = std::atoll(hook);
  struct sigaction action {};
  action.sa_handler = OnSigint;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the second Ctrl-C gets the default action (terminate).
  // No SA_RESTART needed: nothing blocks on a slow device during the run.
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &previous_);
}

ScopedInterruptFlag::~ScopedInterruptFlag() { sigaction(SIGINT, &previous_, nullptr); }

bool ScopedInterruptFlag::Interrupted() {
  if (raise_after_ > 0 && ++calls_ == raise_after_) std::raise(SIGINT);
  return interrupt_flag != 0;
}

}  // namespace tetopt::app
