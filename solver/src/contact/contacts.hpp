#pragma once
// Every contact of a deck as one participant of the cycle: sliding
// interfaces (penalty, at t_n) and ties (constraints after the velocity
// update, or penalty springs in the offset form), in deck order.
//
// Birth and death (card 2 BT/DT): during dynamic relaxation an interface is
// active from |BT| to |DT| unless DT < 0 (then it is off for the whole
// relaxation); after a relaxation a negative BT no longer delays it, and a
// positive BT and |DT| apply as given.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "contact/contact_definition.hpp"
#include "contact/edge_contact.hpp"
#include "contact/penalty_contact.hpp"
#include "contact/tied_contact.hpp"
#include "model/model.hpp"
#include "model/participant.hpp"
#include "model/sets.hpp"
#include "rigkit/solver/run.hpp"

namespace rigkit::solver {

class Contacts : public Participant {
 public:
  // nullptr when the deck has no contact the run takes part in. Throws
  // DeckError for refused field values, undefined sides and impossible ties.
  // `rigid_body` is the rigid body of each node row (-1: none).
  static std::unique_ptr<Contacts> build(const Deck& deck, Model& model, const SetIndex& sets,
                                         const std::vector<int32_t>& rigid_body, const std::vector<uint8_t>& prescribed,
                                         bool skip_sliding, std::vector<std::string>& approximations);

  void add_internal(const ForceStage& stage, NodalArrays& nodes) override;
  void add_step_forces(NodalArrays& nodes, double dt_next) override;
  void transfer_forces(NodalArrays& nodes) override;
  void constrain_velocities(NodalArrays& nodes, double dt_next) override;
  void add_energies(Energies& e) const override;
  std::vector<uint32_t> driven_nodes() const override;
  // The constraint ties' slaves on segments wholly on one rigid body, which
  // that body must take as its own nodes: (node row, body index).
  std::vector<std::pair<uint32_t, int32_t>> for_rigid_bodies() const;
  // The shares of tied slaves' masses the ties moved onto rigid bodies' nodes.
  std::vector<MassForBody> masses_for_rigid_bodies() const;
  // The impulses start again with the transient (the settle's velocities are not kept either).
  void restart_clock() override;

  size_t size() const { return interfaces_.size(); }
  // The force the master side exerts on the slave side (this cycle), and the
  // interface's energy so far.
  int64_t id(size_t i) const { return interfaces_[i].def.id; }
  const double* force(size_t i) const { return interfaces_[i].force; }
  const double* impulse(size_t i) const { return interfaces_[i].impulse; }
  // Where the force acts now: the mean of the touching slave nodes'
  // positions weighted by their force magnitudes (NaN when nothing touches,
  // and for ties and transducers). A tyre's is its contact patch. Computed
  // when asked (the recorder's samples), not every cycle.
  std::array<double, 3> centre(size_t i, const NodalArrays& nodes) const;
  double energy(size_t i) const { return interfaces_[i].energy; }
  // What each interface did, for the run report.
  std::vector<ContactSummary> summaries(const Model& model) const;

 private:
  struct Interface {
    ContactDefinition def;
    std::vector<std::unique_ptr<PenaltyPass>> passes;  // one, or two for a two-way contact
    std::unique_ptr<EdgePass> edges;                   // _GENERAL: beams and free shell edges
    int64_t beams = 0;
    int64_t initial_edge_overlaps = 0;
    double largest_initial_edge_overlap = 0;
    std::unique_ptr<TiedInterface> tie;
    InitialPenetrations initial;
    std::vector<uint8_t> in_slave, in_master;  // force transducer: its sides' nodes (per node row)
    double force[3] = {0, 0, 0};
    double impulse[3] = {0, 0, 0};  // sum of force x (dt_prev + dt_next) / 2 over the cycles
    double energy = 0, peak_energy = 0, lowest_energy = 0;
    int64_t active_cycles = 0;
    double seconds = 0;  // wall time in this interface's stages
  };
  bool active(const ContactDefinition& c, Phase phase, double t) const;
  void measure(Interface& transducer) const;
  std::vector<Interface> interfaces_;
  bool relaxation_seen_ = false;
  double dt_prev_ = 0, dt_avg_ = 0;  // this cycle's interval, for the impulses
};

}  // namespace rigkit::solver
