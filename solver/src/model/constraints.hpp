#pragma once
// Kinematic conditions applied to the half-step velocities after the
// force update: *BOUNDARY_SPC_NODE / _SET (fixed DOFs) and
// *BOUNDARY_PRESCRIBED_MOTION_NODE / _SET / _RIGID (VAD 0 velocity,
// 1 acceleration, 2 displacement). DOF 9, 10, 11 on nodes: the node turns
// about an axis parallel to x, y or z through (OFFSET1, OFFSET2) of the
// (y, z), (z, x) or (x, y) plane, by the angle (VAD 2) or at the angular
// velocity (VAD 0) the curve gives, right-handed, without radial motion.
// With a BIRTH time a VAD 2 turn starts from where the node is at BIRTH and
// reads its curve at t - BIRTH (declared in the run report: the corpus's
// folding box turns later panels with the curve of the first ones). The reaction of a prescribed motion does
// work on the model; it is returned so the run counts it as external work.
#include <cstdint>
#include <vector>

#include "model/loads.hpp"
#include "rigkit/solver/rigid_bodies.hpp"

namespace rigkit::solver {

class Constraints {
 public:
  static Constraints build(const Deck& deck, const Model& model, const SetIndex& sets, const CurveTable& curves);

  // v holds the velocities at t + dt/2 computed from the forces; dt_avg is
  // the interval the accelerations were applied over, dt_next the step the
  // positions will take. Returns the work the prescribed reactions do over
  // the coming step.
  double apply(Phase phase, double t, double dt_avg, double dt_next, NodalArrays& nodes) const;
  // *BOUNDARY_PRESCRIBED_MOTION_RIGID on *MAT_RIGID parts moves their bodies:
  // call once the bodies exist (before the first cycle). Throws DeckError
  // when a part has no body.
  void bind_rigid_bodies(RigidBodies& bodies, const Model& model);
  bool has_rigid_motion() const { return !rigid_motion_.empty(); }
  // Fixed DOFs again (after the rigid wall changed velocities).
  void apply_spc(NodalArrays& nodes) const;
  bool empty() const { return spc_.empty() && motion_.empty(); }
  // Each node's fixed DOFs (*BOUNDARY_SPC, node codes): bits 0-2
  // translations, 3-5 rotations. A DOF fixed this way needs no mass.
  const std::vector<uint8_t>& fixed_dofs() const { return fixed_; }
  // All three translations of node `row` fixed (it carries no load to its supports).
  bool translations_fixed(size_t row) const { return row < fixed_.size() && (fixed_[row] & 7) == 7; }
  // Nodes with prescribed motion (the rigid wall leaves them alone).
  const std::vector<uint8_t>& prescribed_nodes() const { return prescribed_; }
  // Some DOF 9-11 turn (VAD 2) has a BIRTH time (read as said above).
  bool has_delayed_turns() const { return delayed_turns_; }

 private:
  struct Spc {
    uint32_t node;
    uint8_t mask;  // bits 0-2 translations, 3-5 rotations
  };
  struct Motion {
    uint32_t node;
    int dir;
    int vad;
    CurveRef curve;
    double sf, birth, death;
    int axis = -1;             // DOF 9-11: the axis turned about (0 x, 1 y, 2 z); -1 a translation
    double centre[2] = {0, 0};  // OFFSET1, OFFSET2: the axis's point in its plane
    size_t start = 0;           // DOF 9-11: index into turn_start_ (the node's place when the turn begins)
  };
  // Where each turned node was when its turn began (x0 without a BIRTH).
  mutable std::vector<double> turn_start_;
  mutable std::vector<uint8_t> turn_started_;
  bool delayed_turns_ = false;
  void apply_turn(const Motion& m, double t, double dt_avg, double dt_next, NodalArrays& nodes, double& work) const;
  std::vector<Spc> spc_;
  std::vector<uint8_t> fixed_;
  std::vector<Motion> motion_;
  struct RigidMotion {
    Motion motion;      // node unused
    int64_t part = 0;
    Location where;
    int body = -1;      // index into the bound RigidBodies
    double cg0 = 0;     // the body's CG coordinate along dir at the start (VAD 2)
  };
  std::vector<RigidMotion> rigid_motion_;
  double apply_rigid(Phase phase, double t, double dt_avg, double dt_next, NodalArrays& nodes) const;
  RigidBodies* rigid_ = nullptr;
  std::vector<uint8_t> prescribed_;
};

}  // namespace rigkit::solver
