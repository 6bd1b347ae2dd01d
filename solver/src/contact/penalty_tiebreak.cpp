// _TIEBREAK OPTION 1 in a penalty pass: what touches sticks. A node in
// contact at the start, or one that comes into contact, is held from then
// on by a spring to its place on the segment (see add_stuck_force).
#include <algorithm>
#include <cmath>

#include "contact/penalty_contact.hpp"
#include "contact/segment_projection.hpp"

namespace rigkit::solver {

namespace {

// Tiebreak springs: at most this times m / dt^2, the SOFT 1 stiffness at
// its default SOFSCL (0.5 x 0.1): a node stuck both as a slave and as a
// master, to several segments, still stays within the step's stability.
constexpr double kStuckStiffnessCap = 0.05;

}  // namespace

// It came into contact, so it sticks where its foot is now (weights not
// clamped: a node caught past an edge keeps its lateral place, so the spring
// starts unstretched along the surface; clamped to the edge, the folding
// box's glue lines went to -58 % of their peak energy). Over the segment it
// is held at the contact distance on the side it touched (the spring goes
// on pushing as contact did); caught by a rounded edge, at the offset it has
// (held at the contact distance along the segment's normal, a node that
// came at the edge from the side would start stretched by up to that).
void PenaltyPass::stick_on_contact(size_t i, const Hit& hit, const double* x) {
  const uint32_t* seg = &master_.nodes[4 * size_t(hit.segment)];
  double w[4];
  unclamped_weights(x, seg, x + 3 * size_t(slave_.rows[i]), w);
  if (!hit.over) {
    stick(i, uint32_t(hit.segment), w, gap_along_diagonal_normal(x, i, uint32_t(hit.segment), w));
    return;
  }
  double nd[3];
  diagonal_normal(x, seg, nd);
  const double D = slave_.half_thickness[i] + master_.half_thickness[size_t(hit.segment)];
  const double side = nd[0] * hit.normal[0] + nd[1] * hit.normal[1] + nd[2] * hit.normal[2] < 0 ? -1.0 : 1.0;
  stick(i, uint32_t(hit.segment), w, side * D);
}

// The stuck node's spring this cycle. Its stiffness is fixed at its first
// cycle (one that followed the shrinking step under load would release
// more than it stored): the pair's penalty stiffness, capped at
// kStuckStiffnessCap m / dt^2 (m the smaller of slave and segment mass),
// since it acts tangentially too, on top of a shell's membrane stiffness
// that already sets the step.
void PenaltyPass::hold_stuck(size_t i, NodalArrays& nodes, double dt) {
  Stuck& stuck = stuck_[i];
  if (!(stuck.k > 0) && dt > 0) {
    const uint32_t* seg = &master_.nodes[4 * size_t(stuck.segment)];
    double m_master = 0;
    for (int a = 0; a < 4; ++a) m_master += stuck.weight[a] * nodes.mass[seg[a]];
    const double m_slave = nodes.mass[slave_.rows[i]];
    stuck.k = pair_stiffness(i, uint32_t(stuck.segment), m_slave, m_master, dt, soft_ratio_);
    const double m = std::min(m_slave, m_master);
    if (m > 0) stuck.k = std::min(stuck.k, kStuckStiffnessCap * m / (dt * dt));
  }
  if (stuck.k > 0) add_stuck_force(nodes.x.data(), i, stuck.k);
}

// Tiebreak: a node in contact at the start (within the contact distance
// plus 5 %, plus 0.1 % of the segment's size for round-off) sticks there at
// its present offset.
bool PenaltyPass::stick_at_start(const double* x, size_t i) {
  const uint32_t r = slave_.rows[i];
  const double* p = x + 3 * size_t(r);
  Projection hit;
  const int64_t seg = nearest_candidate(x, master_, candidates_, i, r, [&](uint32_t k) {
    return 1.05 * (slave_.half_thickness[i] + master_.half_thickness[k]) + 1e-3 * master_.size[k];
  }, hit);
  if (seg < 0) return false;
  double w[4];
  unclamped_weights(x, &master_.nodes[4 * size_t(seg)], p, w);
  stick(i, uint32_t(seg), w, gap_along_diagonal_normal(x, i, uint32_t(seg), w));
  return true;
}

void PenaltyPass::stick(size_t i, uint32_t k, const double* w, double gap) {
  Stuck& s = stuck_[i];
  s.k = 0;
  s.segment = int32_t(k);
  for (int a = 0; a < 4; ++a) s.weight[a] = w[a];
  s.gap = gap;
  ++stuck_count_;
}

double PenaltyPass::gap_along_diagonal_normal(const double* x, size_t i, uint32_t k, const double* w) const {
  const uint32_t* seg = &master_.nodes[4 * size_t(k)];
  double n[3];
  diagonal_normal(x, seg, n);
  double g = 0;
  for (int d = 0; d < 3; ++d) {
    double a = 0;
    for (int j = 0; j < 4; ++j) a += w[j] * x[3 * size_t(seg[j]) + size_t(d)];
    g += (x[3 * size_t(slave_.rows[i]) + size_t(d)] - a) * n[d];
  }
  return g;
}

// A stuck node: a spring of the contact's stiffness to its place on the
// segment, in every direction (no friction, no separation). The place is
// x_a = sum w_i x_i + g n(x) with n the segment's diagonal normal, so the
// spring's energy U = k/2 |x_s - x_a|^2 turns with the segment; its forces
// are U's gradient, the normal's derivative included: without that part a
// folding panel's springs did work they do not store (the corpus's folding
// box ended with interface energy at -1.4 x its peak).
void PenaltyPass::add_stuck_force(const double* x, size_t i, double k) {
  const Stuck& s = stuck_[i];
  const uint32_t r = slave_.rows[i];
  const uint32_t* seg = &master_.nodes[4 * size_t(s.segment)];
  const bool triangle = seg[3] == seg[2];
  double d1[3], d2[3];
  segment_diagonals(x, seg, d1, d2);
  double c[3];
  cross(d1, d2, c);
  const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  if (!(len > 0)) return;
  const double n[3] = {c[0] / len, c[1] / len, c[2] / len};
  double gap[3];  // x_s - x_a
  for (int d = 0; d < 3; ++d) {
    double anchor = s.gap * n[d];
    for (int a = 0; a < 4; ++a) anchor += s.weight[a] * x[3 * size_t(seg[a]) + size_t(d)];
    gap[d] = x[3 * size_t(r) + size_t(d)] - anchor;
  }
  const double F[3] = {-k * gap[0], -k * gap[1], -k * gap[2]};
  // r' = (I - n n^T) gap / |c|: how the normal's turn changes the gap.
  const double gn = gap[0] * n[0] + gap[1] * n[1] + gap[2] * n[2];
  const double rp[3] = {(gap[0] - gn * n[0]) / len, (gap[1] - gn * n[1]) / len, (gap[2] - gn * n[2]) / len};
  // d(gap . n)/dx_i^T for the diagonals d1 = x2 - x0, d2 = x3 - x1 (x2 - x1 for a triangle).
  double t[4][3], tmp[3];
  cross(rp, d2, t[0]);
  cross(d1, rp, t[1]);
  cross(d2, rp, t[2]);
  cross(rp, d1, t[3]);
  if (triangle) {
    for (int d = 0; d < 3; ++d) tmp[d] = t[2][d] + t[3][d];
    for (int d = 0; d < 3; ++d) t[2][d] = tmp[d], t[3][d] = 0;
  }
  current_.push_back({r, {F[0], F[1], F[2]}});
  touches_.push_back({r, uint32_t(s.segment), {F[0], F[1], F[2]}});
  for (int a = 0; a < 4; ++a) {
    if (triangle && a == 3) continue;
    double f[3];
    for (int d = 0; d < 3; ++d) f[d] = k * (s.weight[a] * gap[d] + s.gap * t[a][d]);
    current_.push_back({seg[a], {f[0], f[1], f[2]}});
  }
  for (int d = 0; d < 3; ++d) resultant_[d] += F[d];
}

}  // namespace rigkit::solver
