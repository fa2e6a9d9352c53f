#include "sim/interrupt.h"

#include <csignal>

namespace stratosat {

namespace {

// set by SIGINT / SIGTERM; a signal handler can only reach a global
volatile std::sig_atomic_t g_interrupt = 0;
void OnSignal(int) { g_interrupt = 1; }

}  // namespace

bool InterruptRequested() { return g_interrupt != 0; }

ScopedInterruptHandler::ScopedInterruptHandler() {
  g_interrupt = 0;
  old_int_ = std::signal(SIGINT, OnSignal);
  old_term_ = std::signal(SIGTERM, OnSignal);
}

ScopedInterruptHandler::~ScopedInterruptHandler() {
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
}

}  // namespace stratosat
