#pragma once
// When a loop is worth a parallel region. Below this many nodes (or element
// chunks) the fork/join costs more than the loop: measured 15 us per cycle
// on one thread against 340 us on two for a 12-node model on a loaded
// two-core machine.
#include <cstddef>

namespace rigkit::solver {

inline constexpr size_t kParallelNodes = 20000;

// A contact's slave node costs far more than a node update (its candidate
// segments' projections and its response), so its loop pays from fewer.
inline constexpr size_t kParallelContactNodes = 2000;

}  // namespace rigkit::solver
