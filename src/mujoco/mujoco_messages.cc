#include "mujoco/mujoco_messages.h"

#include <mujoco/mujoco.h>

#include <atomic>

namespace stratosat {

namespace {

using Handler = void (*)(const char*);

// Forced globals: MuJoCo's handlers are process-wide function pointers without a context, so the
// handlers found at installation (restored at the last release, and called on by ours) live here.
std::atomic<Handler> g_previous_warning{nullptr};
Handler g_previous_error = nullptr;

// per thread: a warning belongs to the mj_step that raised it, which runs in the caller's thread
thread_local unsigned long t_warning_count = 0;
thread_local std::string t_last_warning;

void OnWarning(const char* msg) {
  ++t_warning_count;
  t_last_warning = msg ? msg : "";
  if (Handler previous = g_previous_warning.load(std::memory_order_acquire)) previous(msg);
}

[[noreturn]] void OnError(const char* msg) { throw MujocoError(msg ? msg : "(no message)"); }

}  // namespace

unsigned long MujocoWarningCount() { return t_warning_count; }

std::string LastMujocoWarning() { return t_last_warning; }

void InstallMujocoMessageHandlers() {
  g_previous_warning.store(mju_user_warning == OnWarning ? nullptr : mju_user_warning,
                           std::memory_order_release);
  g_previous_error = mju_user_error == OnError ? nullptr : mju_user_error;
  mju_user_warning = OnWarning;
  mju_user_error = OnError;
}

void RestoreMujocoMessageHandlers() {
  if (mju_user_warning == OnWarning) mju_user_warning = g_previous_warning.load();
  if (mju_user_error == OnError) mju_user_error = g_previous_error;
  g_previous_warning.store(nullptr, std::memory_order_release);
  g_previous_error = nullptr;
}

}  // namespace stratosat
