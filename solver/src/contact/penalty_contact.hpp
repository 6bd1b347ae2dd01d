#pragma once
// Sliding contact by penalty, node to segment (LS-DYNA Theory Manual,
// contact chapter; Hallquist, Goudreau & Benson 1985; the rounded edges of
// Belytschko & Neal's pinball idea for the automatic types).
//
// Each cycle, at x^n, every slave node finds its closest candidate segment.
// It touches when its distance is below the contact distance (the two
// half-thicknesses): the penetration p gives a normal force k p along the
// contact normal, with k the smaller of the node's and the segment's
// stiffness (PENOPT 1; SOFT 1 raises it to 0.5 SOFSCL m / dt^2 with m the
// smaller nodal mass and dt the last step).
//   - Automatic types and shells: both sides of a segment touch. Inside the
//     segment the normal is the segment's, on the side the node came from
//     (remembered while it stays in contact, so a node pushed past the mid
//     surface is still pushed back); beyond a free edge the normal points
//     from the closest edge point to the node (a rounded edge).
//   - Solid faces and non-automatic types: one side, the segment's outward
//     normal; a node behind the face deeper than the depth limit is let go.
// Friction (Theory Manual): mu = FD + (FS - FD) exp(-DC |v_t|), an elastic
// stick spring of the same stiffness, capped at mu f_n and at VC times the
// segment's area; VDC adds normal viscous damping at VDC % of critical.
// The slave node gets the force, the segment's nodes minus it by the
// projection weights. The interface's energy is minus the work its forces do
// (trapezoid rule on each step, as external work), so it holds the penalty
// springs' energy plus what friction and damping dissipated.
#include <cstdint>
#include <string>
#include <vector>

#include "contact/bucket_search.hpp"
#include "contact/contact_definition.hpp"
#include "contact/contact_surface.hpp"
#include "contact/nodal_forces.hpp"
#include "model/participant.hpp"

namespace rigkit::solver {

struct InitialPenetrations {
  int64_t count = 0;
  double largest = 0;
  int64_t largest_node = 0;  // node ID
  int64_t moved = 0;         // nodes moved out (IGNORE 0); the others are tracked
};

// One direction of a contact: slave nodes against master segments.
class PenaltyPass {
 public:
  PenaltyPass(const ContactDefinition& c, MasterSegments master, SlaveNodes slave, bool single_surface);
  // A node and a segment of one rigid body cannot push each other (the
  // forces would cancel inside the body): such pairs are not checked.
  void skip_same_rigid_body(const std::vector<int32_t>& body_of_node);
  // At the initial coordinates: IGNORE 0 moves penetrating slave nodes out
  // (where `movable` allows), otherwise their penetration is tracked.
  InitialPenetrations initial_check(NodalArrays& nodes, const std::vector<uint8_t>& movable,
                                    const std::vector<int64_t>& node_ids);
  // Forces at t_n into nodes.f (serial scatter in slave order: deterministic).
  void add_forces(const ForceStage& stage, NodalArrays& nodes);
  // Work this pass's forces did over the last step, trapezoid rule.
  double work(const double* dx_prev) const;
  void commit_forces() { previous_.swap(current_); }
  // An inactive interface (birth/death): no force this cycle, nothing remembered.
  void clear_forces() {
    current_.clear();
    touches_.clear();
    resultant_[0] = resultant_[1] = resultant_[2] = 0;
    std::fill(side_.begin(), side_.end(), int8_t(0));
    std::fill(segment_.begin(), segment_.end(), -1);
    std::fill(tangential_.begin(), tangential_.end(), 0.0);
  }
  const double* resultant() const { return resultant_; }
  // This cycle's forces pair by pair: the force on slave node `slave` from
  // segment `segment` (force transducers sort them by side).
  struct Touch {
    uint32_t slave, segment;
    double f[3];
  };
  const std::vector<Touch>& touches() const { return touches_; }
  const uint32_t* segment_nodes(uint32_t k) const { return &master_.nodes[4 * size_t(k)]; }
  int64_t sorts() const { return search_.sorts(); }
  size_t slaves() const { return slave_.rows.size(); }
  size_t segments() const { return master_.size_count(); }
  int64_t stuck() const { return stuck_count_; }
  double search_seconds() const { return search_seconds_; }
  double largest_soft_stiffness_ratio() const { return soft_ratio_; }

 private:
  struct Hit {
    int32_t segment = -1;
    double penetration = 0;
    double normal[3] = {0, 0, 0};
    double weight[4] = {0, 0, 0, 0};
    int8_t side = 1;  // +1: the node is on the side the segment's normal points to
    bool over = false;  // over the segment (not at its rounded edge)
  };
  Hit closest(const double* x, const double* dx_prev, size_t i) const;
  // _TIEBREAK OPTION 1: the node holds its place on segment k (weights w,
  // normal offset gap along the segment's diagonal normal) from now on.
  void stick(size_t i, uint32_t k, const double* w, double gap);
  bool stick_at_start(const double* x, size_t i);
  double gap_along_diagonal_normal(const double* x, size_t i, uint32_t k, const double* w) const;
  void add_stuck_force(const double* x, size_t i, double k);
  void stick_on_contact(size_t i, const Hit& hit, const double* x);
  void hold_stuck(size_t i, NodalArrays& nodes, double dt);
  double pair_stiffness(size_t i, uint32_t k, double m_slave, double m_master, double dt, double& soft_ratio) const;
  bool respond(size_t i, const Hit& hit, const NodalArrays& nodes, double dt, double F[3], double& soft_ratio);
  void sort_if_needed(const double* x, double largest_step);
  void sort(const double* x);
  void release(size_t i);
  void list_within_reach();
  void drop_pairs_that_cannot_touch();
  double master_area(size_t k, const double* x) const;

  const ContactDefinition& c_;
  MasterSegments master_;
  SlaveNodes slave_;
  bool single_;
  std::vector<int32_t> slave_body_, segment_body_;  // rigid body (-1 none, or a segment of mixed nodes); empty: none
  std::vector<uint32_t> ring_offset_, ring_;  // single surface: nodes of the segments around each slave
  double margin_ = 0;
  BucketSearch search_;
  Candidates candidates_;
  // Per slave: side of the segment it touches (+1 / -1, 0 free), tangential
  // force, tracked initial penetration.
  std::vector<int8_t> side_;
  std::vector<int32_t> segment_;  // the segment it touched last cycle, -1 none
  std::vector<double> tangential_, initial_;
  std::vector<NodalForce> current_, previous_;
  std::vector<Touch> touches_;
  std::vector<Hit> hits_;
  struct SlaveForce {
    bool active = false;
    double f[3] = {0, 0, 0};
  };
  std::vector<uint32_t> within_reach_;  // slaves with candidates since the last sort (every slave for a tiebreak)
  std::vector<SlaveForce> forces_;      // this cycle's force on each of them (hits_ likewise)
  struct Stuck {
    int32_t segment = -1;
    double weight[4] = {0, 0, 0, 0};
    double gap = 0;
    double k = 0;  // the spring's stiffness, fixed at its first cycle (a stiffness that changed under load would break the energy)
  };
  std::vector<Stuck> stuck_;  // tiebreak: per slave (empty otherwise)
  int64_t stuck_count_ = 0;
  double search_seconds_ = 0;  // this cycle's closest segment of each slave (kept to avoid a per-cycle allocation)
  double resultant_[3] = {0, 0, 0};
  double soft_ratio_ = 0;  // largest SOFT 1 / SOFT 0 stiffness ratio seen
};

}  // namespace rigkit::solver
