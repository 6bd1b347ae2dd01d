// The contact broad phases by CGAL's box_intersection_d, the one place
// rigkit compiles CGAL (it is slow to compile). Slave nodes are degenerate
// boxes; a pair is a candidate when the node lies in the segment's grown
// box, boundary included (CLOSED topology), as in the bucket sort.
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <utility>

#include "contact/bucket_search.hpp"
#include "contact/edge_contact.hpp"

namespace rigkit::solver {

namespace {

using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;

}  // namespace

void box_intersection_candidates(const double* x, const MasterSegments& m, const SlaveNodes& s, double margin,
                                 Candidates& out) {
  std::vector<double> lo, hi;
  grown_boxes(x, m, s, margin, lo, hi);
  std::vector<Box> segments, nodes;
  segments.reserve(m.size_count());
  nodes.reserve(s.rows.size());
  for (size_t k = 0; k < m.size_count(); ++k) segments.emplace_back(&lo[3 * k], &hi[3 * k], k);
  for (size_t i = 0; i < s.rows.size(); ++i) {
    double p[3] = {x[3 * size_t(s.rows[i])], x[3 * size_t(s.rows[i]) + 1], x[3 * size_t(s.rows[i]) + 2]};
    nodes.emplace_back(p, p, i);
  }
  std::vector<std::pair<uint32_t, uint32_t>> pairs;  // (slave, segment)
  CGAL::box_intersection_d(
      segments.begin(), segments.end(), nodes.begin(), nodes.end(),
      [&](const Box& seg, const Box& node) { pairs.emplace_back(uint32_t(node.handle()), uint32_t(seg.handle())); },
      std::ptrdiff_t(10), CGAL::Box_intersection_d::CLOSED, CGAL::Box_intersection_d::BIPARTITE);
  std::sort(pairs.begin(), pairs.end());
  out.offset.assign(s.rows.size() + 1, 0);
  out.segment.resize(pairs.size());
  for (size_t q = 0; q < pairs.size(); ++q) {
    out.segment[q] = pairs[q].second;
    ++out.offset[pairs[q].first + 1];
  }
  for (size_t i = 0; i < s.rows.size(); ++i) out.offset[i + 1] += out.offset[i];
}

}  // namespace rigkit::solver

namespace rigkit::solver {

std::vector<std::pair<uint32_t, uint32_t>> overlapping_box_pairs(const std::vector<double>& lo, const std::vector<double>& hi) {
  std::vector<Box> boxes;
  boxes.reserve(lo.size() / 3);
  for (size_t i = 0; i < lo.size() / 3; ++i) {
    double l[3] = {lo[3 * i], lo[3 * i + 1], lo[3 * i + 2]}, h[3] = {hi[3 * i], hi[3 * i + 1], hi[3 * i + 2]};
    boxes.emplace_back(l, h, i);
  }
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  CGAL::box_self_intersection_d(
      boxes.begin(), boxes.end(),
      [&](const Box& a, const Box& b) {
        const auto i = uint32_t(a.handle()), j = uint32_t(b.handle());
        pairs.emplace_back(std::min(i, j), std::max(i, j));
      },
      std::ptrdiff_t(10), CGAL::Box_intersection_d::CLOSED);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace rigkit::solver
