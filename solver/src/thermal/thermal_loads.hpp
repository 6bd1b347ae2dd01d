#pragma once
// *LOAD_THERMAL_VARIABLE: prescribed nodal temperatures for thermal stress
// (no heat conduction). For each record,
//   nodes of NSID (all nodes when NSID = 0):  T = TB  + TS  LCID(t),
//   nodes of NSIDEX (exempted):               T = TBE + TSE LCIDE(t),
// later records overriding earlier ones at the nodes they share; nodes no
// record names stay at 0. In dynamic relaxation LCIDR / LCIDEDR replace
// LCID / LCIDE when given; otherwise the temperature is held at its value
// at time 0 of the transient (an assumption: the manual does not say what
// the transient curve does during relaxation).
//
// A settle that is all the run does (gravity-init) can instead follow the
// transient curve through its pseudo-time (follow_transient_while_settling),
// so that a pre-tension the transient would build in its first
// milliseconds (the reference model's U-bolt shrink) is in the settled
// state; restart_edits() then hold each group at its settled temperature.
//
// BOXID, and LCID = 0 with TS != 0 (what would multiply TS is not stated),
// are refused by the keyword support; FCTTEM of an include is not applied.
#include <cstdint>
#include <vector>

#include "model/loads.hpp"
#include "model/model.hpp"
#include "model/participant.hpp"
#include "model/sets.hpp"
#include "rigkit/solver/run.hpp"

namespace rigkit::solver {

class CurveTable;

class ThermalLoads : public Participant {
 public:
  // Throws DeckError for undefined sets, nodes or curves.
  static ThermalLoads build(const Deck& deck, const Model& model, const SetIndex& sets, const CurveTable& curves);
  bool empty() const { return loads_.empty(); }
  // Hands the temperature array to every block that receives temperatures
  // (it must outlive the run). Throws DeckError for a part with a
  // temperature-dependent material whose block cannot receive them.
  void attach(Model& model) const;
  // Nodal temperatures at time t of `phase` (1 per node row).
  void update(Phase phase, double t);
  // The cycle: temperatures at t_n before the element forces read them.
  void before_forces(Phase phase, double t) override { update(phase, t); }
  const std::vector<double>& temperatures() const { return temperature_; }
  void follow_transient_while_settling(bool on) { follow_transient_ = on; }
  // What a restart deck needs to start at the temperatures of (phase, t):
  // TS = 0 and TB = the temperature (TSE, TBE for the exempted nodes) of
  // every record, so that no temperature change, and no thermal strain,
  // comes on top of the stresses dynain.k gives back.
  std::vector<FieldEdit> restart_edits(Phase phase, double t) const;

 private:
  struct Group {
    std::vector<uint32_t> rows;
    double scale = 0, base = 0;
    CurveRef curve, relaxation;  // relaxation.curve == nullptr: hold the transient's t = 0 value
  };
  struct Load {
    Group main, exempt;
    KeywordRef keyword;  // the record, for restart_edits()
    uint32_t first_card = 0;
  };
  double value(const Group& g, Phase phase, double t) const;
  bool follow_transient_ = false;
  std::vector<Load> loads_;
  std::vector<double> temperature_;
};

}  // namespace rigkit::solver
