#include "contact/segment_projection.hpp"

#include <cmath>

namespace rigkit::solver {

namespace {

struct V {
  double x, y, z;
};
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator*(double s, V a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V at(const double* x, uint32_t r) { return {x[3 * size_t(r)], x[3 * size_t(r) + 1], x[3 * size_t(r) + 2]}; }

// Closest point of triangle abc to p as barycentric weights (u, v, w) of a, b, c;
// `edge` tells whether it lies on edge bc... (any edge or corner) of the triangle.
struct TriPoint {
  double u, v, w;
  int region;  // 0 face, 1 edge ab, 2 edge bc, 3 edge ca, 4/5/6 corners a/b/c
};

TriPoint closest_on_triangle(V p, V a, V b, V c) {
  const V ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {1, 0, 0, 4};
  const V bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {0, 1, 0, 5};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return {1 - t, t, 0, 1};
  }
  const V cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {0, 0, 1, 6};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return {1 - t, 0, t, 3};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - t, t, 2};
  }
  const double denom = 1 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1 - v - w, v, w, 0};
}

}  // namespace

Projection project(const double* x, const uint32_t* n, const double pp[3]) {
  const V p{pp[0], pp[1], pp[2]};
  const V x1 = at(x, n[0]), x2 = at(x, n[1]), x3 = at(x, n[2]), x4 = at(x, n[3]);
  Projection out;
  V normal = n[3] == n[2] ? cross(x2 - x1, x3 - x1) : cross(x3 - x1, x4 - x2);
  const double len = std::sqrt(dot(normal, normal));
  if (len > 0) normal = (1 / len) * normal;
  out.normal[0] = normal.x;
  out.normal[1] = normal.y;
  out.normal[2] = normal.z;
  double best = -1;
  V point{0, 0, 0};
  if (n[3] == n[2]) {
    const TriPoint t = closest_on_triangle(p, x1, x2, x3);
    point = t.u * x1 + t.v * x2 + t.w * x3;
    out.weight[0] = t.u;
    out.weight[1] = t.v;
    out.weight[2] = t.w;
    out.interior = t.region == 0;
  } else {
    // Four triangles (corner k, corner k+1, centroid); an edge towards the
    // centroid is inside the quadrilateral, only the outer edge is its boundary.
    const V corner[4] = {x1, x2, x3, x4};
    const V centre = 0.25 * (x1 + x2 + x3 + x4);
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) % 4;
      const TriPoint t = closest_on_triangle(p, corner[k], corner[k1], centre);
      const V q = t.u * corner[k] + t.v * corner[k1] + t.w * centre;
      const V d = p - q;
      const double dist = dot(d, d);
      if (best >= 0 && dist >= best) continue;
      best = dist;
      point = q;
      for (double& w : out.weight) w = 0.25 * t.w;
      out.weight[k] += t.u;
      out.weight[k1] += t.v;
      // On the outer edge (ab) or its corners: the quadrilateral's boundary.
      out.interior = !(t.region == 1 || t.region == 4 || t.region == 5);
    }
  }
  out.point[0] = point.x;
  out.point[1] = point.y;
  out.point[2] = point.z;
  const V d = p - point;
  out.distance = std::sqrt(dot(d, d));
  out.normal_gap = dot(d, normal);
  return out;
}

}  // namespace rigkit::solver
