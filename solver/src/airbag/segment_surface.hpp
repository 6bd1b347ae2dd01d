#pragma once
// The closed surface of a control volume: quadrilateral segments (four node
// rows; a triangle repeats its third node), normals pointing out of the gas.
//
// The enclosed volume comes from the divergence theorem,
//   V = (1/3) sum over segments of c . A,
// with c the mean of the segment's nodes and A = (x3 - x1) x (x4 - x2) / 2
// its area vector (the exact integral of n dA over a bilinear quad, and
// the triangle's area vector when x4 = x3). Because neighbouring segments
// share straight edges, the area vectors of a closed surface sum to zero,
// so V does not depend on where the origin is.
//
// A uniform pressure p pushes every segment along +A: each of its nodes
// gets p A / 4 (p A / 3 for a triangle), the one-point rule explicit
// codes use for segment pressure. For flat segments this is p dV/dx, so
// the pressure's work equals the integral of p dV (a closed bag at rest
// has zero net force).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/segments.hpp"

namespace rigkit::solver {


// Enclosed volume of the surface at coordinates x (3 per node row).
double enclosed_volume(const SegmentSurface& s, const double* x);
// Total area of the segments (the sum of |A|).
double surface_area(const SegmentSurface& s, const double* x);
// Adds the nodal forces of pressure p on every segment to f (3 per node row).
void add_pressure_forces(const SegmentSurface& s, const double* x, double p, double* f);

}  // namespace rigkit::solver
