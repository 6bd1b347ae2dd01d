#include "model/recorder.hpp"

namespace rigkit::solver {

Recorder::Recorder(const Model& model, std::vector<uint32_t> history_rows, double interval)
    : m_(model), rows_(std::move(history_rows)), interval_(interval) {
  for (uint32_t r : rows_) {
    NodeHistory h;
    h.node_id = m_.resolved.nodes.id[r];
    nodes_.push_back(std::move(h));
  }
}

void Recorder::maybe_record(double t, const Simulation& sim, RigidWalls& walls, bool force) {
  if (!force && t < next_ * (1 - 1e-12)) return;
  if (t == last_) return;
  last_ = t;
  // Without an interval (a run limited by cycles only) every cycle is recorded.
  if (interval_ > 0)
    while (next_ <= t * (1 + 1e-12)) next_ += interval_;
  const Energies& e = sim.energies();
  EnergySample s;
  s.time = t;
  s.kinetic = e.kinetic;
  s.internal = e.internal + e.joints;
  s.hourglass = e.hourglass;
  s.damping = e.damping;
  s.rigid_wall = e.rigid_wall;
  s.external_work = e.external_work;
  s.sliding = e.sliding;
  for (int d = 0; d < 3; ++d) s.momentum[d] = e.momentum[d];
  for (const ModelPart& p : m_.parts) s.added_mass += p.added_mass;
  s.part_kinetic = e.part_kinetic;
  s.part_internal = e.part_internal;
  s.part_hourglass = e.part_hourglass;
  energies_.push_back(std::move(s));
  const NodalArrays& na = m_.nodes;
  const auto& vm = sim.mean_velocity();
  for (size_t k = 0; k < rows_.size(); ++k) {
    const size_t i = 3 * size_t(rows_[k]);
    NodeHistory& h = nodes_[k];
    h.time.push_back(t);
    h.x.push_back(sim.position(rows_[k], 0));
    h.y.push_back(sim.position(rows_[k], 1));
    h.z.push_back(sim.position(rows_[k], 2));
    h.vx.push_back(vm[i]);
    h.vy.push_back(vm[i + 1]);
    h.vz.push_back(vm[i + 2]);
    h.ax.push_back(na.a[i]);
    h.ay.push_back(na.a[i + 1]);
    h.az.push_back(na.a[i + 2]);
  }
  auto& ws = walls.walls();
  if (walls_.size() != ws.size()) {
    walls_.assign(ws.size(), {});
    for (size_t w = 0; w < ws.size(); ++w) walls_[w].id = ws[w].id;
  }
  for (size_t i = 0; contacts_ && i < contacts_->size(); ++i) {
    ContactForceHistory& h = contact_forces_[i];
    h.time.push_back(t);
    h.fx.push_back(contacts_->force(i)[0]);
    h.fy.push_back(contacts_->force(i)[1]);
    h.fz.push_back(contacts_->force(i)[2]);
    h.energy.push_back(contacts_->energy(i));
    h.impulse_x.push_back(contacts_->impulse(i)[0]);
    h.impulse_y.push_back(contacts_->impulse(i)[1]);
    h.impulse_z.push_back(contacts_->impulse(i)[2]);
    const std::array<double, 3> at = contacts_->centre(i, na);
    h.cx.push_back(at[0]);
    h.cy.push_back(at[1]);
    h.cz.push_back(at[2]);
  }
  for (size_t w = 0; w < ws.size(); ++w) {
    walls_[w].time.push_back(t);
    walls_[w].normal_force.push_back(ws[w].normal_force);
    walls_[w].fx.push_back(ws[w].force[0]);
    walls_[w].fy.push_back(ws[w].force[1]);
    walls_[w].fz.push_back(ws[w].force[2]);
  }
}

void Recorder::watch(const Contacts* contacts) {
  contacts_ = contacts;
  contact_forces_.clear();
  if (!contacts) return;
  for (size_t i = 0; i < contacts->size(); ++i) {
    ContactForceHistory h;
    h.id = contacts->id(i);
    contact_forces_.push_back(std::move(h));
  }
}

void Recorder::move_into(RunResult& r) {
  r.contact_forces = std::move(contact_forces_);
  r.energies = std::move(energies_);
  r.nodes = std::move(nodes_);
  r.rigid_walls = std::move(walls_);
}

}  // namespace rigkit::solver
