#include "sim/interrupt.h"

#include <signal.h>

#include <atomic>
#include <mutex>

namespace stratosat {

namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kCount = sizeof kSignals / sizeof kSignals[0];

// the first signal caught; a signal handler can only reach a global, and a lock-free atomic is
// async-signal-safe (and race-free for the threads that poll it)
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

// the number of live scopes and the handlers they replaced, under g_mutex
std::mutex g_mutex;
int g_scopes = 0;
struct sigaction g_previous[kCount];
bool g_installed[kCount];  // false: left as it was (a SIGHUP ignored by nohup)

extern "C" void OnSignal(int sig) {
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);
}

}  // namespace

ScopedInterruptHandler::ScopedInterruptHandler() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_scopes++ > 0) return;
  g_signal = 0;
  struct sigaction sa = {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // writes and waits go on; the loops see the flag
  for (int i = 0; i < kCount; ++i) {
    sigaction(kSignals[i], nullptr, &g_previous[i]);
    g_installed[i] = !(kSignals[i] == SIGHUP && g_previous[i].sa_handler == SIG_IGN);
    if (g_installed[i]) sigaction(kSignals[i], &sa, nullptr);
  }
}

ScopedInterruptHandler::~ScopedInterruptHandler() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_scopes > 0) return;
  for (int i = 0; i < kCount; ++i) {
    if (g_installed[i]) sigaction(kSignals[i], &g_previous[i], nullptr);
  }
}

void UnblockInterruptSignals() {
  sigset_t set;
  sigemptyset(&set);
  for (const int sig : kSignals) sigaddset(&set, sig);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

bool InterruptRequested() { return g_signal.load() != 0; }

int InterruptSignal() { return g_signal.load(); }

const char* InterruptMessage() {
  switch (g_signal.load()) {
    case SIGINT:
      return "interrupted by SIGINT";
    case SIGTERM:
      return "interrupted by SIGTERM";
    case SIGHUP:
      return "interrupted by SIGHUP";
    default:
      return "interrupted by a signal";
  }
}

}  // namespace stratosat
