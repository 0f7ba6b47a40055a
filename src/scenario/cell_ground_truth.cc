#include "scenario/cell_ground_truth.h"

#include <stdexcept>

namespace handjog::scenario {

CellGroundTruth::CellGroundTruth(const backend::SimBackend& sim) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  // the arm's joints by name
  for (int i = 0; i < kNumJoints; ++i) {
    const std::string name = JointName(i);
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw std::invalid_argument("the model has no joint " + name);
    Joint& joint = joints_[i];
    joint.id = j;
    joint.qpos = m->jnt_qposadr[j];
    joint.dof = m->jnt_dofadr[j];
    joint.lower = m->jnt_range[2 * j];
    joint.upper = m->jnt_range[2 * j + 1];
  }
  // the virtual walls, each where its geom is now
  for (int g = 0; g < m->ngeom; ++g) {
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string_view name = n ? n : "";
    if (!name.starts_with(kWallPrefix)) continue;
    Wall w;
    w.name = std::string(name.substr(kWallPrefix.size()));
    w.geom = g;
    w.point = {d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]};
    w.normal = {d->geom_xmat[9 * g + 2], d->geom_xmat[9 * g + 5], d->geom_xmat[9 * g + 8]};
    walls_.push_back(w);
  }
}

std::string CellGroundTruth::JointName(int i) { return "joint_" + std::to_string(i + 1); }

Vector6d CellGroundTruth::Positions(const mjData* d) const {
  Vector6d q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = d->qpos[joints_[i].qpos];
  return q;
}

Vector6d CellGroundTruth::Velocities(const mjData* d) const {
  Vector6d qd;
  for (int i = 0; i < kNumJoints; ++i) qd[i] = d->qvel[joints_[i].dof];
  return qd;
}

const CellGroundTruth::Wall* CellGroundTruth::FindWall(std::string_view name) const {
  for (const Wall& w : walls_)
    if (w.name == name) return &w;
  return nullptr;
}

bool CellGroundTruth::IsWallGeom(int geom) const {
  for (const Wall& w : walls_)
    if (w.geom == geom) return true;
  return false;
}

}  // namespace handjog::scenario
