#pragma once
// What a run records at its history interval: energies (total and per
// part), node histories, rigid-wall forces.
#include <cstdint>
#include <vector>

#include "contact/contacts.hpp"
#include "model/rigid_wall.hpp"
#include "model/simulation.hpp"
#include "rigkit/solver/run.hpp"

namespace rigkit::solver {

class Recorder {
 public:
  Recorder(const Model& model, std::vector<uint32_t> history_rows, double interval);
  // Records when t has reached the next output time (or `force`).
  void maybe_record(double t, const Simulation& sim, RigidWalls& walls, bool force = false);
  void move_into(RunResult& r);
  // Contact forces and energies are recorded too (nullptr: none).
  void watch(const Contacts* contacts);

 private:
  const Model& m_;
  std::vector<uint32_t> rows_;
  double interval_, next_ = 0, last_ = -1;
  std::vector<EnergySample> energies_;
  std::vector<NodeHistory> nodes_;
  std::vector<RigidWallForce> walls_;
  const Contacts* contacts_ = nullptr;
  std::vector<ContactForceHistory> contact_forces_;
};

}  // namespace rigkit::solver
