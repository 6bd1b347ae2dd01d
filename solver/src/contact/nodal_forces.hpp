#pragma once
// The forces an interface put on nodes this cycle, kept so that its work
// over the step can be taken by the trapezoid rule (as external work is):
// W = sum over last cycle's and this cycle's forces of f . dx / 2.
#include <cstdint>
#include <vector>

namespace rigkit::solver {

struct NodalForce {
  uint32_t row;
  double f[3];
};

// Adds each force to f (3 per node row), in list order (deterministic).
inline void scatter(const std::vector<NodalForce>& forces, double* f) {
  for (const NodalForce& c : forces)
    for (int d = 0; d < 3; ++d) f[3 * size_t(c.row) + size_t(d)] += c.f[d];
}

// The work of the forces over the step dx (3 per node row), trapezoid rule.
inline double trapezoid_work(const std::vector<NodalForce>& previous, const std::vector<NodalForce>& current,
                             const double* dx) {
  double w = 0;
  for (const auto* list : {&previous, &current})
    for (const NodalForce& c : *list)
      for (int d = 0; d < 3; ++d) w += 0.5 * c.f[d] * dx[3 * size_t(c.row) + size_t(d)];
  return w;
}

}  // namespace rigkit::solver
