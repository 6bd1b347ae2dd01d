#pragma once
// External loads: *LOAD_BODY_X/Y/Z (optionally limited by *LOAD_BODY_PARTS)
// and *LOAD_NODE_POINT / _SET. A curve's SIDR decides when it acts: 0 in the
// transient, 1 in dynamic relaxation, 2 in both; a body load's LCIDDR, when
// given, replaces LCID during relaxation.
#include <cstdint>
#include <optional>
#include <vector>

#include "model/model.hpp"
#include "model/sets.hpp"

namespace rigkit::solver {

class CurveTable;
struct Curve;

enum class Phase : uint8_t { Relaxation, Transient };

struct CurveRef {
  const Curve* curve = nullptr;
  double time_factor = 1, value_factor = 1;  // include unit factors into main-file units
  int sidr = 0;
  double at(double t) const;
  bool acts_in(Phase p) const { return p == Phase::Relaxation ? (sidr == 1 || sidr == 2) : (sidr == 0 || sidr == 2); }
};

class Loads {
 public:
  static Loads build(const Deck& deck, const Model& model, const SetIndex& sets, const CurveTable& curves);
  // Adds the loads acting in `phase` at time t to f (3 per node).
  void add(Phase phase, double t, const NodalArrays& nodes, double* f) const;
  // Rigid bodies take body loads whole, on their own mass at their CG (a
  // body whose mass is given by *PART_INERTIA would otherwise be loaded by
  // its nodes' masses): their nodes are left out of add().
  void leave_out_rigid_nodes(const std::vector<uint8_t>& rigid_slave) { rigid_slave_ = rigid_slave; }
  // The mass constraint ties moved onto each node from their slaves (1 per
  // node): a tied slave is loaded on its own mass and the tie carries that
  // force to its segment, so loading the moved mass too would count it twice.
  void leave_out_tied_mass(std::vector<double> tied_in) { tied_in_ = std::move(tied_in); }
  // The base acceleration of the body loads at t (force = -m a), and
  // whether they act on node `row` (all nodes, or *LOAD_BODY_PARTS's).
  void body_acceleration(Phase phase, double t, double a[3]) const;
  bool body_load_on(uint32_t row) const { return row < body_nodes_.size() && body_nodes_[row]; }
  // Whether some load acts during dynamic relaxation (SIDR 1 or 2, LCIDDR, or a ramp).
  bool any_in_relaxation() const;
  // Body loads with no relaxation curve (SIDR 0, no LCIDDR) act during
  // relaxation too, brought in linearly from 0 at t = 0 to their transient
  // value at t = 0 over `duration`, then held (gravity-init's ramp for decks
  // that settle under a transient-only gravity curve).
  void ramp_in_relaxation(double duration) { ramp_ = duration; }
  // Whether some body load is ramped that way.
  bool ramped_in_relaxation() const;

 private:
  struct Body {
    int dir = 0;
    CurveRef transient, relaxation;  // relaxation.curve == nullptr: none
    double sf = 1;
  };
  struct NodeLoad {
    uint32_t node = 0;
    int dir = 0;
    CurveRef curve;
    double sf = 1;
  };
  std::optional<double> body_value(const Body& b, Phase phase, double t) const;
  std::vector<Body> body_;
  double ramp_ = 0;  // ramp_in_relaxation's duration; 0: no ramp
  std::vector<uint8_t> body_nodes_;  // 1 per node: body loads act on it (all, or *LOAD_BODY_PARTS)
  std::vector<uint8_t> rigid_slave_; // 1 per node of a rigid body (loaded through the body); empty: none
  std::vector<double> tied_in_;      // leave_out_tied_mass's; empty: none
  std::vector<NodeLoad> node_;
};

// The curve `lcid` of record field `field`, with the unit factors of its
// file: abscissa in time, ordinate of dimension mass^m length^l time^-t.
CurveRef curve_ref(const Deck& deck, const CurveTable& curves, int64_t lcid, const Location& who, double mass_dim,
                   double length_dim, double time_dim);

}  // namespace rigkit::solver
