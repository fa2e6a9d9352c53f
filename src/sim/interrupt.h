// Ending runs cleanly on a signal: one process-wide handler for SIGINT, SIGTERM and SIGHUP.
//
// While at least one ScopedInterruptHandler lives (in any thread), the three signals only set a
// process-wide flag that the run loops poll (RunScenario, the render command). The first scope to
// begin installs the handler (sigaction, SA_RESTART) and clears the flag; the last one to end
// restores the handlers that were there before. The flag is cleared only when no scope is alive,
// so runs proceeding in several threads all see an interrupt and none clears another's.
//
// A SIGHUP that was ignored when the first scope began stays ignored: `nohup stratosat run ...`
// keeps running after its terminal closes. SIGINT and SIGTERM are caught even when ignored before
// (a shell script's background job ignores SIGINT, and `kill -INT` must still end it cleanly).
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

// unblocks SIGINT, SIGTERM and SIGHUP in the calling thread: one that arrived while the parent had
// it blocked (inherited across exec) is handled now, by the scope's handler (the program's main
// calls it after its scope began)
void UnblockInterruptSignals();

// true once SIGINT, SIGTERM or SIGHUP arrived while a scope was alive
bool InterruptRequested();
// the first such signal (SIGINT, SIGTERM or SIGHUP), 0 when none
int InterruptSignal();
// "interrupted by SIGINT" (or SIGTERM, SIGHUP; "interrupted by a signal" when none)
const char* InterruptMessage();

}  // namespace stratosat

#endif  // STRATOSAT_SIM_INTERRUPT_H_
