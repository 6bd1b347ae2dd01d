#pragma once
// Discrete springs and dampers: the *ELEMENT_DISCRETE elements of one part
// with its *SECTION_DISCRETE and a spring/damper material (S01, S02, S04,
// S06, S07; see discrete_law.hpp). Elements are massless, as in LS-DYNA:
// their nodes need mass from other elements or *ELEMENT_MASS.
//
// Wiring (model): the block reads its material from the deck itself, so
// BlockInput::material may be null for discrete parts. Its stable time step
// needs the nodal masses after lumping, which NodalState does not carry:
// once all masses are lumped, call
//   if (auto* d = dynamic_cast<DiscreteBlock*>(block.get()))
//     d->use_nodal_masses(nodes.mass.data(), nodes.rotary.data());
// and call it again if those arrays are ever reallocated. Until then the
// block uses the arrays add_lumped_mass() was given (model.cpp passes the
// same ones), and without either it reports no time-step limit.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rigkit/core/deck.hpp"
#include "rigkit/solver/element_block.hpp"
#include "rigkit/solver/rigid_bodies.hpp"

namespace rigkit::solver {

class CurveTable;

class DiscreteBlock : public ElementBlock {
 public:
  // Translational masses (1 per node) and rotary inertias (1 per node, may
  // be null for translational springs); read at every stable_time_steps().
  virtual void use_nodal_masses(const double* mass, const double* rotary_inertia) = 0;
  // A rigid body's slave node moves with the body: the body's mass as the
  // spring sees it at that node (1 / m = 1 / M + w . J^-1 w, w = r x n, the
  // lever of the spring's axis n about the CG; for rotational springs the
  // smallest principal inertia) replaces the node's own, which is often zero
  // (CNRB nodes). The body is shared by the `ends_on_body[b]` discrete element
  // ends on it (springs in parallel on one mass), so each end gets that
  // share: the element-by-element step then stays stable for the body.
  // `body_of_node`: each node row's body (-1 none).
  virtual void use_rigid_body_masses(const RigidBodies& bodies, const double* x, const std::vector<int32_t>& body_of_node,
                                     const std::vector<int32_t>& ends_on_body) = 0;
  // A node whose translations (rotations, for DRO = 1) are all fixed needs
  // no mass: it does not move, and the element's step is set by its other end.
  // The block keeps a reference: `fixed_dofs` must outlive it.
  virtual void use_fixed_nodes(const std::vector<uint8_t>& fixed_dofs) = 0;

  // An element end with nothing to move it: no mass (or, DRO = 1, no rotary
  // inertia), so the element's stable step is 0 and the node cannot be integrated.
  struct MasslessEnd {
    int64_t element_id = 0;
    uint32_t node_row = 0;
    bool rotary = false;
  };
  // Every such end, with the masses given so far (use_nodal_masses, use_rigid_body_masses).
  virtual std::vector<MasslessEnd> massless_ends() const = 0;

  // What a restart deck needs for element i to start with the force it has
  // now: *ELEMENT_DISCRETE OFFSET set to its present deflection (the
  // element's length then counts from the present shape). `lost` names
  // the state an offset cannot carry (empty when it carries all): an S06
  // unloading branch or hardening, an S07 Maxwell branch not yet relaxed.
  struct Restart {
    int64_t element_id = 0;
    KeywordRef keyword;          // the *ELEMENT_DISCRETE record holding the element
    uint32_t first_card = 0;
    double offset = 0, force = 0;
    std::string lost;
  };
  virtual std::vector<Restart> restart_state() const = 0;
};

// Throws DeckError for forms that are not run: VID orientations, _LCO
// offset curves, clearance CL, deflection limits CDL/TDL, other materials.
std::unique_ptr<ElementBlock> make_discrete_block(const BlockInput& in, const Deck& deck, int64_t effective_section_id,
                                                  const CurveTable& curves);

}  // namespace rigkit::solver
