#include "contact/penalty_contact.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <limits>

#include "contact/segment_projection.hpp"
#include "model/parallel.hpp"

namespace rigkit::solver {

PenaltyPass::PenaltyPass(const ContactDefinition& c, MasterSegments master, SlaveNodes slave, bool single_surface)
    : c_(c), master_(std::move(master)), slave_(std::move(slave)), single_(single_surface) {
  const size_t ns = slave_.rows.size(), nm = master_.size_count();
  side_.assign(ns, 0);
  segment_.assign(ns, -1);
  tangential_.assign(3 * ns, 0);
  initial_.assign(ns, 0);
  if (c_.tiebreak) stuck_.assign(ns, Stuck{});
  double size = 0;
  for (double s : master_.size) size += s / double(std::max<size_t>(nm, 1));
  double thickest = 0;
  for (double h : master_.half_thickness) thickest = std::max(thickest, h);
  for (double h : slave_.half_thickness) thickest = std::max(thickest, h);
  // The search margin: a quarter of the mean segment size of the finer side
  // (and at least the thickest contact half-thickness), so a sort lasts for
  // many cycles; the coarse side's size would take in every tyre node within
  // a quarter of a road segment of the road.
  if (slave_.typical_size > 0) size = std::min(size, slave_.typical_size);
  margin_ = std::max(0.25 * size, thickest);
  if (single_) {
    // Nodes of the segments around each slave node: a segment that has one
    // of them is the node's own neighbourhood, not something it can hit.
    std::vector<std::vector<uint32_t>> around(ns);
    tsl::robin_map<uint32_t, uint32_t> slot;
    for (size_t i = 0; i < ns; ++i) slot.emplace(slave_.rows[i], uint32_t(i));
    for (size_t k = 0; k < nm; ++k) {
      const uint32_t* n = &master_.nodes[4 * k];
      for (int a = 0; a < 4; ++a) {
        auto it = slot.find(n[a]);
        if (it == slot.end()) continue;
        for (int b = 0; b < 4; ++b) around[it->second].push_back(n[b]);
      }
    }
    // A beam's other node (_GENERAL) and what lies around it are the node's neighbourhood too.
    if (!slave_.links.empty()) {
      const std::vector<std::vector<uint32_t>> own = around;
      for (size_t q = 0; q + 1 < slave_.links.size(); q += 2) {
        const uint32_t a = slot.at(slave_.links[q]), b = slot.at(slave_.links[q + 1]);
        around[a].push_back(slave_.rows[b]);
        around[a].insert(around[a].end(), own[b].begin(), own[b].end());
        around[b].push_back(slave_.rows[a]);
        around[b].insert(around[b].end(), own[a].begin(), own[a].end());
      }
    }
    ring_offset_.assign(ns + 1, 0);
    for (size_t i = 0; i < ns; ++i) {
      auto& v = around[i];
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
      ring_.insert(ring_.end(), v.begin(), v.end());
      ring_offset_[i + 1] = uint32_t(ring_.size());
    }
  }
}

void PenaltyPass::skip_same_rigid_body(const std::vector<int32_t>& body_of_node) {
  slave_body_.assign(slave_.rows.size(), -1);
  segment_body_.assign(master_.size_count(), -1);
  bool any = false;
  for (size_t i = 0; i < slave_.rows.size(); ++i) any |= (slave_body_[i] = body_of_node[slave_.rows[i]]) >= 0;
  for (size_t k = 0; k < master_.size_count(); ++k) {
    const uint32_t* n = &master_.nodes[4 * k];
    const int32_t b = body_of_node[n[0]];
    bool same = b >= 0;
    for (int a = 1; a < 4 && same; ++a) same = body_of_node[n[a]] == b;
    segment_body_[k] = same ? b : -1;
  }
  if (!any) {
    slave_body_.clear();
    segment_body_.clear();
  }
}

void PenaltyPass::sort_if_needed(const double* x, double largest_step) {
  if (search_.needs_sort(x, slave_, largest_step)) sort(x);
}

void PenaltyPass::sort(const double* x) {
  search_.sort(x, master_, slave_, margin_, candidates_);
  drop_pairs_that_cannot_touch();
  list_within_reach();
}

// Slave i touches nothing: it forgets its side, segment, tracked penetration and friction spring.
void PenaltyPass::release(size_t i) {
  segment_[i] = -1;
  side_[i] = 0;
  initial_[i] = 0;
  tangential_[3 * i] = tangential_[3 * i + 1] = tangential_[3 * i + 2] = 0;
}

// A node's own segments, its single-surface neighbourhood and its rigid
// body's segments are never checked: dropped from the candidates once a
// sort, not looked at every cycle.
void PenaltyPass::drop_pairs_that_cannot_touch() {
  uint32_t kept = 0;
  for (size_t i = 0; i < slave_.rows.size(); ++i) {
    const uint32_t r = slave_.rows[i];
    const uint32_t begin = candidates_.offset[i], end = candidates_.offset[i + 1];
    candidates_.offset[i] = kept;
    for (uint32_t q = begin; q < end; ++q) {
      const uint32_t k = candidates_.segment[q];
      const uint32_t* seg = &master_.nodes[4 * size_t(k)];
      if (segment_has(seg, r)) continue;
      if (!slave_body_.empty() && slave_body_[i] >= 0 && slave_body_[i] == segment_body_[k]) continue;
      if (single_) {
        const uint32_t* b = ring_.data() + ring_offset_[i];
        const uint32_t* e = ring_.data() + ring_offset_[i + 1];
        bool near = false;
        for (int a = 0; a < 4 && !near; ++a) near = std::binary_search(b, e, seg[a]);
        if (near) continue;
      }
      candidates_.segment[kept++] = k;
    }
  }
  candidates_.offset[slave_.rows.size()] = kept;
  candidates_.segment.resize(kept);
}

// The slaves with candidates: until the next sort the others touch nothing,
// so the cycle visits only these (most of a large surface is far from the
// other side; writing every slave's result each cycle was memory-bound and
// did not speed up on a second thread). A tiebreak visits every slave.
void PenaltyPass::list_within_reach() {
  within_reach_.clear();
  for (size_t i = 0; i < slave_.rows.size(); ++i) {
    if (stuck_.empty() && candidates_.offset[i] == candidates_.offset[i + 1]) {
      release(i);
      continue;
    }
    within_reach_.push_back(uint32_t(i));
  }
}

// Which segment a node touches: the one it touched last cycle while it is
// still over it (a node backing out of a face must not jump to a side face
// it grazes: that released the bar of the impact test mid-rebound); else
// the one it approached most over the last step (the face it crossed, not a
// side face it grazes at a corner); among equals the nearest.
PenaltyPass::Hit PenaltyPass::closest(const double* x, const double* dx_prev, size_t i) const {
  Hit best;
  const uint32_t r = slave_.rows[i];
  const double* p = x + 3 * size_t(r);
  double best_distance = std::numeric_limits<double>::infinity(), best_approach = -std::numeric_limits<double>::infinity();
  bool best_kept = false;
  for (uint32_t q = candidates_.offset[i]; q < candidates_.offset[i + 1]; ++q) {
    const uint32_t k = candidates_.segment[q];
    const uint32_t* seg = &master_.nodes[4 * size_t(k)];  // a pair that can touch (drop_pairs_that_cannot_touch)
    const Projection pr = project(x, seg, p);
    const double D = slave_.half_thickness[i] + master_.half_thickness[k];
    const bool two_sided = c_.automatic && !master_.solid[k];
    // Over the segment: inside it, or for a one-sided segment (which has no
    // rounded edge to catch a node past its boundary) within MAXPAR's
    // extension, the node's foot on the plane within (MAXPAR - 1) x the
    // segment's size of the closest point. A two-sided shell's rounded edge
    // takes over right at the boundary, where it equals the flat formula;
    // extending the flat one past it made the force jump there, and a node
    // flapping across the jump gained energy (the trailer's doors against
    // the corner posts' edges).
    double lateral2 = 0;
    for (int d = 0; d < 3; ++d) {
      const double u = p[d] - pr.normal_gap * pr.normal[d] - pr.point[d];
      lateral2 += u * u;
    }
    const double reach = two_sided ? 0.0 : (c_.maxpar - 1) * master_.size[k];
    double pen = 0, n[3];
    const bool over = pr.interior || lateral2 <= reach * reach;
    if (over) {
      double side = 1;
      if (two_sided) side = side_[i] != 0 ? double(side_[i]) : (pr.normal_gap < 0 ? -1.0 : 1.0);
      pen = D - side * pr.normal_gap;
      for (int d = 0; d < 3; ++d) n[d] = side * pr.normal[d];
      const double limit = c_.penmax > 0 ? c_.penmax * (two_sided ? 2 * D : master_.size[k])
                                         : (two_sided ? 2 * D : D + 0.5 * master_.size[k]);
      if (pen > limit) continue;  // through the segment: let go
    } else {
      // Beyond the segment's boundary: a rounded edge, for a node on the touching side.
      if (!two_sided && pr.normal_gap < 0) continue;
      if (!(pr.distance > 1e-12 * (D + master_.size[k]))) continue;
      pen = D - pr.distance;
      for (int d = 0; d < 3; ++d) n[d] = (p[d] - pr.point[d]) / pr.distance;
    }
    if (!(pen > 0)) continue;
    // Kept: over the segment and truly into it (a node exactly in the plane
    // of a side face, within round-off of it, does not keep that face).
    const double tie = 1e-6 * master_.size[k];
    const bool kept = over && pen > tie && int32_t(k) == segment_[i];
    double approach = 0;
    if (dx_prev)
      for (int d = 0; d < 3; ++d) approach -= n[d] * dx_prev[3 * size_t(r) + size_t(d)];
    if (best_kept) continue;
    if (!kept) {
      // Equal approach (a node at rest on a face): the nearest.
      if (approach < best_approach - tie) continue;
      if (approach <= best_approach + tie && pr.distance >= best_distance) continue;
    }
    best_kept = kept;
    best_approach = approach;
    best_distance = pr.distance;
    best.segment = int32_t(k);
    best.penetration = pen;
    for (int d = 0; d < 3; ++d) best.normal[d] = n[d];
    for (int a = 0; a < 4; ++a) best.weight[a] = pr.weight[a];
    best.side = n[0] * pr.normal[0] + n[1] * pr.normal[1] + n[2] * pr.normal[2] < 0 ? -1 : 1;
    best.over = over;
  }
  return best;
}

InitialPenetrations PenaltyPass::initial_check(NodalArrays& nodes, const std::vector<uint8_t>& movable,
                                               const std::vector<int64_t>& node_ids) {
  InitialPenetrations out;
  sort(nodes.x.data());
  for (size_t i = 0; i < slave_.rows.size(); ++i) {
    if (c_.tiebreak && stick_at_start(nodes.x.data(), i)) continue;
    const Hit h = closest(nodes.x.data(), nullptr, i);
    if (h.segment < 0) continue;
    // Touching within round-off (a block set on a floor's top surface) is not a penetration.
    const double reach = slave_.half_thickness[i] + master_.half_thickness[size_t(h.segment)] + master_.size[size_t(h.segment)];
    if (h.penetration <= 1e-9 * reach) continue;
    ++out.count;
    const uint32_t r = slave_.rows[i];
    if (h.penetration > out.largest) {
      out.largest = h.penetration;
      out.largest_node = node_ids[r];
    }
    if (c_.ignore == 0 && movable[r]) {
      for (int d = 0; d < 3; ++d) {
        nodes.x[3 * size_t(r) + size_t(d)] += h.penetration * h.normal[d];
        nodes.x0[3 * size_t(r) + size_t(d)] += h.penetration * h.normal[d];
      }
      ++out.moved;
    } else {
      initial_[i] = h.penetration;
    }
  }
  return out;
}

// The pair's penalty stiffness: the smaller of node and segment (PENOPT 1),
// raised by SOFT 1 to 0.5 SOFSCL m / dt^2; 0 when neither gives one.
// `soft_ratio` gets the largest SOFT 1 / SOFT 0 ratio seen.
double PenaltyPass::pair_stiffness(size_t i, uint32_t seg, double m_slave, double m_master, double dt, double& soft_ratio) const {
  double k = std::min(slave_.stiffness[i], master_.stiffness[seg]);
  if (c_.soft == 1 && dt > 0) {
    const double m = std::min(m_slave, m_master);
    const double soft = 0.5 * c_.sofscl * m / (dt * dt);
    if (std::isfinite(k) && k > 0) soft_ratio = std::max(soft_ratio, soft / k);
    k = std::isfinite(k) ? std::max(k, soft) : soft;
  }
  return std::isfinite(k) && k > 0 ? k : 0.0;
}

// Slave i's force F from its hit, and its own state for the next cycle
// (side, segment, tracked penetration, friction spring): it touches nothing
// that another slave touches, so slaves respond in parallel. False: no force.
bool PenaltyPass::respond(size_t i, const Hit& h, const NodalArrays& nodes, double dt, double F[3], double& soft_ratio) {
  if (h.segment < 0) {
    release(i);
    return false;
  }
  double* ft = &tangential_[3 * i];
  segment_[i] = h.segment;
  const uint32_t r = slave_.rows[i];
  const uint32_t* seg = &master_.nodes[4 * size_t(h.segment)];
  // Tracked initial penetration (IGNORE 1, 2): only what goes deeper pushes;
  // as the node backs out the tracked depth follows it.
  initial_[i] = std::min(initial_[i], h.penetration);
  const double pen = h.penetration - initial_[i];
  side_[i] = h.side;  // which side of the segment it touches, for the next cycle
  double m_master = 0;
  for (int a = 0; a < 4; ++a) m_master += h.weight[a] * nodes.mass[seg[a]];
  const double m_slave = nodes.mass[r];
  const double k = pair_stiffness(i, uint32_t(h.segment), m_slave, m_master, dt, soft_ratio);
  if (!(k > 0)) return false;
  double vrel[3];
  for (int d = 0; d < 3; ++d) {
    double vm = 0;
    for (int a = 0; a < 4; ++a) vm += h.weight[a] * nodes.v[3 * size_t(seg[a]) + size_t(d)];
    vrel[d] = nodes.v[3 * size_t(r) + size_t(d)] - vm;
  }
  const double vn = vrel[0] * h.normal[0] + vrel[1] * h.normal[1] + vrel[2] * h.normal[2];
  double fn = k * pen;
  if (c_.vdc > 0 && m_slave > 0 && m_master > 0) {
    const double mstar = m_slave * m_master / (m_slave + m_master);
    const double c = c_.vdc / 100 * 2 * std::sqrt(k * mstar);
    fn -= c * vn;
  }
  fn = std::max(fn, 0.0);
  for (int d = 0; d < 3; ++d) F[d] = fn * h.normal[d];
  const bool part_friction = !master_.friction.empty();
  if (c_.fs > 0 || c_.fd > 0 || part_friction) {
    double vt[3], t0[3];
    const double ftn = ft[0] * h.normal[0] + ft[1] * h.normal[1] + ft[2] * h.normal[2];
    for (int d = 0; d < 3; ++d) {
      vt[d] = vrel[d] - vn * h.normal[d];
      t0[d] = ft[d] - ftn * h.normal[d] - k * vt[d] * dt;  // the stick spring, in the current tangent plane
    }
    const double speed = std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
    // FS, FD, DC, VC: the contact's, or (FS = -1) the master segment's part's.
    const double* pf = part_friction ? &master_.friction[4 * size_t(h.segment)] : nullptr;
    const double fs = pf ? pf[0] : c_.fs, fd = pf ? pf[1] : c_.fd, dc = pf ? pf[2] : c_.dc, vc = pf ? pf[3] : c_.vc;
    const double mu = c_.fsf * (fd + (fs - fd) * std::exp(-dc * speed));
    double limit = mu * fn;
    if (vc > 0) limit = std::min(limit, c_.vsf * vc * master_area(size_t(h.segment), nodes.x.data()));
    const double mag = std::sqrt(t0[0] * t0[0] + t0[1] * t0[1] + t0[2] * t0[2]);
    const double scale = mag > limit && mag > 0 ? limit / mag : 1.0;
    for (int d = 0; d < 3; ++d) {
      ft[d] = scale * t0[d];
      F[d] += ft[d];
    }
  }
  return true;
}

void PenaltyPass::add_forces(const ForceStage& stage, NodalArrays& nodes) {
  const double* x = nodes.x.data();
  const auto start = std::chrono::steady_clock::now();
  sort_if_needed(x, stage.largest_step);
  search_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const size_t nr = within_reach_.size();
  hits_.resize(nr);
  forces_.resize(nr);
  const double dt = stage.dt_prev;
  const long long n = (long long)nr;
  // Each slave's search and response are its own; the scatter below runs in
  // slave order, so the sums are the same on any number of threads.
  const bool tiebreak = !stuck_.empty();
  double soft_ratio = soft_ratio_;
#pragma omp parallel for schedule(dynamic, 64) reduction(max : soft_ratio) if (nr >= kParallelContactNodes)
  for (long long q = 0; q < n; ++q) {
    const size_t i = within_reach_[size_t(q)];
    if (tiebreak && stuck_[i].segment >= 0) continue;
    hits_[size_t(q)] = closest(x, stage.dx_prev, i);
    forces_[size_t(q)].active = !tiebreak && respond(i, hits_[size_t(q)], nodes, dt, forces_[size_t(q)].f, soft_ratio);
  }
  soft_ratio_ = soft_ratio;

  current_.clear();
  touches_.clear();
  resultant_[0] = resultant_[1] = resultant_[2] = 0;
  for (size_t q = 0; q < nr; ++q) {
    const size_t i = within_reach_[q];
    if (tiebreak) {
      // Tiebreak: a stuck node is held; one that touches may stick (serial: it counts what sticks).
      if (stuck_[i].segment >= 0) {
        hold_stuck(i, nodes, dt);
        continue;
      }
      forces_[q].active = respond(i, hits_[q], nodes, dt, forces_[q].f, soft_ratio_);
    }
    if (!forces_[q].active) continue;
    const Hit& h = hits_[q];
    const double* F = forces_[q].f;
    const uint32_t r = slave_.rows[i];
    const uint32_t* seg = &master_.nodes[4 * size_t(h.segment)];
    current_.push_back({r, {F[0], F[1], F[2]}});
    touches_.push_back({r, uint32_t(h.segment), {F[0], F[1], F[2]}});
    for (int a = 0; a < 4; ++a) {
      if (h.weight[a] == 0) continue;
      current_.push_back({seg[a], {-h.weight[a] * F[0], -h.weight[a] * F[1], -h.weight[a] * F[2]}});
    }
    for (int d = 0; d < 3; ++d) resultant_[d] += F[d];
    if (tiebreak) stick_on_contact(i, h, x);
  }
  scatter(current_, nodes.f.data());
}

double PenaltyPass::master_area(size_t k, const double* x) const {
  double d1[3], d2[3], a[3];
  segment_diagonals(x, &master_.nodes[4 * k], d1, d2);
  cross(d1, d2, a);
  return 0.5 * std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

double PenaltyPass::work(const double* dx) const {
  return trapezoid_work(previous_, current_, dx);
}

}  // namespace rigkit::solver
