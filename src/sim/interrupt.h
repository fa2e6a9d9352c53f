// Ending runs cleanly on a signal: one process-wide handler for SIGINT, SIGTERM and SIGHUP.
//
// While at least one ScopedInterruptHandler lives (in any thread), the three signals only set a
// process-wide flag that the run loops poll (RunScenario, the render command). The first scope to
// begin installs the handler (sigaction, SA_RESTART) and clears the flag; the last one to end
// restores the handlers that were there before. The flag is cleared only when no scope is alive,
// so runs proceeding in several threads all see an interrupt and none clears another's.
#ifndef STRATOSAT_SIM_INTERRUPT_H_
#define STRATOSAT_SIM_INTERRUPT_H_

namespace stratosat {

class ScopedInterruptHandler {
 public:
  ScopedInterruptHandler();
  ~ScopedInterruptHandler();
  ScopedInterruptHandler(const ScopedInterruptHandler&) = delete;
  ScopedInterruptHandler& operator=(const ScopedInterruptHandler&) = delete;
};

// true once SIGINT, SIGTERM or SIGHUP arrived while a scope was alive
bool InterruptRequested();
// the first such signal (SIGINT, SIGTERM or SIGHUP), 0 when none
int InterruptSignal();
// "interrupted by SIGINT" (or SIGTERM, SIGHUP; "interrupted by a signal" when none)
const char* InterruptMessage();

}  // namespace stratosat

#endif  // STRATOSAT_SIM_INTERRUPT_H_
