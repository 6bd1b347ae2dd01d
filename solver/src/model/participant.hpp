#pragma once
// A participant of the cycle: anything besides the element blocks and the
// rigid bodies that adds forces, constrains velocities or holds energy
// (joints, airbags, thermal loads, sliding contact, tied contact).
//
// Simulation calls every participant at each stage of the cycle, in the
// order they were registered, and each stage is serial between stages, so a
// run gives the same bits on any thread count. The stages, in cycle order:
//   before_forces      at t_n, before the element forces (temperatures)
//   add_external       loads at t_n whose work is external work (airbag pressure)
//   add_internal       forces at t_n between parts of the model (contact
//                      penalties); their work is the participant's own energy
//   add_step_forces    forces that need the coming step (joint penalty springs)
//   transfer_forces    last: constraints that move forces and mass between
//                      nodes (a tied node's force to its master segment)
//   constrain_velocities  after the velocity update and the rigid bodies:
//                      velocities of the nodes the participant drives
#include <cstdint>
#include <limits>
#include <vector>

#include "model/loads.hpp"
#include "rigkit/solver/nodal_arrays.hpp"

namespace rigkit::solver {

struct Energies;

// What the internal-force stage may read: the state at t_n and the step
// just taken (dx_prev = x^n - x^{n-1}, so energy can be integrated by the
// trapezoid rule as external work is).
struct ForceStage {
  Phase phase = Phase::Transient;
  double t = 0;
  double dt_prev = 0;              // 0 before the first cycle of a phase
  const double* dx_prev = nullptr; // 3 per node
  // The largest nodal displacement over the last step (an upper bound: the
  // contact searches skip their exact motion check while the sum of these
  // since their last sort cannot have used up the margin).
  double largest_step = std::numeric_limits<double>::infinity();
};

class Participant {
 public:
  virtual ~Participant() = default;
  virtual void before_forces(Phase /*phase*/, double /*t*/) {}
  virtual void add_external(Phase /*phase*/, double /*t*/, const NodalArrays& /*nodes*/, double* /*fext*/) {}
  virtual void add_internal(const ForceStage& /*stage*/, NodalArrays& /*nodes*/) {}
  virtual void add_step_forces(NodalArrays& /*nodes*/, double /*dt_next*/) {}
  virtual void transfer_forces(NodalArrays& /*nodes*/) {}
  virtual void constrain_velocities(NodalArrays& /*nodes*/, double /*dt_next*/) {}
  // Adds what the participant holds or dissipated to the energy total.
  virtual void add_energies(Energies& /*e*/) const {}
  // Nodes (rows) whose velocity constrain_velocities() sets: the velocity
  // update skips them and their mass is counted at the nodes that carry it.
  virtual std::vector<uint32_t> driven_nodes() const { return {}; }
  // The transient starts after a settle: the clock restarts at 0 (what the
  // participant sums over time, such as an impulse, starts again).
  virtual void restart_clock() {}
};

}  // namespace rigkit::solver
