// MuJoCo's warnings and errors while stratosat's simulations live.
//
// MuJoCo 2.2.2 reports through two process-wide function pointers, mju_user_warning and
// mju_user_error; left null, it appends every message to MUJOCO_LOG.TXT in the current folder
// (mju_writeLog in engine_util_errmem.c) and prints it to stdout. force_callbacks.h installs the
// handlers below together with the force callbacks (first AcquireCallbacks) and restores the
// previous ones at the last ReleaseCallbacks, so no MUJOCO_LOG.TXT is written while a simulation
// exists.
//
//   warning  mj_warning (bad qpos/qvel/qacc/ctrl, ...) is recorded for the calling thread:
//            MujocoWarningCount() and LastMujocoWarning() let the code that stepped read it (a
//            divergence report quotes it). Nothing is printed. A handler that was installed
//            before ours (not MuJoCo's default) is called as well.
//   error    mju_error must not return: MuJoCo carries on after the handler returns (for example
//            mj_stackAlloc hands out memory past the end of its stack). Ours throws MujocoError.
//            Unwinding through libmujoco's C frames works with Debian's 2.2.2 build (it has
//            unwind tables; MuJoCo's own compiler throws through mj_setConst the same way);
//            mujoco_messages_test throws from deep inside mj_step (a stack overflow in an RK4
//            stage), also under ASan. The mjData it came from is left mid-step: EngineSim::Step
//            restores the state it had before the step. The CLI reports it as an internal error.
// mj_loadXML is not concerned: the compiler installs its own thread-local handlers and returns
// its messages in the error buffer.
#ifndef STRATOSAT_MUJOCO_MUJOCO_MESSAGES_H_
#define STRATOSAT_MUJOCO_MUJOCO_MESSAGES_H_

#include <stdexcept>
#include <string>

namespace stratosat {

// an mju_error: MuJoCo could not go on
class MujocoError : public std::runtime_error {
 public:
  explicit MujocoError(const std::string& msg) : std::runtime_error("MuJoCo error: " + msg) {}
};

// number of MuJoCo warnings this thread received while our handler was installed, and the text of
// the last one ("" before the first)
unsigned long MujocoWarningCount();
std::string LastMujocoWarning();

// install our handlers / put back the ones found at installation (only if ours are still in place:
// a handler someone installed after ours is left alone). Not thread-safe on their own: called by
// AcquireCallbacks / ReleaseCallbacks under their lock.
void InstallMujocoMessageHandlers();
void RestoreMujocoMessageHandlers();

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_MUJOCO_MESSAGES_H_
