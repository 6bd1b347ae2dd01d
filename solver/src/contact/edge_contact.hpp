#pragma once
// Edge-to-edge penalty contact of *CONTACT_AUTOMATIC_GENERAL: beams and
// free shell edges as capsules (a line between two nodes and a radius: the
// beam's, or the shell's contact half-thickness, whose rounded edge it is).
//
// Two edges touch when the distance d between their closest points (Ericson,
// Real-Time Collision Detection (2005), section 5.1.9) is below the sum of
// their radii: p = r_a + r_b - d gives the force k p along the line between
// the points, shared by each edge's two nodes by the closest point's place
// on it (1 - s, s). By the envelope theorem that force is the gradient of
// k p^2 / 2, so the interface stores what it takes. k is the smaller edge
// stiffness (SOFT 1 raises it to 0.5 SOFSCL m / dt^2, m the smaller of the
// two points' masses). VDC damps the normal approach as node-to-segment
// contact does. Friction has no stick spring here: the tangential force is
// -min(mu f_n, k |v_t| dt) along the sliding velocity, so it only dissipates.
//
// Neighbours are never checked: edges with a common node, or whose nodes are
// one segment edge or beam apart. A pair that overlaps at the start is
// tracked as IGNORE tracks a node: only what goes deeper pushes back, and
// the tracked overlap follows it out. Candidates come from CGAL's
// box_self_intersection_d on boxes grown by half the search margin; the
// sort holds until two nodes could have closed the margin (2 x the largest
// displacement since the sort reaches it).
#include <cstdint>
#include <tsl/robin_map.h>
#include <utility>
#include <vector>

#include "contact/contact_definition.hpp"
#include "contact/contact_surface.hpp"
#include "contact/nodal_forces.hpp"
#include "model/participant.hpp"

namespace rigkit::solver {

class EdgePass {
 public:
  EdgePass(const ContactDefinition& c, ContactEdges edges);
  // Pairs of one rigid body push nothing: never checked.
  void skip_same_rigid_body(const std::vector<int32_t>& body_of_node);
  // Pairs overlapping at x (the start): tracked. Returns how many, and the largest overlap.
  std::pair<int64_t, double> initial_check(const double* x);
  void add_forces(const ForceStage& stage, NodalArrays& nodes);
  double work(const double* dx_prev) const;
  void commit_forces() { previous_.swap(current_); }
  void clear_forces();
  // The force on the first edge of every touching pair (a single surface has no sides).
  const double* resultant() const { return resultant_; }
  int64_t sorts() const { return sorts_; }
  size_t size() const { return edges_.size(); }
  double search_seconds() const { return search_seconds_; }

 private:
  struct Hit {
    bool touching = false;
    double s = 0, t = 0, overlap = 0;
    double normal[3] = {0, 0, 0};  // from edge b's point to edge a's
  };
  Hit closest(const double* x, uint32_t a, uint32_t b) const;
  bool neighbours(uint32_t a, uint32_t b) const;
  void sort(const double* x);
  bool needs_sort(const double* x, double largest_step);

  const ContactDefinition& c_;
  ContactEdges edges_;
  std::vector<int32_t> body_;              // per edge: its rigid body, -1 none or mixed (empty: no rigid bodies)
  tsl::robin_map<uint32_t, std::vector<uint32_t>> near_;  // node row -> rows one mesh link away, sorted
  std::vector<uint32_t> rows_;             // distinct edge node rows
  std::vector<double> x_sorted_;           // their coordinates at the last sort
  std::vector<std::pair<uint32_t, uint32_t>> pairs_;
  std::vector<Hit> hits_;
  tsl::robin_map<uint64_t, double> tracked_;  // pair (a << 32 | b) -> tracked initial overlap
  double margin_ = 0;
  int64_t sorts_ = 0;
  double moved_ = 0;  // upper bound of twice the largest displacement since the sort
  double search_seconds_ = 0;
  std::vector<NodalForce> current_, previous_;
  double resultant_[3] = {0, 0, 0};
};

// Pairs (i < j, ascending) of boxes that overlap, boundaries included:
// CGAL's box_self_intersection_d (cgal_box_search.cpp). lo, hi: 3 a box.
std::vector<std::pair<uint32_t, uint32_t>> overlapping_box_pairs(const std::vector<double>& lo, const std::vector<double>& hi);

}  // namespace rigkit::solver
