#include "contact/edge_contact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "model/parallel.hpp"

namespace rigkit::solver {

namespace {

double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }
uint64_t pair_key(uint32_t a, uint32_t b) { return (uint64_t(a) << 32) | b; }

// Parameters s, t of the closest points P0 + s (P1 - P0) and Q0 + t (Q1 - Q0)
// of two line segments (Ericson 2005, 5.1.9: the unconstrained minimum,
// clamped to the segment and the other parameter recomputed). Parallel
// segments take s = 0.
void closest_parameters(const double* p0, const double* p1, const double* q0, const double* q1, double& s, double& t) {
  double d1[3], d2[3], r[3];
  for (int k = 0; k < 3; ++k) {
    d1[k] = p1[k] - p0[k];
    d2[k] = q1[k] - q0[k];
    r[k] = p0[k] - q0[k];
  }
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r), c = dot(d1, r), b = dot(d1, d2);
  if (!(a > 0) && !(e > 0)) {
    s = t = 0;
    return;
  }
  if (!(a > 0)) {
    s = 0;
    t = clamp01(f / e);
    return;
  }
  if (!(e > 0)) {
    t = 0;
    s = clamp01(-c / a);
    return;
  }
  const double denom = a * e - b * b;
  s = denom > 1e-12 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
  t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = clamp01(-c / a);
  } else if (t > 1) {
    t = 1;
    s = clamp01((b - c) / a);
  }
}

}  // namespace

EdgePass::EdgePass(const ContactDefinition& c, ContactEdges edges) : c_(c), edges_(std::move(edges)) {
  for (size_t q = 0; q + 1 < edges_.mesh_links.size(); q += 2) {
    const uint32_t a = edges_.mesh_links[q], b = edges_.mesh_links[q + 1];
    near_[a].push_back(b);
    near_[b].push_back(a);
  }
  for (auto it = near_.begin(); it != near_.end(); ++it) {
    auto& v = it.value();
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  rows_.assign(edges_.nodes.begin(), edges_.nodes.end());
  std::sort(rows_.begin(), rows_.end());
  rows_.erase(std::unique(rows_.begin(), rows_.end()), rows_.end());
  for (double r : edges_.radius) margin_ = std::max(margin_, r);
}

void EdgePass::skip_same_rigid_body(const std::vector<int32_t>& body_of_node) {
  body_.assign(edges_.size(), -1);
  bool any = false;
  for (size_t e = 0; e < edges_.size(); ++e) {
    const int32_t b = body_of_node[edges_.nodes[2 * e]];
    body_[e] = b >= 0 && body_of_node[edges_.nodes[2 * e + 1]] == b ? b : -1;
    any |= body_[e] >= 0;
  }
  if (!any) body_.clear();
}

// Edges with a common node, or a node of one a mesh link away from a node
// of the other: the same stretch of mesh, not two bodies that meet.
bool EdgePass::neighbours(uint32_t a, uint32_t b) const {
  const uint32_t* na = &edges_.nodes[2 * size_t(a)];
  const uint32_t* nb = &edges_.nodes[2 * size_t(b)];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      if (na[i] == nb[j]) return true;
      auto it = near_.find(na[i]);
      if (it != near_.end() && std::binary_search(it->second.begin(), it->second.end(), nb[j])) return true;
    }
  return false;
}

void EdgePass::sort(const double* x) {
  const auto start = std::chrono::steady_clock::now();
  const size_t ne = edges_.size();
  if (sorts_ == 0 && ne > 0) {
    // The margin, set at the first sort: a quarter of the mean edge length, at least the largest radius.
    double length = 0;
    for (size_t e = 0; e < ne; ++e) {
      const double* p = x + 3 * size_t(edges_.nodes[2 * e]);
      const double* q = x + 3 * size_t(edges_.nodes[2 * e + 1]);
      length += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
    }
    margin_ = std::max(margin_, 0.25 * length / double(ne));
  }
  std::vector<double> lo(3 * ne), hi(3 * ne);
  for (size_t e = 0; e < ne; ++e) {
    const double grow = edges_.radius[e] + 0.5 * margin_;
    const double* p = x + 3 * size_t(edges_.nodes[2 * e]);
    const double* q = x + 3 * size_t(edges_.nodes[2 * e + 1]);
    for (int d = 0; d < 3; ++d) {
      lo[3 * e + size_t(d)] = std::min(p[d], q[d]) - grow;
      hi[3 * e + size_t(d)] = std::max(p[d], q[d]) + grow;
    }
  }
  pairs_.clear();
  for (const auto& [a, b] : overlapping_box_pairs(lo, hi)) {
    if (neighbours(a, b)) continue;
    if (!body_.empty() && body_[a] >= 0 && body_[a] == body_[b]) continue;
    if (c_.skip_same_part_beams && edges_.beam[a] && edges_.beam[b] && edges_.part[a] == edges_.part[b]) continue;
    pairs_.emplace_back(a, b);
  }
  x_sorted_.resize(3 * rows_.size());
  for (size_t i = 0; i < rows_.size(); ++i)
    for (int d = 0; d < 3; ++d) x_sorted_[3 * i + size_t(d)] = x[3 * size_t(rows_[i]) + size_t(d)];
  ++sorts_;
  moved_ = 0;
  search_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool EdgePass::needs_sort(const double* x, double largest_step) {
  if (x_sorted_.empty()) return true;
  moved_ += 2 * largest_step;
  if (moved_ < margin_) return false;
  double largest2 = 0;
  for (size_t i = 0; i < rows_.size(); ++i) {
    double d2 = 0;
    for (int d = 0; d < 3; ++d) {
      const double u = x[3 * size_t(rows_[i]) + size_t(d)] - x_sorted_[3 * i + size_t(d)];
      d2 += u * u;
    }
    largest2 = std::max(largest2, d2);
  }
  moved_ = 2 * std::sqrt(largest2);
  return moved_ >= margin_;
}

EdgePass::Hit EdgePass::closest(const double* x, uint32_t a, uint32_t b) const {
  Hit h;
  const double* p0 = x + 3 * size_t(edges_.nodes[2 * size_t(a)]);
  const double* p1 = x + 3 * size_t(edges_.nodes[2 * size_t(a) + 1]);
  const double* q0 = x + 3 * size_t(edges_.nodes[2 * size_t(b)]);
  const double* q1 = x + 3 * size_t(edges_.nodes[2 * size_t(b) + 1]);
  closest_parameters(p0, p1, q0, q1, h.s, h.t);
  double gap[3], d2 = 0;
  for (int d = 0; d < 3; ++d) {
    gap[d] = (p0[d] + h.s * (p1[d] - p0[d])) - (q0[d] + h.t * (q1[d] - q0[d]));
    d2 += gap[d] * gap[d];
  }
  const double distance = std::sqrt(d2);
  const double reach = edges_.radius[a] + edges_.radius[b];
  if (!(distance < reach) || !(distance > 1e-12 * reach)) return h;  // apart, or crossing exactly (no direction)
  h.touching = true;
  h.overlap = reach - distance;
  for (int d = 0; d < 3; ++d) h.normal[d] = gap[d] / distance;
  return h;
}

std::pair<int64_t, double> EdgePass::initial_check(const double* x) {
  sort(x);
  int64_t count = 0;
  double largest = 0;
  for (const auto& [a, b] : pairs_) {
    const Hit h = closest(x, a, b);
    if (!h.touching) continue;
    const double reach = edges_.radius[a] + edges_.radius[b];
    if (h.overlap <= 1e-9 * reach) continue;
    tracked_[pair_key(a, b)] = h.overlap;
    ++count;
    largest = std::max(largest, h.overlap);
  }
  return {count, largest};
}

void EdgePass::clear_forces() {
  current_.clear();
  tracked_.clear();
  resultant_[0] = resultant_[1] = resultant_[2] = 0;
}

void EdgePass::add_forces(const ForceStage& stage, NodalArrays& nodes) {
  const double* x = nodes.x.data();
  if (needs_sort(x, stage.largest_step)) sort(x);
  hits_.resize(pairs_.size());
  const long long n = (long long)pairs_.size();
#pragma omp parallel for schedule(static) if (pairs_.size() >= kParallelContactNodes)
  for (long long q = 0; q < n; ++q) hits_[size_t(q)] = closest(x, pairs_[size_t(q)].first, pairs_[size_t(q)].second);

  current_.clear();
  resultant_[0] = resultant_[1] = resultant_[2] = 0;
  const double dt = stage.dt_prev;
  const bool friction = c_.fs > 0 || c_.fd > 0;
  for (size_t q = 0; q < pairs_.size(); ++q) {
    const auto [a, b] = pairs_[q];
    const Hit& h = hits_[q];
    auto tracked = tracked_.empty() ? tracked_.end() : tracked_.find(pair_key(a, b));
    if (!h.touching) {
      if (tracked != tracked_.end()) tracked_.erase(tracked);  // apart: its tracked overlap is gone
      continue;
    }
    double overlap = h.overlap;
    if (tracked != tracked_.end()) {
      tracked.value() = std::min(tracked->second, overlap);  // backing out: the tracked depth follows
      overlap -= tracked->second;
    }
    if (!(overlap > 0)) continue;
    const uint32_t pa[2] = {edges_.nodes[2 * size_t(a)], edges_.nodes[2 * size_t(a) + 1]};
    const uint32_t pb[2] = {edges_.nodes[2 * size_t(b)], edges_.nodes[2 * size_t(b) + 1]};
    const double wa[2] = {1 - h.s, h.s}, wb[2] = {1 - h.t, h.t};
    const double ma = wa[0] * nodes.mass[pa[0]] + wa[1] * nodes.mass[pa[1]];
    const double mb = wb[0] * nodes.mass[pb[0]] + wb[1] * nodes.mass[pb[1]];
    double k = std::min(edges_.stiffness[a], edges_.stiffness[b]);
    if (c_.soft == 1 && dt > 0) k = std::max(k, 0.5 * c_.sofscl * std::min(ma, mb) / (dt * dt));
    if (!(k > 0) || !std::isfinite(k)) continue;
    double vrel[3];
    for (int d = 0; d < 3; ++d) {
      const double va = wa[0] * nodes.v[3 * size_t(pa[0]) + size_t(d)] + wa[1] * nodes.v[3 * size_t(pa[1]) + size_t(d)];
      const double vb = wb[0] * nodes.v[3 * size_t(pb[0]) + size_t(d)] + wb[1] * nodes.v[3 * size_t(pb[1]) + size_t(d)];
      vrel[d] = va - vb;
    }
    const double vn = vrel[0] * h.normal[0] + vrel[1] * h.normal[1] + vrel[2] * h.normal[2];
    double fn = k * overlap;
    if (c_.vdc > 0 && ma > 0 && mb > 0) fn -= c_.vdc / 100 * 2 * std::sqrt(k * ma * mb / (ma + mb)) * vn;
    fn = std::max(fn, 0.0);
    double F[3];
    for (int d = 0; d < 3; ++d) F[d] = fn * h.normal[d];
    if (friction && dt > 0) {
      double vt[3];
      for (int d = 0; d < 3; ++d) vt[d] = vrel[d] - vn * h.normal[d];
      const double speed = std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
      if (speed > 0) {
        const double mu = c_.fsf * (c_.fd + (c_.fs - c_.fd) * std::exp(-c_.dc * speed));
        const double ft = std::min(mu * fn, k * speed * dt);
        for (int d = 0; d < 3; ++d) F[d] -= ft * vt[d] / speed;
      }
    }
    for (int i = 0; i < 2; ++i) {
      if (wa[i] != 0) current_.push_back({pa[i], {wa[i] * F[0], wa[i] * F[1], wa[i] * F[2]}});
      if (wb[i] != 0) current_.push_back({pb[i], {-wb[i] * F[0], -wb[i] * F[1], -wb[i] * F[2]}});
    }
    for (int d = 0; d < 3; ++d) resultant_[d] += F[d];
  }
  scatter(current_, nodes.f.data());
}

double EdgePass::work(const double* dx) const {
  return trapezoid_work(previous_, current_, dx);
}

}  // namespace rigkit::solver
