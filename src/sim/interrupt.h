// Ending a run cleanly on a signal.
#ifndef STRATOSAT_SIM_INTERRUPT_H_
#define STRATOSAT_SIM_INTERRUPT_H_

namespace stratosat {

// SIGINT / SIGTERM end a running scenario cleanly: while a ScopedInterruptHandler lives, the
// signals only set a flag that the run loops check (RunScenario and the render command use one)
class ScopedInterruptHandler {
 public:
  ScopedInterruptHandler();
  ~ScopedInterruptHandler();
  ScopedInterruptHandler(const ScopedInterruptHandler&) = delete;
  ScopedInterruptHandler& operator=(const ScopedInterruptHandler&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};
bool InterruptRequested();

}  // namespace stratosat

#endif  // STRATOSAT_SIM_INTERRUPT_H_
