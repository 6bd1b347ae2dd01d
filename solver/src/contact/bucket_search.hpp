#pragma once
// Broad phase of the contact search: a bucket sort of the master segments
// into a uniform grid, queried with each slave node.
//
// Each segment's box, grown by the pair's contact distance and the search
// margin, goes into every cell it overlaps; a slave node's candidates are
// the segments of its cell whose grown box holds it. The sort stays valid
// while no node has moved by more than the margin in total: re-sort when
// the largest slave displacement plus the largest master displacement since
// the last sort reaches the margin (the motion criterion OpenRadioss's
// TYPE7 notes describe), never at a fixed interval.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "contact/contact_surface.hpp"
#include "contact/segment_projection.hpp"

namespace rigkit::solver {

struct Candidates {
  std::vector<uint32_t> offset;   // slave i's candidates are segment[offset[i] .. offset[i+1]), ascending
  std::vector<uint32_t> segment;
};

// The candidate of slave i (node row `row`) nearest to it within
// tolerance(k) of segment k, not one of its own segments: its index, or -1;
// `hit` gets its projection. Ties and tiebreaks find where a node belongs so.
template <class Tolerance>
int64_t nearest_candidate(const double* x, const MasterSegments& m, const Candidates& c, size_t i, uint32_t row,
                          Tolerance tolerance, Projection& hit) {
  int64_t nearest = -1;
  double best = 1e300;
  for (uint32_t q = c.offset[i]; q < c.offset[i + 1]; ++q) {
    const uint32_t k = c.segment[q];
    const uint32_t* n = &m.nodes[4 * size_t(k)];
    if (segment_has(n, row)) continue;
    const Projection pr = project(x, n, x + 3 * size_t(row));
    if (pr.distance > tolerance(k) || pr.distance >= best) continue;
    best = pr.distance;
    hit = pr;
    nearest = k;
  }
  return nearest;
}

// Each segment's box at x, grown by its and the thickest slave's contact
// half-thickness and by the margin (3 values a segment in lo and hi); the
// mean extent of the boxes is returned (the bucket sort's cell size).
double grown_boxes(const double* x, const MasterSegments& m, const SlaveNodes& s, double margin, std::vector<double>& lo,
                   std::vector<double>& hi);

// The same candidates by CGAL's box_intersection_d (Zomorodian &
// Edelsbrunner's streamed segment tree; cgal_box_search.cpp, the one
// translation unit with CGAL): bench/contact measures it against the
// bucket sort, which the contact uses (it was the faster, see there).
void box_intersection_candidates(const double* x, const MasterSegments& m, const SlaveNodes& s, double margin,
                                 Candidates& out);

class BucketSearch {
 public:
  // Sorts at coordinates x and fills the candidates of every slave node.
  void sort(const double* x, const MasterSegments& m, const SlaveNodes& s, double margin, Candidates& out);
  // True when the nodes moved far enough since the last sort that a pair
  // now within reach may be missing. `largest_step`: no node moved more
  // over the last step; while twice their sum since the sort (or since the
  // last exact check) stays below the margin, the nodes are not looked at.
  bool needs_sort(const double* x, const SlaveNodes& s, double largest_step);
  int64_t sorts() const { return sorts_; }

 private:
  double margin_ = 0;
  std::vector<double> x_slave_, x_master_;  // coordinates at the last sort
  std::vector<uint32_t> master_rows_;       // distinct master node rows
  int64_t sorts_ = 0;
  double moved_ = 0;  // upper bound of the largest slave plus the largest master displacement since the sort
};

}  // namespace rigkit::solver
