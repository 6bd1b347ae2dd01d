#include "contact/bucket_search.hpp"

#include <algorithm>
#include <cmath>
#include <tsl/robin_map.h>

#include "model/parallel.hpp"

namespace rigkit::solver {

namespace {

uint64_t cell_key(int64_t i, int64_t j, int64_t k) {
  // 21 bits a coordinate (2 million cells a direction), offset to be positive.
  constexpr int64_t off = 1 << 20;
  return (uint64_t(i + off) & 0x1FFFFF) | ((uint64_t(j + off) & 0x1FFFFF) << 21) | ((uint64_t(k + off) & 0x1FFFFF) << 42);
}

// The cell keys pack three coordinates in bit fields, so the identity hash
// would put every cell of a column in the same bucket: mix the bits first
// (splitmix64's finaliser).
struct CellHash {
  size_t operator()(uint64_t k) const {
    k ^= k >> 30;
    k *= 0xbf58476d1ce4e5b9ULL;
    k ^= k >> 27;
    k *= 0x94d049bb133111ebULL;
    k ^= k >> 31;
    return size_t(k);
  }
};

}  // namespace

double grown_boxes(const double* x, const MasterSegments& m, const SlaveNodes& s, double margin, std::vector<double>& lo,
                   std::vector<double>& hi) {
  const size_t ns = m.size_count();
  double max_slave_half = 0;
  for (double h : s.half_thickness) max_slave_half = std::max(max_slave_half, h);
  lo.resize(3 * ns);
  hi.resize(3 * ns);
  double extent = 0;
  for (size_t k = 0; k < ns; ++k) {
    const double grow = m.half_thickness[k] + max_slave_half + margin;
    for (int d = 0; d < 3; ++d) {
      double a = x[3 * size_t(m.nodes[4 * k]) + size_t(d)], b = a;
      for (int i = 1; i < 4; ++i) {
        const double v = x[3 * size_t(m.nodes[4 * k + size_t(i)]) + size_t(d)];
        a = std::min(a, v);
        b = std::max(b, v);
      }
      lo[3 * k + size_t(d)] = a - grow;
      hi[3 * k + size_t(d)] = b + grow;
      extent += (b - a + 2 * grow) / double(3 * ns);
    }
  }
  return extent;
}

void BucketSearch::sort(const double* x, const MasterSegments& m, const SlaveNodes& s, double margin, Candidates& out) {
  ++sorts_;
  margin_ = margin;
  moved_ = 0;
  const size_t ns = m.size_count();
  // Grown boxes of the segments, and the cell size: the mean box extent.
  std::vector<double> lo, hi;
  const double extent = grown_boxes(x, m, s, margin, lo, hi);
  const double cell = extent > 0 ? extent : 1.0;
  // Cell -> segments, as a sorted list of (cell, segment) pairs.
  std::vector<std::pair<uint64_t, uint32_t>> pairs;
  pairs.reserve(ns * 4);
  for (size_t k = 0; k < ns; ++k) {
    int64_t a[3], b[3];
    for (int d = 0; d < 3; ++d) {
      a[d] = int64_t(std::floor(lo[3 * k + size_t(d)] / cell));
      b[d] = int64_t(std::floor(hi[3 * k + size_t(d)] / cell));
    }
    for (int64_t i = a[0]; i <= b[0]; ++i)
      for (int64_t j = a[1]; j <= b[1]; ++j)
        for (int64_t l = a[2]; l <= b[2]; ++l) pairs.emplace_back(cell_key(i, j, l), uint32_t(k));
  }
  std::sort(pairs.begin(), pairs.end());
  tsl::robin_map<uint64_t, std::pair<uint32_t, uint32_t>, CellHash> cells;
  cells.reserve(pairs.size() / 2 + 1);
  for (size_t p = 0; p < pairs.size();) {
    size_t q = p;
    while (q < pairs.size() && pairs[q].first == pairs[p].first) ++q;
    cells.emplace(pairs[p].first, std::make_pair(uint32_t(p), uint32_t(q)));
    p = q;
  }
  out.offset.assign(s.rows.size() + 1, 0);
  out.segment.clear();
  for (size_t i = 0; i < s.rows.size(); ++i) {
    const double* p = x + 3 * size_t(s.rows[i]);
    const uint64_t key = cell_key(int64_t(std::floor(p[0] / cell)), int64_t(std::floor(p[1] / cell)), int64_t(std::floor(p[2] / cell)));
    if (auto it = cells.find(key); it != cells.end()) {
      for (uint32_t q = it->second.first; q < it->second.second; ++q) {
        const uint32_t k = pairs[q].second;
        bool inside = true;
        for (int d = 0; d < 3 && inside; ++d) inside = p[d] >= lo[3 * k + size_t(d)] && p[d] <= hi[3 * k + size_t(d)];
        if (inside) out.segment.push_back(k);
      }
    }
    out.offset[i + 1] = uint32_t(out.segment.size());
  }
  // Where everything was, for the motion criterion.
  x_slave_.resize(3 * s.rows.size());
  for (size_t i = 0; i < s.rows.size(); ++i)
    for (int d = 0; d < 3; ++d) x_slave_[3 * i + size_t(d)] = x[3 * size_t(s.rows[i]) + size_t(d)];
  if (master_rows_.empty()) {
    master_rows_ = m.nodes;
    std::sort(master_rows_.begin(), master_rows_.end());
    master_rows_.erase(std::unique(master_rows_.begin(), master_rows_.end()), master_rows_.end());
  }
  x_master_.resize(3 * master_rows_.size());
  for (size_t i = 0; i < master_rows_.size(); ++i)
    for (int d = 0; d < 3; ++d) x_master_[3 * i + size_t(d)] = x[3 * size_t(master_rows_[i]) + size_t(d)];
}

bool BucketSearch::needs_sort(const double* x, const SlaveNodes& s, double largest_step) {
  if (sorts_ == 0) return true;
  moved_ += 2 * largest_step;
  if (moved_ < margin_) return false;
  auto largest = [x](const std::vector<uint32_t>& rows, const std::vector<double>& then) {
    double worst = 0;
    const long long n = (long long)rows.size();
#pragma omp parallel for schedule(static) reduction(max : worst) if (rows.size() >= kParallelNodes)
    for (long long q = 0; q < n; ++q) {
      const size_t i = size_t(q);
      double d2 = 0;
      for (int d = 0; d < 3; ++d) {
        const double u = x[3 * size_t(rows[i]) + size_t(d)] - then[3 * i + size_t(d)];
        d2 += u * u;
      }
      worst = std::max(worst, d2);
    }
    return std::sqrt(worst);
  };
  moved_ = largest(s.rows, x_slave_) + largest(master_rows_, x_master_);
  return moved_ >= margin_;
}

}  // namespace rigkit::solver
