#pragma once
// Small decks the contact tests share: columns of cubic hexes along z and
// the momentum velocity of a column from its node histories.
#include <fmt/format.h>
#include <string>

#include <catch2/catch.hpp>

#include "rigkit/core/deck.hpp"
#include "rigkit/solver/run.hpp"

namespace rigkit::solver::test {

// Runs deck text with histories every `history_interval` (and of
// `history_nodes`), and requires that it completed.
inline RunResult run_to_completion(const std::string& deck, double history_interval,
                                   std::vector<int64_t> history_nodes = {}) {
  RunOptions opt;
  opt.history_interval = history_interval;
  opt.history_nodes = std::move(history_nodes);
  RunResult r = run(Deck::parse(deck), opt);
  INFO(r.stop_reason);
  REQUIRE(r.status == RunResult::Status::Completed);
  return r;
}

// A column of `n` cubic hex elements of size a along z, its bottom at z0,
// nodes from `first_node` (four per layer), elements from `first_element`, part `pid`.
inline std::string column(int n, double a, double z0, int first_node, int first_element, int pid) {
  std::string s = "*NODE\n";
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j < 4; ++j)
      s += fmt::format("{}, {}, {}, {}\n", first_node + 4 * k + j, (j == 1 || j == 2) ? a : 0.0, j >= 2 ? a : 0.0, z0 + k * a);
  s += "*ELEMENT_SOLID\n";
  for (int k = 0; k < n; ++k) {
    const int b = first_node + 4 * k, t = b + 4;
    s += fmt::format("{}, {}, {}, {}, {}, {}, {}, {}, {}, {}\n", first_element + k, pid, b, b + 1, b + 2, b + 3, t, t + 1,
                     t + 2, t + 3);
  }
  return s;
}

// A box of n x n x n hexes, side `size`, its corner at (0, 0, z0); node
// (i, j, k) is first_node + i + (n + 1) (j + (n + 1) k).
struct HexBox {
  int n = 1, first_node = 1;
  double size = 1, z0 = 0;
  int node(int i, int j, int k) const { return first_node + i + (n + 1) * (j + (n + 1) * k); }
  double z(int k) const { return z0 + size * k / n; }
  double h() const { return size / n; }
};

inline std::string hex_box(const HexBox& b, int first_element, int pid) {
  std::string s = "*NODE\n";
  for (int k = 0; k <= b.n; ++k)
    for (int j = 0; j <= b.n; ++j)
      for (int i = 0; i <= b.n; ++i) s += fmt::format("{}, {}, {}, {}\n", b.node(i, j, k), b.h() * i, b.h() * j, b.z(k));
  s += "*ELEMENT_SOLID\n";
  int e = first_element;
  for (int k = 0; k < b.n; ++k)
    for (int j = 0; j < b.n; ++j)
      for (int i = 0; i < b.n; ++i)
        s += fmt::format("{}, {}, {}, {}, {}, {}, {}, {}, {}, {}\n", e++, pid, b.node(i, j, k), b.node(i + 1, j, k),
                         b.node(i + 1, j + 1, k), b.node(i, j + 1, k), b.node(i, j, k + 1), b.node(i + 1, j, k + 1),
                         b.node(i + 1, j + 1, k + 1), b.node(i, j + 1, k + 1));
  return s;
}

// The momentum velocity (z) of the column of `n` elements whose nodes start
// at `first_node`: nodal velocities weighted by lumped mass (the two end
// layers carry half an element's mass).
inline double column_velocity_z(const RunResult& r, size_t sample, int first_node, int n) {
  const int last = first_node + 4 * (n + 1) - 1;
  double mv = 0, m = 0;
  for (const NodeHistory& h : r.nodes) {
    if (h.node_id < first_node || h.node_id > last) continue;
    const double w = (h.node_id < first_node + 4 || h.node_id > last - 4) ? 0.5 : 1.0;
    mv += w * h.vz[sample];
    m += w;
  }
  return m > 0 ? mv / m : 0.0;
}

}  // namespace rigkit::solver::test
