// MuJoCo's warnings (mjtWarning, mjData::warning) in words.
//
// MuJoCo 2.2.2 records a warning in d->warning[type] (how often, and an index: the dof, actuator or
// buffer size the warning is about). For bad numbers it also resets mjData (mj_resetData: the
// model's initial state qpos0, zero velocities, time 0, userdata cleared), so after such a warning
// the state in mjData is MuJoCo's reset state, not the simulation's: what happened must be read from
// the warning, and the last good state kept by the caller (sim/scenario_run.h).
#ifndef STRATOSAT_MUJOCO_WARNING_TEXT_H_
#define STRATOSAT_MUJOCO_WARNING_TEXT_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace stratosat {

struct MujocoWarning {
  int type = 0;         // mjtWarning
  std::string name;     // "mjWARN_BADQACC"
  std::string meaning;  // what it means and what MuJoCo did, e.g. "bad qacc: ..."
  int count = 0;        // d->warning[type].number
  int lastinfo = 0;     // d->warning[type].lastinfo (dof, actuator or buffer size)
  std::string subject;  // lastinfo in words: "dof 7 (joint sail_yaw)", "actuator 0 (rudder)", ...
  std::string Text() const;  // "mjWARN_BADQACC at dof 7 (joint sail_yaw), 1 time: bad qacc: ..."
};

// "mjWARN_BADQACC" (or "mjtWarning 12" for a type this MuJoCo does not have)
std::string WarningName(int type);
// what the warning means and what MuJoCo did about it
std::string WarningMeaning(int type);
// lastinfo in words for this warning type, with the joint or actuator name from m
std::string WarningSubject(const mjModel* m, int type, int info);
// the warning of this type and info in words
MujocoWarning DescribeWarning(const mjModel* m, int type, int info, int count);
// every warning raised in d (number > 0), in mjtWarning order
std::vector<MujocoWarning> RaisedWarnings(const mjModel* m, const mjData* d);

}  // namespace stratosat

#endif  // STRATOSAT_MUJOCO_WARNING_TEXT_H_
