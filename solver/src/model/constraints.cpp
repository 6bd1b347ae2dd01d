#include "model/constraints.hpp"

#include <cmath>
#include <fmt/format.h>

#include "curve/curve_table.hpp"
#include "model/deck_records.hpp"
#include "rigkit/core/records.hpp"

namespace rigkit::solver {

namespace {

// Node rows a record names: one node, a node set, or every node of a part.
std::vector<uint32_t> record_nodes(const Deck& deck, const Model& model, const SetIndex& sets, const Record& r,
                                   std::vector<Diagnostic>& problems) {
  std::vector<uint32_t> rows;
  const Keyword& kw = r.keyword();
  auto add = [&](int64_t id, const char* field) {
    if (auto row = model.resolved.nodes.find(id)) rows.push_back(*row);
    else problems.push_back({Severity::Error, "dangling-reference", r.where(field), fmt::format("node {} is not defined", id)});
  };
  if (has_option(kw, "SET")) {
    const int64_t sid = effective_id(deck, r, "nsid", "set_node");
    // A set's IDs that name no node are skipped: _GENERATE ranges span gaps
    // in the numbering (listed IDs that dangle are rigkit check's to report).
    if (const auto* m = sets.node_set(sid))
      for (int64_t id : *m) {
        if (auto row = model.resolved.nodes.find(id)) rows.push_back(*row);
      }
    else
      problems.push_back({Severity::Error, "dangling-reference", r.where("nsid"), fmt::format("node set {} is not defined", sid)});
  } else if (has_option(kw, "RIGID")) {
    const int64_t pid = effective_id(deck, r, "pid", "part");
    const int pi = model.part_index(pid);
    if (pi < 0) {
      problems.push_back({Severity::Error, "dangling-reference", r.where("pid"), fmt::format("part {} is not defined", pid)});
    } else if (model.parts[size_t(pi)].rigid) {
      problems.push_back({Severity::Error, "unsupported", r.where("pid"),
                          fmt::format("prescribed motion of the rigid body of part {} is not supported yet", pid)});
    } else {
      for (uint32_t i = 0; i < model.node_parts.size(); ++i)
        for (int64_t p : model.node_parts[i])
          if (p == pid) rows.push_back(i);
    }
  } else {
    add(effective_id(deck, r, "nid", "node"), "nid");
  }
  return rows;
}

// *NODE TC / RC code (0 free, 1 x, 2 y, 3 z, 4 x+y, 5 y+z, 6 z+x, 7 all)
// as a mask of global axes, bits 0-2; -1 for a code outside 0..7.
int node_code_axes(int code) {
  static constexpr int kAxes[8] = {0, 1, 2, 4, 3, 6, 5, 7};
  return code >= 0 && code <= 7 ? kAxes[code] : -1;
}

bool keeps_axes(const Mat3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (r != c && m(r, c) != 0) return false;
  return true;
}

// The constraint codes of the *NODE cards, as SPCs in global axes. A file
// whose *INCLUDE_TRANSFORM turns the axes would need the codes in its own
// frame; partial codes there are refused rather than applied on the wrong axes.
void add_node_codes(const Deck& deck, const Model& model, std::vector<Diagnostic>& problems,
                    std::vector<std::pair<uint32_t, uint8_t>>& out) {
  const NodeTable& table = deck.nodes();
  if (table.tc.size() != model.nodes.size() || table.rc.size() != model.nodes.size()) return;
  std::vector<uint8_t> axes_kept(table.size(), 1);
  for (const RowBlock& block : table.blocks)
    if (block.file < model.resolved.frames.size() && !keeps_axes(model.resolved.frames[block.file].to_root.linear))
      for (uint32_t row = block.begin; row < block.end && row < table.size(); ++row) axes_kept[row] = 0;
  for (uint32_t row = 0; row < table.size(); ++row) {
    const int tc = table.tc[row], rc = table.rc[row];
    if (tc == 0 && rc == 0) continue;
    const int t = node_code_axes(tc), r = node_code_axes(rc);
    if (t < 0 || r < 0) {
      problems.push_back({Severity::Error, "bad-value", row_location(deck, TableKind::Node, row, t < 0 ? "tc" : "rc"),
                          fmt::format("node {}: {} = {} is not a constraint code (0..7)", table.id[row],
                                      t < 0 ? "TC" : "RC", t < 0 ? tc : rc)});
      continue;
    }
    if (!axes_kept[row] && ((t != 0 && t != 7) || (r != 0 && r != 7))) {
      problems.push_back({Severity::Error, "unsupported", row_location(deck, TableKind::Node, row, "tc"),
                          fmt::format("node {}: TC/RC constrain single axes in a file whose *INCLUDE_TRANSFORM "
                                      "rotates them; only 0 and 7 are supported there", table.id[row])});
      continue;
    }
    out.emplace_back(row, uint8_t(t | (r << 3)));
  }
}

}  // namespace

Constraints Constraints::build(const Deck& deck, const Model& model, const SetIndex& sets, const CurveTable& curves) {
  Constraints c;
  c.prescribed_.assign(model.nodes.size(), 0);
  std::vector<Diagnostic> problems;
  std::vector<std::pair<uint32_t, uint8_t>> node_codes;
  add_node_codes(deck, model, problems, node_codes);
  for (const auto& [row, mask] : node_codes) c.spc_.push_back({row, mask});
  for (const Record& r : records_with_base(deck, "BOUNDARY_SPC")) {
    uint8_t mask = 0;
    const char* dofs[6] = {"dofx", "dofy", "dofz", "dofrx", "dofry", "dofrz"};
    for (int k = 0; k < 6; ++k)
      if (r.integer(dofs[k], 0) != 0) mask |= uint8_t(1u << k);
    for (uint32_t row : record_nodes(deck, model, sets, r, problems)) {
      c.spc_.push_back({row, mask});
    }
  }
  c.fixed_.assign(model.nodes.size(), 0);
  for (const Spc& spc : c.spc_) c.fixed_[spc.node] |= spc.mask;
  for (const Record& r : records_with_base(deck, "BOUNDARY_PRESCRIBED_MOTION")) {
    Motion m{};
    m.dir = int(std::abs(r.integer("dof", 0))) - 1;
    if (m.dir >= 8 && m.dir <= 10) {
      m.axis = m.dir - 8;
      m.dir = 0;
      m.centre[0] = r.real("offset1", 0.0);
      m.centre[1] = r.real("offset2", 0.0);
    }
    m.vad = int(r.integer("vad", 0));
    m.sf = r.real("sf", 1.0);
    m.birth = r.real("birth", 0.0);
    m.death = r.is_blank("death") || r.real("death", 0) <= 0 ? 1e28 : r.real("death", 1e28);
    const double time_dim = m.vad == 0 ? 1 : m.vad == 1 ? 2 : 0;
    try {
      m.curve = curve_ref(deck, curves, effective_id(deck, r, "lcid", "curve"), r.where("lcid"), 0, 1, time_dim);
    } catch (const DeckError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
      continue;
    }
    if (has_option(r.keyword(), "RIGID")) {
      const int pi = model.part_index(effective_id(deck, r, "pid", "part"));
      if (pi >= 0 && model.parts[size_t(pi)].rigid) {
        // A *MAT_RIGID part: its body takes the motion (bind_rigid_bodies).
        if (m.vad == 1) {
          problems.push_back({Severity::Error, "unsupported", r.where("vad"),
                              "prescribed acceleration (VAD 1) of a rigid body is not supported (VAD 0 and 2 are)"});
          continue;
        }
        c.rigid_motion_.push_back({m, model.parts[size_t(pi)].id, r.where("pid")});
        continue;
      }
    }
    if (m.axis >= 0 && has_option(r.keyword(), "RIGID")) {
      problems.push_back({Severity::Error, "unsupported", r.where("dof"),
                          "DOF 9-11 (turning about an axis) are not supported for a rigid body (LS-DYNA does not apply them to one either)"});
      continue;
    }
    for (uint32_t row : record_nodes(deck, model, sets, r, problems)) {
      m.node = row;
      if (m.axis >= 0) {
        m.start = c.turn_started_.size();
        c.turn_started_.push_back(0);
        for (int d = 0; d < 3; ++d) c.turn_start_.push_back(0.0);
        if (m.birth > 0 && m.vad == 2) c.delayed_turns_ = true;
      }
      c.motion_.push_back(m);
      c.prescribed_[row] = 1;
    }
  }
  if (!problems.empty()) throw DeckError(std::move(problems));
  return c;
}

void Constraints::bind_rigid_bodies(RigidBodies& bodies, const Model& model) {
  std::vector<Diagnostic> problems;
  for (RigidMotion& rm : rigid_motion_) {
    // The part's body is the one holding its nodes (merged parts share their lead's body).
    uint32_t first = UINT32_MAX;
    for (uint32_t i = 0; i < model.node_parts.size() && first == UINT32_MAX; ++i)
      for (int64_t p : model.node_parts[i])
        if (p == rm.part) first = i;
    for (size_t b = 0; b < bodies.size() && rm.body < 0 && first != UINT32_MAX; ++b)
      for (uint32_t row : bodies.body(b).nodes)
        if (row == first) rm.body = int(b);
    if (rm.body < 0) {
      problems.push_back({Severity::Error, "unsupported", rm.where,
                          fmt::format("prescribed motion of part {}: the part has no rigid body to move", rm.part)});
      continue;
    }
    rm.cg0 = bodies.body(size_t(rm.body)).cg[rm.motion.dir];
  }
  if (!problems.empty()) throw DeckError(std::move(problems));
  rigid_ = &bodies;
}

void Constraints::apply_spc(NodalArrays& nodes) const {
  for (const Spc& s : spc_) {
    for (int k = 0; k < 3; ++k)
      if (s.mask & (1u << k)) nodes.v[3 * size_t(s.node) + size_t(k)] = nodes.a[3 * size_t(s.node) + size_t(k)] = 0;
    for (int k = 0; k < 3; ++k)
      if (s.mask & (1u << (k + 3))) nodes.omega[3 * size_t(s.node) + size_t(k)] = 0;
  }
}

double Constraints::apply(Phase phase, double t, double dt_avg, double dt_next, NodalArrays& nodes) const {
  double work = 0;
  apply_spc(nodes);
  for (const Motion& m : motion_) {
    if (!m.curve.acts_in(phase) || t < m.birth || t > m.death) continue;
    if (m.axis >= 0) {
      apply_turn(m, t, dt_avg, dt_next, nodes, work);
      continue;
    }
    const size_t i = 3 * size_t(m.node) + size_t(m.dir);
    double& v = nodes.v[i];
    const double v_free = v;
    if (m.vad == 0) {
      v = m.sf * m.curve.at(t + 0.5 * dt_next);  // the half-step velocity the curve gives
    } else if (m.vad == 1) {
      // The acceleration replaces the one the forces gave over the same interval.
      const double v_old = v - nodes.a[i] * dt_avg;
      v = v_old + m.sf * m.curve.at(t) * dt_avg;
    } else {
      // Displacement: the velocity that lands on the curve's value at the end of the step.
      const double u_next = m.sf * m.curve.at(t + dt_next);
      v = dt_next > 0 ? (u_next - (nodes.x[i] - nodes.x0[i])) / dt_next : v;
    }
    // Reaction force that made the difference, and its work over the step;
    // the acceleration the node really had.
    if (dt_avg > 0) {
      work += nodes.mass[m.node] * (v - v_free) / dt_avg * v * dt_next;
      nodes.a[i] += (v - v_free) / dt_avg;
    }
  }
  if (rigid_) work += apply_rigid(phase, t, dt_avg, dt_next, nodes);
  return work;
}

// DOF 9-11: the two in-plane components (p, q) of the node, with (axis, p,
// q) right-handed, land where the turn puts them at the end of the step:
// the initial position turned by the curve's angle (VAD 2), or the present
// one turned by omega dt (VAD 0). Radius kept, the axial component free.
void Constraints::apply_turn(const Motion& m, double t, double dt_avg, double dt_next, NodalArrays& nodes, double& work) const {
  const int p = (m.axis + 1) % 3, q = (m.axis + 2) % 3;
  const size_t base = 3 * size_t(m.node);
  double* start = &turn_start_[3 * m.start];
  if (!turn_started_[m.start]) {
    turn_started_[m.start] = 1;
    const double* at_start = m.birth > 0 ? &nodes.x[base] : &nodes.x0[base];
    for (int d = 0; d < 3; ++d) start[d] = at_start[d];
  }
  const double* from = m.vad == 2 ? start : &nodes.x[base];
  const double angle = m.vad == 2 ? m.sf * m.curve.at(t + dt_next - m.birth) : m.sf * m.curve.at(t + 0.5 * dt_next) * dt_next;
  const double c = std::cos(angle), s = std::sin(angle);
  const double rp = from[p] - m.centre[0], rq = from[q] - m.centre[1];
  const double target[2] = {m.centre[0] + c * rp - s * rq, m.centre[1] + s * rp + c * rq};
  const int dirs[2] = {p, q};
  for (int k = 0; k < 2; ++k) {
    const size_t i = base + size_t(dirs[k]);
    double& v = nodes.v[i];
    const double v_free = v;
    if (dt_next > 0) v = (target[k] - nodes.x[i]) / dt_next;
    if (dt_avg > 0) {
      work += nodes.mass[m.node] * (v - v_free) / dt_avg * v * dt_next;
      nodes.a[i] += (v - v_free) / dt_avg;
    }
  }
}

// The rigid bodies were already advanced by the forces (RigidBodies::update
// runs before the constraints): the prescribed velocity replaces the one they
// gave over the same step, and the body is moved to match.
double Constraints::apply_rigid(Phase phase, double t, double dt_avg, double dt_next, NodalArrays& nodes) const {
  double work = 0;
  for (const RigidMotion& rm : rigid_motion_) {
    const Motion& m = rm.motion;
    if (!m.curve.acts_in(phase) || t < m.birth || t > m.death || rm.body < 0) continue;
    const RigidBodyState& body = rigid_->body(size_t(rm.body));
    double v = 0;
    if (m.vad == 0) {
      v = m.sf * m.curve.at(t + 0.5 * dt_next);
    } else {
      // Displacement of the CG: land on the curve at the end of the step,
      // from where the CG was before this step's drift.
      const double cg_now = body.cg[m.dir] - body.v[m.dir] * dt_next;
      v = dt_next > 0 ? (m.sf * m.curve.at(t + dt_next) - (cg_now - rm.cg0)) / dt_next : body.v[m.dir];
    }
    const double v_free = rigid_->set_velocity(nodes, size_t(rm.body), m.dir, v);
    if (dt_avg > 0) work += body.mass * (v - v_free) / dt_avg * v * dt_next;
  }
  return work;
}

}  // namespace rigkit::solver
