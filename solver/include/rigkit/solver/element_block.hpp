#pragma once
// Element blocks: the elements of one part (one formulation, one section,
// one material), stored as structure-of-arrays and processed in ranges so
// that threads can take disjoint slices. A block never writes to nodal
// arrays while computing forces: it writes per-element nodal forces into
// `fe`, and the model gathers them node by node (deterministic, no atomics).
//
// Sign convention: fe holds the forces and moments the element exerts ON
// its nodes (minus the internal-force vector), 6 values per element node:
// fx fy fz mx my mz (moments zero for elements without rotations).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rigkit/solver/material.hpp"

namespace rigkit::solver {

// Views of the nodal state (3 values per node, global frame).
struct NodalState {
  const double* x = nullptr;      // current coordinates
  const double* v = nullptr;      // velocities at t + dt/2 (central difference)
  const double* omega = nullptr;  // angular velocities at t + dt/2 (nodes with rotational DOF)
  const double* x0 = nullptr;     // initial coordinates
  size_t nodes = 0;
};

// Energy increments of one force evaluation, summed by the caller.
struct BlockEnergy {
  double internal = 0;   // work of the stresses this step (sigma : d eps V)
  double hourglass = 0;  // work of the hourglass forces this step
};

// What the builder knows about a part when it makes its block.
struct BlockInput {
  int64_t part_id = 0;
  int elform = 0;
  std::shared_ptr<const Material> material;
  std::vector<int64_t> element_id;   // effective IDs, for messages
  std::vector<uint32_t> conn;        // node rows, nodes_per_element per element
  int nodes_per_element = 0;
  // Shells: thickness at the nodes (4 per element, from the element or the
  // section), through-thickness points (NIP), shear factor, non-structural mass per area.
  std::vector<double> thickness;
  int nip = 2;
  double shear_factor = 5.0 / 6.0;
  double marea = 0;
  // Beams: section properties from *SECTION_BEAM (area, Iss, Itt, J, SA),
  // the orientation node per element (row, or UINT32_MAX for the default).
  double area = 0, iss = 0, itt = 0, irr = 0, shear_area = 0;
  std::vector<uint32_t> orientation_node;
  // Hourglass control: IHQ (type) and QH (coefficient) in effect for the part.
  int hourglass_type = 1;
  double hourglass_coefficient = 0.1;
  // Bulk viscosity (*CONTROL_BULK_VISCOSITY Q1, Q2).
  double q1 = 1.5, q2 = 0.06;
  // Shells: *CONTROL_SHELL ISTUPD != 0 (thickness follows the membrane
  // strain); LS-DYNA's default ISTUPD = 0 keeps the thickness constant.
  bool thickness_update = false;
};

class ElementBlock {
 public:
  virtual ~ElementBlock() = default;
  virtual std::string formulation() const = 0;  // "Belytschko-Tsay shell (ELFORM 2)"
  virtual int64_t part_id() const = 0;
  virtual size_t size() const = 0;
  virtual int nodes_per_element() const = 0;
  virtual const uint32_t* connectivity() const = 0;  // node rows
  virtual bool has_rotations() const = 0;            // produces moments, needs omega
  virtual int64_t element_id(size_t i) const = 0;

  // Lumped translational mass and rotary inertia added to per-node arrays
  // (called once, one thread). rotary_inertia may be ignored by elements
  // without rotations.
  virtual void add_lumped_mass(const double* x0, double* mass, double* rotary_inertia) const = 0;
  // Stable time step of every element (before TSSFAC) with current geometry.
  virtual void stable_time_steps(const NodalState& s, double* dt) const = 0;
  // Forces of elements [begin, end) after the positions moved by dt:
  // updates the stresses and writes 6 * nodes_per_element() values per element
  // into fe (at offset element * 6 * nodes_per_element()).
  virtual void forces(const NodalState& s, double dt, size_t begin, size_t end, double* fe,
                      BlockEnergy& energy) = 0;
  // Initial stress (*INITIAL_STRESS_SHELL / _SOLID): the points of one
  // element that carry stress (0: the block takes no initial stress), and
  // the starting state of point `point` of element i from a Cauchy stress in
  // global axes (Voigt xx yy zz xy yz zx) and an effective plastic strain,
  // read at the initial geometry x0 (the block turns the stress into its own
  // frame). Called once, one thread, before the first cycle. Returns the
  // size of the stress the point cannot hold (a shell's through-thickness
  // normal stress, which plane stress sets to 0); 0 when it took all.
  virtual int stress_points() const { return 0; }
  virtual double set_initial_stress(size_t /*i*/, int /*point*/, const double /*global_stress*/[6],
                                    double /*plastic_strain*/, const double* /*x0*/) {
    throw std::logic_error(formulation() + " takes no initial stress");
  }
  // The state of point `point` of element i that a restart file
  // (*INITIAL_STRESS_* in dynain.k) carries: the Cauchy stress in global
  // axes at the current state s (Voigt xx yy zz xy yz zx), the effective
  // plastic strain, and for shells the point's place through the thickness
  // (zeta in [-1, 1]). False when the block keeps no such state or the
  // element has eroded. The inverse of the initial-stress setters.
  struct RestartPoint {
    double stress[6] = {0, 0, 0, 0, 0, 0};
    double plastic_strain = 0, zeta = 0;
  };
  virtual bool point_state(size_t /*i*/, int /*point*/, const NodalState& /*s*/, RestartPoint& /*out*/) const {
    return false;
  }
  // How many points point_state gives per element (0: none).
  virtual int restart_points() const { return stress_points(); }
  // History values per point beyond the effective plastic strain (back
  // stresses, damage): a restart file from point_state does not carry them.
  virtual int extra_history_values() const { return 0; }
  // Whether the block's hourglass control is a viscous form (IHQ 1-3),
  // which does not resist a sustained load: its modes creep in long settles.
  virtual bool viscous_hourglass() const { return false; }
  // Elements deleted by failure (1 = eroded); empty when the block never erodes.
  virtual const std::vector<uint8_t>& eroded() const { return no_erosion_; }
  // Bytes held per element (benchmarks report it).
  virtual size_t bytes() const = 0;

 private:
  std::vector<uint8_t> no_erosion_;
};

}  // namespace rigkit::solver
