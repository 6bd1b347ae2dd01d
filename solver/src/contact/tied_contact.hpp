#pragma once
// Tied contact (*CONTACT_TIED_NODES_TO_SURFACE, _SURFACE_TO_SURFACE,
// _SHELL_EDGE_TO_SURFACE and their offset forms).
//
// At the start every slave node is projected onto its closest master
// segment within the tie tolerance (the contact distance of the two
// thicknesses, and at least 5 % of the segment's size); nodes farther away
// stay free and are reported. From then on:
//   - constraint forms: the node keeps its place x_s = sum N_i x_i + d on
//     the segment (d = 0 without an offset: the node is moved onto the
//     segment at the start; _CONSTRAINED_OFFSET keeps the initial gap d as
//     a fixed vector in global axes, so it does not turn with the segment).
//     Its mass goes to the segment's nodes by the weights N_i, so do its
//     forces every cycle, and its velocity is sum N_i v_i.
//     _SHELL_EDGE_TO_SURFACE and *CONTACT_SPOTWELD tie the rotations too
//     where both sides have them: the slave's rotary inertia and moments go
//     to the segment's nodes by the same weights and its angular velocity is
//     sum N_i w_i (LS-DYNA's spot-weld beams carry shear and bending this
//     way); the other forms leave a slave's rotations its own.
//     The interface force is minus the sum of the forces moved from the
//     slaves to the segments (what the segments exert on the slaves, less
//     the slaves' own inertia).
//   - _OFFSET / _BEAM_OFFSET: a penalty spring (the sliding contacts'
//     stiffness) holds x_s at sum N_i x_i + d; its energy is the interface's.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "contact/contact_definition.hpp"
#include "contact/contact_surface.hpp"
#include "contact/nodal_forces.hpp"
#include "model/participant.hpp"

namespace rigkit::solver {

struct TieReport {
  int64_t tied = 0, untied = 0;
  double largest_projection = 0;  // distance a slave node was moved onto its segment
  std::vector<int64_t> untied_nodes;  // node IDs (the first few)
};

// Mass (or rotary inertia) a tie moved onto a master node of a rigid body.
struct MassForBody {
  int32_t body;
  uint32_t node;  // the master node's row: where the mass sits
  double mass;
  double rotary = 0;
};

class TiedInterface {
 public:
  // Projects the slaves at the current coordinates (moving them onto the
  // segment in the constraint form where `movable` allows) and moves their
  // masses to the masters. `rigid_body` is each node's rigid body (-1:
  // none). In the constraint forms a slave on a rigid body is refused
  // (DeckError); one tied to a segment wholly on one body is not tied but
  // handed to that body (for_rigid_bodies()), which moves it exactly as the
  // tie would; the share of a slave's mass moved onto a master node of a
  // rigid body is listed for that body to take (masses_for_rigid_bodies()).
  TiedInterface(const ContactDefinition& c, ContactSides sides, NodalArrays& nodes,
                const std::vector<int32_t>& rigid_body, const std::vector<int64_t>& node_ids);
  // The slaves handed to rigid bodies: (node row, body index).
  const std::vector<std::pair<uint32_t, int32_t>>& for_rigid_bodies() const { return for_bodies_; }
  const std::vector<MassForBody>& masses_for_rigid_bodies() const { return masses_for_bodies_; }
  const TieReport& report() const { return report_; }
  bool constraint() const { return c_.tie != TieForm::Offset; }
  // Constraint forms.
  void transfer_forces(NodalArrays& nodes);
  void constrain_velocities(NodalArrays& nodes) const;
  bool ties_rotations() const { return rotations_; }
  int64_t rotation_ties() const { return rotation_ties_; }
  std::vector<uint32_t> driven_nodes() const;
  // Offset form: penalty springs at t_n; work over the last step as in PenaltyPass.
  void add_spring_forces(NodalArrays& nodes);
  double work(const double* dx_prev) const;
  void commit_forces() { previous_.swap(current_); }
  const double* resultant() const { return resultant_; }

 private:
  struct Tie {
    uint32_t slave;
    uint32_t master[4];
    double weight[4];
    double offset[3];
    double stiffness;
    bool rotation = false;  // the slave's rotations follow the segment's nodes
  };
  void share_springs(const ContactSides& sides);
  const ContactDefinition& c_;
  std::vector<Tie> ties_;
  std::vector<uint32_t> slave_index_;  // each tie's slave, as an index of the slave side
  std::vector<std::pair<uint32_t, int32_t>> for_bodies_;
  std::vector<MassForBody> masses_for_bodies_;
  TieReport report_;
  std::vector<NodalForce> current_, previous_;
  double resultant_[3] = {0, 0, 0};
  bool rotations_ = false;
  int64_t rotation_ties_ = 0;
};

}  // namespace rigkit::solver
