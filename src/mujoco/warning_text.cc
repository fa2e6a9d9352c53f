#include "mujoco/warning_text.h"

namespace stratosat {

namespace {

// mju_isBad: NaN, or a magnitude above mjMAXVAL (1e10)
const char* kBad = "NaN, infinite or larger than 1e10 in magnitude";

// "dof 7 (joint sail_yaw)": an index of `kind` and the name of joint `joint` (when it has one)
std::string WithJoint(const mjModel* m, const std::string& kind, int index, int joint) {
  std::string s = kind + " " + std::to_string(index);
  const char* name = joint >= 0 ? mj_id2name(m, mjOBJ_JOINT, joint) : nullptr;
  if (name && *name) s += std::string(" (joint ") + name + ")";
  return s;
}

}  // namespace

std::string WarningName(int type) {
  switch (type) {
    case mjWARN_INERTIA:
      return "mjWARN_INERTIA";
    case mjWARN_CONTACTFULL:
      return "mjWARN_CONTACTFULL";
    case mjWARN_CNSTRFULL:
      return "mjWARN_CNSTRFULL";
    case mjWARN_VGEOMFULL:
      return "mjWARN_VGEOMFULL";
    case mjWARN_BADQPOS:
      return "mjWARN_BADQPOS";
    case mjWARN_BADQVEL:
      return "mjWARN_BADQVEL";
    case mjWARN_BADQACC:
      return "mjWARN_BADQACC";
    case mjWARN_BADCTRL:
      return "mjWARN_BADCTRL";
    default:
      return "mjtWarning " + std::to_string(type);
  }
}

std::string WarningMeaning(int type) {
  const std::string reset =
      "; MuJoCo reset the simulation to the model's initial state (mj_resetData), so the state it "
      "holds now is not the simulation's";
  switch (type) {
    case mjWARN_INERTIA:
      return "(near) singular inertia matrix: the mass matrix is not positive definite at that dof "
             "(check the masses, inertias and armature)";
    case mjWARN_CONTACTFULL:
      return "the contact buffer is full: contacts beyond it were dropped";
    case mjWARN_CNSTRFULL:
      return "the constraint buffer is full: constraints beyond it were dropped";
    case mjWARN_VGEOMFULL:
      return "the visual geom buffer is full: geoms beyond it are not drawn";
    case mjWARN_BADQPOS:
      return std::string("bad qpos: a position was ") + kBad + reset;
    case mjWARN_BADQVEL:
      return std::string("bad qvel: a velocity was ") + kBad + reset;
    case mjWARN_BADQACC:
      return std::string("bad qacc: the accelerations were ") + kBad +
             " (the loads or the mass matrix made them so)" + reset;
    case mjWARN_BADCTRL:
      return std::string("bad ctrl: a control was ") + kBad +
             "; MuJoCo applied zero to every actuator instead";
    default:
      return "a warning this program does not know";
  }
}

std::string WarningSubject(const mjModel* m, int type, int info) {
  switch (type) {
    case mjWARN_INERTIA:
    case mjWARN_BADQVEL:
    case mjWARN_BADQACC:  // info: a dof
      return WithJoint(m, "dof", info, info >= 0 && info < m->nv ? m->dof_jntid[info] : -1);
    case mjWARN_BADQPOS: {  // info: a qpos index, inside the last joint starting at or before it
      int joint = -1;
      for (int j = 0; j < m->njnt; ++j) {
        if (m->jnt_qposadr[j] <= info) joint = j;
      }
      return WithJoint(m, "qpos", info, info >= 0 && info < m->nq ? joint : -1);
    }
    case mjWARN_BADCTRL: {  // info: an actuator
      std::string s = "actuator " + std::to_string(info);
      const char* name = info >= 0 && info < m->nu ? mj_id2name(m, mjOBJ_ACTUATOR, info) : nullptr;
      if (name && *name) s += std::string(" (") + name + ")";
      return s;
    }
    default:  // the buffer full warnings: info is the buffer's size
      return "buffer size " + std::to_string(info);
  }
}

std::string MujocoWarning::Text() const {
  return name + " at " + subject + ", " + std::to_string(count) +
         (count == 1 ? " time: " : " times: ") + meaning;
}

MujocoWarning DescribeWarning(const mjModel* m, int type, int info, int count) {
  MujocoWarning w;
  w.type = type;
  w.name = WarningName(type);
  w.meaning = WarningMeaning(type);
  w.count = count;
  w.lastinfo = info;
  w.subject = WarningSubject(m, type, info);
  return w;
}

std::vector<MujocoWarning> RaisedWarnings(const mjModel* m, const mjData* d) {
  std::vector<MujocoWarning> out;
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d->warning[w].number > 0) {
      out.push_back(DescribeWarning(m, w, d->warning[w].lastinfo, d->warning[w].number));
    }
  }
  return out;
}

}  // namespace stratosat
