#pragma once
// Geometry of one 4-node shell in its co-rotational frame (Belytschko-Tsay):
// e3 along the cross product of the diagonals, e1 along side 1-2 projected
// on the element plane, e2 = e3 x e1. Nodes are projected on that plane
// (warping out of it is ignored, as in ELFORM 2 without BWC warping
// correction), and the one-point in-plane derivatives B1 = dN/dx, B2 = dN/dy
// are those of the bilinear quad at its centre. Degenerate quads (node 3 ==
// node 4) go through the same formulas: the derivatives are then those of
// the linear triangle.
#include <cmath>

namespace rigkit::solver::shell {

struct Frame {
  double e[3][3];        // rows: e1, e2, e3 in global components
  double xl[4], yl[4];   // projected local coordinates about the centroid
  double area;           // projected area
  double b1[4], b2[4];   // dN_I/dx, dN_I/dy at the centre
};

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// x: 4 nodes x 3 coordinates. Returns false for a collapsed element.
// Written with two independent square roots and one division: e3 = c / |c|
// with c the diagonals' cross product, e1 along u = |c|^2 (r21 - (r21 . e3)
// e3) = (c . c) r21 - (r21 . c) c, which needs no root; and the projected
// area, x31 y42 - x42 y31 = (r31 x r42) . e3 = |c|, gives 1 / (2A) = 1 / |c|.
// (Normalising e3, then e1, then dividing by 2A put three divisions and two
// roots in one chain.)
inline bool make_frame(const double x[4][3], Frame& f) {
  double r31[3], r42[3], r21[3];
  for (int k = 0; k < 3; ++k) {
    r31[k] = x[2][k] - x[0][k];
    r42[k] = x[3][k] - x[1][k];
    r21[k] = x[1][k] - x[0][k];
  }
  const double c[3] = {r31[1] * r42[2] - r31[2] * r42[1], r31[2] * r42[0] - r31[0] * r42[2],
                       r31[0] * r42[1] - r31[1] * r42[0]};
  const double cc = dot3(c, c), r21c = dot3(r21, c);
  if (!(cc > 0)) return false;
  const double u[3] = {cc * r21[0] - r21c * c[0], cc * r21[1] - r21c * c[1], cc * r21[2] - r21c * c[2]};
  const double uu = dot3(u, u);
  if (!(uu > 0)) return false;
  const double n3 = std::sqrt(cc), n1 = std::sqrt(uu);
  const double inv = 1 / (n3 * n1);
  const double inv3 = n1 * inv, inv1 = n3 * inv;  // 1 / |c|, 1 / |u|
  double* e1 = f.e[0];
  double* e2 = f.e[1];
  double* e3 = f.e[2];
  for (int k = 0; k < 3; ++k) {
    e3[k] = c[k] * inv3;
    e1[k] = u[k] * inv1;
  }
  e2[0] = e3[1] * e1[2] - e3[2] * e1[1];
  e2[1] = e3[2] * e1[0] - e3[0] * e1[2];
  e2[2] = e3[0] * e1[1] - e3[1] * e1[0];

  double centre[3];
  for (int k = 0; k < 3; ++k) centre[k] = 0.25 * (x[0][k] + x[1][k] + x[2][k] + x[3][k]);
  for (int i = 0; i < 4; ++i) {
    const double d[3] = {x[i][0] - centre[0], x[i][1] - centre[1], x[i][2] - centre[2]};
    f.xl[i] = dot3(e1, d);
    f.yl[i] = dot3(e2, d);
  }
  const double x31 = f.xl[2] - f.xl[0], x42 = f.xl[3] - f.xl[1];
  const double y31 = f.yl[2] - f.yl[0], y42 = f.yl[3] - f.yl[1];
  f.area = 0.5 * n3;
  f.b1[0] = -y42 * inv3;
  f.b1[1] = y31 * inv3;
  f.b1[2] = y42 * inv3;
  f.b1[3] = -y31 * inv3;
  f.b2[0] = x42 * inv3;
  f.b2[1] = -x31 * inv3;
  f.b2[2] = -x42 * inv3;
  f.b2[3] = x31 * inv3;
  return true;
}

// A Cauchy stress in global axes (Voigt xx yy zz xy yz zx) in the frame's
// axes, s_ab = e_a . sigma e_b, in the shell's order xx yy xy yz zx; the
// through-thickness normal stress s_33, which a plane-stress point cannot
// hold, is returned.
inline double stress_in_frame(const Frame& f, const double global[6], double local[5]) {
  const double m[3][3] = {{global[0], global[3], global[5]}, {global[3], global[1], global[4]},
                          {global[5], global[4], global[2]}};
  double me[3][3];  // me[b] = sigma e_b
  for (int b = 0; b < 3; ++b)
    for (int i = 0; i < 3; ++i) me[b][i] = dot3(m[i], f.e[b]);
  local[0] = dot3(f.e[0], me[0]);
  local[1] = dot3(f.e[1], me[1]);
  local[2] = dot3(f.e[0], me[1]);
  local[3] = dot3(f.e[1], me[2]);
  local[4] = dot3(f.e[2], me[0]);
  return dot3(f.e[2], me[2]);
}

// The inverse of stress_in_frame: the global Cauchy stress (Voigt xx yy zz
// xy yz zx) of a plane-stress point whose frame stresses are `local` (xx yy
// xy yz zx, s_33 = 0): sigma = sum_ab s_ab e_a (x) e_b.
inline void stress_to_global(const Frame& f, const double local[5], double global[6]) {
  const double s[3][3] = {{local[0], local[2], local[4]}, {local[2], local[1], local[3]}, {local[4], local[3], 0}};
  double m[3][3] = {};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (s[a][b] != 0)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) m[i][j] += s[a][b] * f.e[a][i] * f.e[b][j];
  global[0] = m[0][0];
  global[1] = m[1][1];
  global[2] = m[2][2];
  global[3] = m[0][1];
  global[4] = m[1][2];
  global[5] = m[2][0];
}

}  // namespace rigkit::solver::shell
