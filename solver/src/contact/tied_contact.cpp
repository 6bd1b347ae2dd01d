#include "contact/tied_contact.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "contact/bucket_search.hpp"
#include "contact/segment_projection.hpp"

namespace rigkit::solver {

TiedInterface::TiedInterface(const ContactDefinition& c, ContactSides sides, NodalArrays& nodes,
                             const std::vector<int32_t>& rigid_body, const std::vector<int64_t>& node_ids)
    : c_(c) {
  const MasterSegments& m = sides.master;
  const SlaveNodes& s = sides.slave;
  rotations_ = c.kind == ContactKind::TiedShellEdgeToSurface || c.kind == ContactKind::Spotweld;
  double largest = 0;
  for (double z : m.size) largest = std::max(largest, z);
  BucketSearch search;
  Candidates cand;
  search.sort(nodes.x.data(), m, s, 0.05 * largest + 1e-12, cand);
  std::vector<Diagnostic> refused;
  for (size_t i = 0; i < s.rows.size(); ++i) {
    const uint32_t r = s.rows[i];
    if (rigid_body[r] >= 0 && constraint()) {
      refused.push_back({Severity::Error, "unsupported", c.slave.where,
                         fmt::format("contact {} ({}): slave node {} belongs to a rigid body; a rigid body cannot be a tied "
                                     "slave (join it to the other side with *CONSTRAINED_EXTRA_NODES or another constraint)",
                                     c.id, c.title, node_ids[r])});
      continue;
    }
    const double* p = &nodes.x[3 * size_t(r)];
    Projection hit;
    const int64_t seg = nearest_candidate(nodes.x.data(), m, cand, i, r, [&](uint32_t k) {
      return std::max(1.05 * (s.half_thickness[i] + m.half_thickness[k]), 0.05 * m.size[k]);
    }, hit);
    if (seg < 0) {
      ++report_.untied;
      if (report_.untied_nodes.size() < 10) report_.untied_nodes.push_back(node_ids[r]);
      continue;
    }
    Tie t;
    t.slave = r;
    int bodies = 0, deformable = 0;  // how the master nodes that carry weight are held
    int32_t body = -1;
    for (int a = 0; a < 4; ++a) {
      t.master[a] = m.nodes[4 * size_t(seg) + size_t(a)];
      t.weight[a] = hit.weight[a];
      if (t.weight[a] == 0) continue;
      const int32_t b = rigid_body[t.master[a]];
      if (b < 0) ++deformable;
      else if (b != body) body = b, ++bodies;
    }
    for (int d = 0; d < 3; ++d) t.offset[d] = p[d] - hit.point[d];
    t.stiffness = std::min(s.stiffness[i], m.stiffness[size_t(seg)]);
    if (c.tie == TieForm::Constraint) {
      // Onto the segment: the tie holds the node where the segment is.
      report_.largest_projection = std::max(report_.largest_projection, hit.distance);
      for (int d = 0; d < 3; ++d) {
        nodes.x[3 * size_t(r) + size_t(d)] = hit.point[d];
        nodes.x0[3 * size_t(r) + size_t(d)] = hit.point[d];
        t.offset[d] = 0;
      }
    }
    if (constraint() && bodies == 1 && deformable == 0) {
      // A segment on one body moves rigidly, so the slave does too: the body
      // takes it as one of its own nodes, mass and all.
      for_bodies_.emplace_back(r, body);
      ++report_.tied;
      continue;
    }
    if (constraint())
      for (int a = 0; a < 4; ++a) {
        const double share = t.weight[a] * nodes.mass[r];
        nodes.mass[t.master[a]] += share;
        // A master node on a rigid body moves with the body, whose mass,
        // centre and inertia (fixed before the contacts) must take the share.
        if (share > 0 && rigid_body[t.master[a]] >= 0)
          masses_for_bodies_.push_back({rigid_body[t.master[a]], t.master[a], share});
      }
    if (constraint() && rotations_ && !nodes.rotary.empty() && nodes.rotary[r] > 0) {
      bool masters_turn = true;
      for (int a = 0; a < 4; ++a) masters_turn &= t.weight[a] == 0 || nodes.rotary[t.master[a]] > 0;
      if (masters_turn) {
        t.rotation = true;
        ++rotation_ties_;
        for (int a = 0; a < 4; ++a) {
          nodes.rotary[t.master[a]] += t.weight[a] * nodes.rotary[r];
          if (t.weight[a] > 0 && rigid_body[t.master[a]] >= 0)
            masses_for_bodies_.push_back({rigid_body[t.master[a]], t.master[a], 0.0, t.weight[a] * nodes.rotary[r]});
        }
      }
    }
    ties_.push_back(t);
    slave_index_.push_back(uint32_t(i));
    ++report_.tied;
  }
  if (!refused.empty()) throw DeckError(std::move(refused));
  if (!constraint()) share_springs(sides);
}

// The offset forms' springs: the penalty stiffness times the node's share of
// the tied face (the slave segments all of whose nodes are tied; a node on
// none of them, e.g. along a tied shell edge, its share of its segments), so
// a uniform traction opens every spring alike and crosses the tie uniform.
void TiedInterface::share_springs(const ContactSides& sides) {
  const SlaveNodes& s = sides.slave;
  const MasterSegments& segs = sides.slave_segments;
  std::vector<int32_t> tie_of(s.rows.empty() ? 0 : *std::max_element(s.rows.begin(), s.rows.end()) + 1, -1);
  for (size_t t = 0; t < ties_.size(); ++t) tie_of[ties_[t].slave] = int32_t(t);
  std::vector<double> share(ties_.size(), 0.0);
  for (size_t k = 0; k < segs.size_count(); ++k) {
    const uint32_t* n = &segs.nodes[4 * k];
    const bool triangle = n[3] == n[2];
    const int corners = triangle ? 3 : 4;
    bool all = true;
    for (int a = 0; a < corners && all; ++a) all = n[a] < tie_of.size() && tie_of[n[a]] >= 0;
    if (!all) continue;
    for (int a = 0; a < corners; ++a) share[size_t(tie_of[n[a]])] += 1.0 / corners;
  }
  for (size_t t = 0; t < ties_.size(); ++t) ties_[t].stiffness *= share[t] > 0 ? share[t] : s.area_share[slave_index_[t]];
}

std::vector<uint32_t> TiedInterface::driven_nodes() const {
  std::vector<uint32_t> out;
  if (!constraint()) return out;
  for (const Tie& t : ties_) out.push_back(t.slave);
  return out;
}

void TiedInterface::transfer_forces(NodalArrays& nodes) {
  if (!constraint()) return;
  resultant_[0] = resultant_[1] = resultant_[2] = 0;
  for (const Tie& t : ties_) {
    double* fs = &nodes.f[3 * size_t(t.slave)];
    double* ms = t.rotation ? &nodes.moment[3 * size_t(t.slave)] : nullptr;
    for (int a = 0; a < 4; ++a) {
      if (t.weight[a] == 0) continue;
      double* fm = &nodes.f[3 * size_t(t.master[a])];
      for (int d = 0; d < 3; ++d) fm[d] += t.weight[a] * fs[d];
      if (ms) {
        double* mm = &nodes.moment[3 * size_t(t.master[a])];
        for (int d = 0; d < 3; ++d) mm[d] += t.weight[a] * ms[d];
      }
    }
    for (int d = 0; d < 3; ++d) resultant_[d] -= fs[d];
    fs[0] = fs[1] = fs[2] = 0;
    if (ms) ms[0] = ms[1] = ms[2] = 0;
  }
}

void TiedInterface::constrain_velocities(NodalArrays& nodes) const {
  if (!constraint()) return;
  for (const Tie& t : ties_) {
    double v[3] = {0, 0, 0};
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) v[d] += t.weight[a] * nodes.v[3 * size_t(t.master[a]) + size_t(d)];
    for (int d = 0; d < 3; ++d) {
      nodes.v[3 * size_t(t.slave) + size_t(d)] = v[d];
      nodes.a[3 * size_t(t.slave) + size_t(d)] = 0;
    }
    if (!t.rotation) continue;
    double w[3] = {0, 0, 0};
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) w[d] += t.weight[a] * nodes.omega[3 * size_t(t.master[a]) + size_t(d)];
    for (int d = 0; d < 3; ++d) {
      nodes.omega[3 * size_t(t.slave) + size_t(d)] = w[d];
      nodes.alpha[3 * size_t(t.slave) + size_t(d)] = 0;
    }
  }
}

void TiedInterface::add_spring_forces(NodalArrays& nodes) {
  current_.clear();
  resultant_[0] = resultant_[1] = resultant_[2] = 0;
  if (constraint()) return;
  for (const Tie& t : ties_) {
    double F[3];
    for (int d = 0; d < 3; ++d) {
      double anchor = t.offset[d];
      for (int a = 0; a < 4; ++a) anchor += t.weight[a] * nodes.x[3 * size_t(t.master[a]) + size_t(d)];
      F[d] = -t.stiffness * (nodes.x[3 * size_t(t.slave) + size_t(d)] - anchor);
    }
    current_.push_back({t.slave, {F[0], F[1], F[2]}});
    for (int a = 0; a < 4; ++a)
      if (t.weight[a] != 0) current_.push_back({t.master[a], {-t.weight[a] * F[0], -t.weight[a] * F[1], -t.weight[a] * F[2]}});
    for (int d = 0; d < 3; ++d) resultant_[d] += F[d];
  }
  scatter(current_, nodes.f.data());
}

double TiedInterface::work(const double* dx) const {
  return trapezoid_work(previous_, current_, dx);
}

}  // namespace rigkit::solver
