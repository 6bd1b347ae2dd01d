#pragma once
// Rigid bodies: *MAT_RIGID parts (merged by *CONSTRAINED_RIGID_BODIES),
// *CONSTRAINED_NODAL_RIGID_BODY (with or without _INERTIA) and the nodes
// *CONSTRAINED_EXTRA_NODES add to them. Their nodes are slaves: the
// integrator does not move them; update() gathers their forces into the
// body's resultant, advances the body and places its nodes.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rigkit/core/deck.hpp"
#include "rigkit/core/resolve.hpp"
#include "rigkit/solver/nodal_arrays.hpp"

namespace rigkit::solver {

struct RigidBodyState {
  int64_t id = 0;               // part ID of the master part, or the CNRB's ID
  std::string what;             // "part 12 (MAT_RIGID)", "CNRB 7" for messages
  double mass = 0;
  double cg[3] = {0, 0, 0};
  double inertia[9] = {};       // about the CG, global axes, current orientation
  double v[3] = {0, 0, 0}, omega[3] = {0, 0, 0};
  std::vector<uint32_t> nodes;  // slave node rows
};

// A *PART_INERTIA or CNRB _INERTIA card's centre and tensor where the body
// has carried them since the start (global axes, main-file units): what a
// restart deck must give for the body to start where it is.
struct CarriedInertia {
  int64_t body_id = 0;
  KeywordRef keyword;
  uint32_t first_card = 0;
  bool cg_at_node = false;    // NODEID places the centre: it moves with the node
  bool local_axes = false;    // IRCS = 1: the tensor is in the card's axes, which turn
  double cg[3] = {0, 0, 0};
  double inertia[9] = {};     // about cg, global axes, turned with the body
  double x_axis[3] = {0, 0, 0}, in_plane[3] = {0, 0, 0};  // local_axes: turned with the body
};

// What a settle adds to the bodies' step, as to the nodes':
// mass-proportional damping c (central in time) and the relaxation's
// velocity factor, on the CG velocity and the angular momentum; and the
// inertia relief's acceleration, the same for every body (null: none).
struct RigidSettleStep {
  double c = 0;
  double velocity_factor = 1;
  double work = 0;  // out: what the damping took over the step
  const double* relief = nullptr;
};

class RigidBodies {
 public:
  // Every rigid body of the deck. `part_of_element_nodes` tells which parts
  // each node belongs to; node masses must already hold the element masses
  // (the body's mass is the sum of its nodes' masses unless *PART_INERTIA or
  // _INERTIA gives it).
  static RigidBodies build(const Deck& deck, const ResolvedModel& model, const NodalArrays& nodes,
                           const std::vector<std::vector<int64_t>>& node_parts);

  size_t size() const;
  const std::vector<uint8_t>& is_slave() const;  // 1 per node
  // Makes node `row` a slave of body i before the first step, its mass
  // (and rotary inertia) joining the body's mass, centre and inertia: a
  // constraint tie's slave on the body's segments. Call initialise() after.
  void adopt_node(size_t i, uint32_t row, const NodalArrays& nodes);
  // Adds a point mass m at p (global) to body i before the first step;
  // `loaded` false: the body loads (gravity) leave it out, since what it
  // stands for is loaded elsewhere (a tied slave's share of its mass).
  void add_point_mass(size_t i, const double p[3], double m, double rotary = 0, bool loaded = true);
  // Initial velocities of the bodies from their nodes' (after *INITIAL_VELOCITY*).
  void initialise(NodalArrays& nodes);
  // Every body at rest where it stands (kinetic damping); its nodes keep the
  // chord velocity of the step they took, which the elements on them need.
  void bring_to_rest();
  // Gather slave forces (nodes.f, nodes.moment) into the bodies, integrate
  // one step of length dt, apply MAT_RIGID constraint flags, and set slave
  // nodes' x, v (and omega) consistently. `base_acceleration` (3 values, or
  // null) loads each body marked by load_bodies() with -M a at its CG; the
  // work that load does over the step is returned.
  double update(NodalArrays& nodes, double dt, const double* base_acceleration = nullptr,
                RigidSettleStep* settle = nullptr);
  // The bodies the body loads act on (1 per body).
  void load_bodies(std::vector<uint8_t> loaded);
  // Prescribed motion of body i (*BOUNDARY_PRESCRIBED_MOTION_RIGID): after
  // update(), replaces the CG velocity component `axis` (0..2) of the step
  // update() just took by v, moving the body and its slave nodes to match.
  // Returns the velocity the forces had given (for the reaction's work).
  double set_velocity(NodalArrays& nodes, size_t i, int axis, double v);
  double kinetic_energy() const;  // translational + rotational
  // Every given centre and tensor, moved and turned as its body has been.
  std::vector<CarriedInertia> carried_inertias() const;
  const RigidBodyState& body(size_t i) const;
  bool translation_fixed(size_t i) const;  // MAT_RIGID's CON1 holds x, y and z
  bool translation_held(size_t i) const;   // it holds at least one of them

  RigidBodies();
  RigidBodies(RigidBodies&&) noexcept;
  RigidBodies& operator=(RigidBodies&&) noexcept;
  ~RigidBodies();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rigkit::solver
