#include "contact/contacts.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <tuple>
#include <fmt/format.h>

#include "model/simulation.hpp"

namespace rigkit::solver {

namespace {

// Adds the wall time of its scope to a total (the run report's contact timings).
class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

std::unique_ptr<Contacts> Contacts::build(const Deck& deck, Model& model, const SetIndex& sets,
                                          const std::vector<int32_t>& rigid_body, const std::vector<uint8_t>& prescribed,
                                          bool skip_sliding, std::vector<std::string>& approximations) {
  ContactDefinitions defs = read_contacts(deck, skip_sliding);
  if (defs.contacts.empty()) return nullptr;
  auto out = std::unique_ptr<Contacts>(new Contacts());
  std::vector<Diagnostic> problems;
  const std::vector<int64_t>& ids = model.resolved.nodes.id;
  std::vector<uint8_t> movable(model.nodes.size(), 1), rigid_slave(model.nodes.size(), 0);
  for (size_t i = 0; i < movable.size(); ++i) {
    rigid_slave[i] = rigid_body[i] >= 0;
    movable[i] = !rigid_slave[i] && !prescribed[i];
  }
  std::vector<uint8_t> tied(model.nodes.size(), 0);
  // Ties first: their slaves are placed on their segments before any
  // sliding contact looks for initial penetrations.
  std::vector<ContactDefinition> order;
  for (auto& c : defs.contacts)
    if (c.tied()) order.push_back(c);
  for (auto& c : defs.contacts)
    if (!c.tied()) order.push_back(c);
  out->interfaces_.reserve(order.size());
  for (ContactDefinition& c : order) {
    Interface f;
    f.def = std::move(c);
    out->interfaces_.push_back(std::move(f));
    Interface& it = out->interfaces_.back();
    const ContactDefinition& d = it.def;
    try {
      if (d.transducer()) {
        it.in_slave.assign(model.nodes.size(), 0);
        for (uint32_t r : side_node_rows(deck, model, sets, d, defs.controls, d.slave)) it.in_slave[r] = 1;
        if (d.has_master) {
          it.in_master.assign(model.nodes.size(), 0);
          for (uint32_t r : side_node_rows(deck, model, sets, d, defs.controls, d.master)) it.in_master[r] = 1;
        }
        continue;
      }
      ContactSides sides = build_sides(deck, model, sets, d, defs.controls);
      if (d.tied()) {
        it.tie = std::make_unique<TiedInterface>(d, std::move(sides), model.nodes, rigid_body, ids);
        std::vector<uint32_t> taken = it.tie->driven_nodes();
        for (const auto& [r, body] : it.tie->for_rigid_bodies()) taken.push_back(r);
        for (uint32_t r : taken) {
          if (tied[r])
            problems.push_back({Severity::Error, "unsupported", d.slave.where,
                                fmt::format("contact {} ({}): node {} is already tied by another contact; a node can be "
                                            "tied once", d.id, d.title, ids[r])});
          tied[r] = 1;
        }
        if (it.tie->report().tied == 0)
          problems.push_back({Severity::Error, "bad-input", d.slave.where,
                              fmt::format("contact {} ({}): no slave node lies within the tie tolerance of a master segment",
                                          d.id, d.title)});
        continue;
      }
      if (sides.master.size_count() > 0)
        it.passes.push_back(std::make_unique<PenaltyPass>(d, std::move(sides.master), std::move(sides.slave), d.single_surface()));
      if (d.kind == ContactKind::General && sides.edges.size() > 0) {
        it.beams = sides.beams;
        it.edges = std::make_unique<EdgePass>(d, std::move(sides.edges));
        it.edges->skip_same_rigid_body(rigid_body);
        std::tie(it.initial_edge_overlaps, it.largest_initial_edge_overlap) = it.edges->initial_check(model.nodes.x.data());
      }
      if (d.two_way())
        it.passes.push_back(std::make_unique<PenaltyPass>(d, std::move(sides.slave_segments), std::move(sides.master_nodes), false));
      for (auto& p : it.passes) {
        p->skip_same_rigid_body(rigid_body);
        const InitialPenetrations ip = p->initial_check(model.nodes, movable, ids);
        it.initial.count += ip.count;
        it.initial.moved += ip.moved;
        if (ip.largest > it.initial.largest) {
          it.initial.largest = ip.largest;
          it.initial.largest_node = ip.largest_node;
        }
      }
    } catch (const DeckError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!problems.empty()) throw DeckError(std::move(problems));

  // What the run does differently from LS-DYNA, once per run.
  bool any_sliding = false, any_offset_tie = false, any_single = false, any_soft = false, any_plain_spotweld = false;
  bool any_general = false, any_part_friction = false;
  for (const Interface& f : out->interfaces_) {
    any_plain_spotweld |= f.def.kind == ContactKind::Spotweld && f.def.keyword.find("WITH_TORSION") == std::string::npos;
    any_sliding |= !f.def.tied();
    any_offset_tie |= f.def.tied() && f.def.tie == TieForm::ConstrainedOffset;
    any_single |= f.def.single_surface();
    any_general |= f.def.kind == ContactKind::General;
    any_part_friction |= f.def.part_friction;
    any_soft |= f.def.soft == 1;
  }
  if (any_sliding)
    approximations.push_back(
        std::string(any_general ? "contact: node-to-segment penalty, and edge to edge only in _GENERAL (beams and free shell "
                                  "edges), so elsewhere an edge can pass through an edge, and anywhere the middle of a beam or a "
                                  "free edge through a segment larger than the nodes around it, without a force"
                                : "contact: node-to-segment penalty only (no segment-to-segment or edge-to-edge check), so an "
                                  "edge can pass through an edge or a segment larger than the nodes around it without a force") +
        "; a node is let go past the depth limit (the far face of a shell's contact thickness, or half a solid face's size "
        "beyond it)");
  if (any_general)
    approximations.push_back(
        "_AUTOMATIC_GENERAL: a beam's contact radius is that of a circle of its section's area (OPTT on *PART_CONTACT gives "
        "the diameter instead), its stiffness SLSFAC SFS K A / L; edge-to-edge friction has no stick spring (it only "
        "opposes the sliding velocity, at most mu f_n); edges that overlap at the start are tracked, as IGNORE tracks "
        "nodes; discrete beams (ELFORM 6) are left out, spot-weld beams (ELFORM 9) too unless CPARM8 = 2");
  if (any_part_friction)
    approximations.push_back(
        "contact FS = -1: a pair's friction is its master segment's part's (*PART_CONTACT); the slave's part is not consulted");
  if (any_single)
    approximations.push_back(
        "single-surface contact: a node is not checked against the segments that share a node with the segments "
        "around it (its own neighbourhood), which also hides a fold tighter than two elements");
  if (any_soft)
    approximations.push_back("contact SOFT = 1: the stiffness uses the last time step, not the initial one (DTSTIF)");
  if (std::any_of(out->interfaces_.begin(), out->interfaces_.end(), [](const Interface& f) { return f.def.tiebreak != 0; }))
    approximations.push_back(
        "tiebreak OPTION 1: a stuck node is held by a spring of the contact's penalty stiffness in every direction, capped "
        "at 0.05 m / dt^2 (m the smaller of node and segment mass: the SOFT 1 stiffness) for the step's stability; a node in contact at the "
        "start is one within 1.05 x the contact distance plus 0.1 % of the segment's size");
  if (any_plain_spotweld)
    approximations.push_back(
        "*CONTACT_SPOTWELD: the weld's rotation about the shell normal is tied too, as _WITH_TORSION ties it (LS-DYNA "
        "leaves torsion free without that option)");
  if (any_offset_tie)
    approximations.push_back(
        "tied contact _CONSTRAINED_OFFSET: the offset is a fixed vector in global axes; it does not turn with the segment");
  for (const Interface& f : out->interfaces_) {
    if (f.tie && f.tie->ties_rotations() && f.tie->rotation_ties() < f.tie->report().tied)
      approximations.push_back(fmt::format(
          "contact {} ({}): {} of {} tied nodes have their translations tied only (the node or its segment's nodes have "
          "no rotations)", f.def.id, f.def.title, f.tie->report().tied - f.tie->rotation_ties(), f.tie->report().tied));
    if (f.tie && f.tie->report().untied > 0) {
      std::string list;
      for (int64_t n : f.tie->report().untied_nodes) list += (list.empty() ? "" : ", ") + std::to_string(n);
      approximations.push_back(fmt::format(
          "contact {} ({}): {} of {} slave nodes are not tied (no master segment within the tie tolerance), e.g. node {}",
          f.def.id, f.def.title, f.tie->report().untied, f.tie->report().untied + f.tie->report().tied, list));
    }
    if (f.initial_edge_overlaps > 0)
      approximations.push_back(fmt::format("contact {} ({}): {} edge pairs overlap at the start, the largest by {:.4g}; tracked",
                                           f.def.id, f.def.title, f.initial_edge_overlaps, f.largest_initial_edge_overlap));
    if (f.initial.count > 0)
      approximations.push_back(fmt::format(
          "contact {} ({}): {} initial penetrations, the largest {:.4g} at node {}; {}", f.def.id, f.def.title,
          f.initial.count, f.initial.largest, f.initial.largest_node,
          f.def.ignore == 0 ? fmt::format("{} nodes moved out (IGNORE 0), the others (on rigid bodies or prescribed) tracked", f.initial.moved)
                            : "tracked (IGNORE 1/2): only deeper penetration pushes back"));
  }
  return out;
}

bool Contacts::active(const ContactDefinition& c, Phase phase, double t) const {
  if (phase == Phase::Relaxation) return !c.death_in_relaxation_only && t >= c.birth && t <= c.death;
  const double birth = c.birth_in_relaxation && relaxation_seen_ ? 0.0 : c.birth;
  return t >= birth && t <= c.death;
}

void Contacts::add_internal(const ForceStage& stage, NodalArrays& nodes) {
  if (stage.phase == Phase::Relaxation) relaxation_seen_ = true;
  dt_prev_ = stage.dt_prev;
  for (Interface& f : interfaces_) {
    if (f.def.transducer()) continue;  // measured below, once every contact has its forces
    const Stopwatch watch(f.seconds);
    const bool on = active(f.def, stage.phase, stage.t);
    f.force[0] = f.force[1] = f.force[2] = 0;
    if (f.tie) {
      if (f.tie->constraint()) continue;
      if (on) f.tie->add_spring_forces(nodes);
      f.energy -= f.tie->work(stage.dx_prev);
      f.tie->commit_forces();
      if (on)
        for (int d = 0; d < 3; ++d) f.force[d] = f.tie->resultant()[d];
    } else {
      for (auto& p : f.passes) {
        if (on) p->add_forces(stage, nodes);
        else p->clear_forces();
        f.energy -= p->work(stage.dx_prev);
        p->commit_forces();
        // The second pass of a two-way contact pushes the master nodes: its
        // force on the slave side is minus its slave resultant.
        const double sign = &p == &f.passes.front() ? 1.0 : -1.0;
        for (int d = 0; d < 3; ++d) f.force[d] += sign * p->resultant()[d];
      }
      if (f.edges) {
        if (on) f.edges->add_forces(stage, nodes);
        else f.edges->clear_forces();
        f.energy -= f.edges->work(stage.dx_prev);
        f.edges->commit_forces();
        for (int d = 0; d < 3; ++d) f.force[d] += f.edges->resultant()[d];
      }
    }
    if (on) ++f.active_cycles;
    f.peak_energy = std::max(f.peak_energy, f.energy);
    f.lowest_energy = std::min(f.lowest_energy, f.energy);
  }
  for (Interface& f : interfaces_)
    if (f.def.transducer()) {
      const Stopwatch watch(f.seconds);
      f.force[0] = f.force[1] = f.force[2] = 0;
      if (active(f.def, stage.phase, stage.t)) {
        measure(f);
        ++f.active_cycles;
      }
    }
}

namespace {

// The force on the touching slave nodes of a pass, summed by group_of(slave
// row), each with where it acts: the mean of the nodes' positions weighted
// by their force magnitudes.
template <class GroupOf>
std::vector<ContactPartLoad> touch_loads(const PenaltyPass& pass, const std::vector<double>& x, GroupOf group_of) {
  std::vector<ContactPartLoad> out;
  std::vector<double> weight;
  for (const PenaltyPass::Touch& touch : pass.touches()) {
    const int64_t group = group_of(touch.slave);
    auto it = std::find_if(out.begin(), out.end(), [&](const ContactPartLoad& p) { return p.part_id == group; });
    if (it == out.end()) {
      out.push_back({group, {0, 0, 0}, {0, 0, 0}});
      weight.push_back(0);
      it = out.end() - 1;
    }
    const double w = std::sqrt(touch.f[0] * touch.f[0] + touch.f[1] * touch.f[1] + touch.f[2] * touch.f[2]);
    weight[size_t(it - out.begin())] += w;
    for (int d = 0; d < 3; ++d) {
      it->force[d] += touch.f[d];
      it->at[d] += w * x[3 * size_t(touch.slave) + size_t(d)];
    }
  }
  for (size_t k = 0; k < out.size(); ++k)
    for (int d = 0; d < 3; ++d)
      out[k].at[d] = weight[k] > 0 ? out[k].at[d] / weight[k] : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace

std::array<double, 3> Contacts::centre(size_t i, const NodalArrays& nodes) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const Interface& f = interfaces_[i];
  if (f.passes.empty()) return {nan, nan, nan};
  const auto all = touch_loads(*f.passes.front(), nodes.x, [](uint32_t) { return int64_t(0); });
  if (all.empty()) return {nan, nan, nan};
  return {all[0].at[0], all[0].at[1], all[0].at[2]};
}

// A force transducer's force: what the other penalty contacts exert on its
// slave side's nodes, from segments of its master side (from anywhere when
// it has none). A pair with both ends in the slave side (and no master
// side) adds its force and its reaction, so forces inside the side cancel.
void Contacts::measure(Interface& t) const {
  auto all_in = [](const std::vector<uint8_t>& side, const uint32_t* seg) {
    return side[seg[0]] && side[seg[1]] && side[seg[2]] && side[seg[3]];
  };
  for (const Interface& f : interfaces_)
    for (const auto& p : f.passes)
      for (const PenaltyPass::Touch& touch : p->touches()) {
        const uint32_t* seg = p->segment_nodes(touch.segment);
        double sign = 0;
        if (t.in_master.empty()) {
          sign = (t.in_slave[touch.slave] ? 1.0 : 0.0) - (all_in(t.in_slave, seg) ? 1.0 : 0.0);
        } else {
          if (t.in_slave[touch.slave] && all_in(t.in_master, seg)) sign += 1;
          if (t.in_master[touch.slave] && all_in(t.in_slave, seg)) sign -= 1;
        }
        for (int d = 0; d < 3; ++d) t.force[d] += sign * touch.f[d];
      }
}

// The force of this cycle acts between the half steps around t_n.
void Contacts::add_step_forces(NodalArrays& /*nodes*/, double dt_next) {
  dt_avg_ = dt_prev_ > 0 ? 0.5 * (dt_prev_ + dt_next) : 0.5 * dt_next;
  for (Interface& f : interfaces_)
    if (!(f.tie && f.tie->constraint()))
      for (int d = 0; d < 3; ++d) f.impulse[d] += f.force[d] * dt_avg_;
}

void Contacts::transfer_forces(NodalArrays& nodes) {
  for (Interface& f : interfaces_) {
    if (!f.tie || !f.tie->constraint()) continue;
    const Stopwatch watch(f.seconds);
    f.tie->transfer_forces(nodes);
    for (int d = 0; d < 3; ++d) {
      f.force[d] = f.tie->resultant()[d];
      f.impulse[d] += f.force[d] * dt_avg_;
    }
  }
}

void Contacts::constrain_velocities(NodalArrays& nodes, double /*dt_next*/) {
  for (Interface& f : interfaces_)
    if (f.tie) {
      const Stopwatch watch(f.seconds);
      f.tie->constrain_velocities(nodes);
    }
}

void Contacts::add_energies(Energies& e) const {
  e.sliding = 0;
  e.interface_sliding.resize(interfaces_.size());
  for (size_t i = 0; i < interfaces_.size(); ++i) {
    e.interface_sliding[i] = interfaces_[i].energy;
    e.sliding += interfaces_[i].energy;
  }
}

void Contacts::restart_clock() {
  for (Interface& f : interfaces_) f.impulse[0] = f.impulse[1] = f.impulse[2] = 0;
  dt_prev_ = 0;
}

std::vector<uint32_t> Contacts::driven_nodes() const {
  std::vector<uint32_t> out;
  for (const Interface& f : interfaces_)
    if (f.tie) {
      auto d = f.tie->driven_nodes();
      out.insert(out.end(), d.begin(), d.end());
    }
  return out;
}

std::vector<std::pair<uint32_t, int32_t>> Contacts::for_rigid_bodies() const {
  std::vector<std::pair<uint32_t, int32_t>> out;
  for (const Interface& f : interfaces_)
    if (f.tie) out.insert(out.end(), f.tie->for_rigid_bodies().begin(), f.tie->for_rigid_bodies().end());
  return out;
}

std::vector<MassForBody> Contacts::masses_for_rigid_bodies() const {
  std::vector<MassForBody> out;
  for (const Interface& f : interfaces_)
    if (f.tie) out.insert(out.end(), f.tie->masses_for_rigid_bodies().begin(), f.tie->masses_for_rigid_bodies().end());
  return out;
}

std::vector<ContactSummary> Contacts::summaries(const Model& model) const {
  std::vector<ContactSummary> out;
  for (const Interface& f : interfaces_) {
    ContactSummary s;
    s.id = f.def.id;
    s.title = f.def.title;
    s.keyword = f.def.keyword;
    s.active_cycles = f.active_cycles;
    s.peak_energy = f.peak_energy;
    s.seconds = f.seconds;
    s.lowest_energy = f.lowest_energy;
    if (f.tie) {
      s.form = f.tie->constraint() ? "tie (constraint)" : "tie (penalty offset)";
      s.tied = f.tie->report().tied;
      s.untied = f.tie->report().untied;
      s.slave_nodes = s.tied + s.untied;
      s.largest_tie_projection = f.tie->report().largest_projection;
    } else if (f.def.transducer()) {
      s.form = "force transducer";
      for (uint8_t x : f.in_slave) s.slave_nodes += x;
    } else {
      s.form = f.passes.size() == 2 ? "penalty (two-way)" : f.edges ? "penalty (nodes to segments, edges to edges)" : "penalty";
      for (const auto& p : f.passes) {
        s.slave_nodes += int64_t(p->slaves());
        s.master_segments += int64_t(p->segments());
        s.sorts += p->sorts();
        s.soft_stiffness_ratio = std::max(s.soft_stiffness_ratio, p->largest_soft_stiffness_ratio());
        s.stuck += p->stuck();
        s.search_seconds += p->search_seconds();
      }
      if (f.edges) {
        s.edges = int64_t(f.edges->size());
        s.beams = f.beams;
        s.sorts += f.edges->sorts();
        s.search_seconds += f.edges->search_seconds();
        s.initial_edge_overlaps = f.initial_edge_overlaps;
      }
      // By part: a node's first part (a tyre's nodes belong to the tyre alone).
      if (!f.passes.empty())
        s.part_loads = touch_loads(*f.passes.front(), model.nodes.x, [&](uint32_t row) {
          const auto& parts = model.node_parts[row];
          return parts.empty() ? int64_t(0) : parts.front();
        });
      s.initial_penetrations = f.initial.count;
      s.nodes_moved = f.initial.moved;
      s.largest_initial_penetration = f.initial.largest;
      s.largest_initial_penetration_node = f.initial.largest_node;
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace rigkit::solver
