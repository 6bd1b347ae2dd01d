// *INITIAL_STRESS_SHELL and *INITIAL_STRESS_SOLID read as the starting
// state, against closed forms:
//   - the first force evaluation of a prestressed element: its edge (face)
//     forces are sigma0 times the edge (face) area, and stay so while it
//     cannot deform;
//   - a rotated element given the rotated global stress exerts the rotated
//     forces and moments of the unrotated one (the shell's frame transform);
//   - shell cards go to the Gauss point their T names, whatever their order;
//   - released free, the prestress springs back: the kinetic energy that
//     appears is the strain energy sigma0^2 V / (2E), and the internal
//     energy starts at 0 and falls by as much (LS-DYNA's bookkeeping);
//   - a prestressed element between fixed ends and a stress-free neighbour
//     settles where both carry sigma0 / 2: the shared nodes move by
//     sigma0 L / (2E), in the element's own axes when the strip is rotated;
//   - MAT_024 started at an EPS beyond a curve point stays elastic up to the
//     hardened yield stress;
//   - the layouts and elements that are refused name their field.
// Materials have nu = 0 where a uniaxial closed form needs it (no Poisson
// coupling between the two in-plane stretch modes).
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "../../../solver/src/material/piecewise_linear_plasticity.hpp"
#include "../../../solver/src/solid/solid_hex.hpp"
#include "curve/curve_table.hpp"
#include "model/controls.hpp"
#include "model/initial_stress.hpp"
#include "model/model.hpp"
#include "rigkit/core/deck.hpp"
#include "rigkit/core/resolve.hpp"
#include "rigkit/solver/run.hpp"
#include "initial_stress_support.hpp"
#include "test_shell_support.hpp"

using namespace rigkit;
using namespace rigkit::solver::stress_fixture;
using namespace rigkit::solver;

namespace {

using Rotation = std::array<std::array<double, 3>, 3>;

constexpr double kIdentity[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const double kInvSqrt3 = 1 / std::sqrt(3.0);

// Rotation by `angle` about the axis (1, 2, 3) (Rodrigues): no element
// axis stays on a global one.
Rotation general_rotation(double angle = 0.7) {
  const double n0 = 1, n1 = 2, n2 = 3, len = std::sqrt(n0 * n0 + n1 * n1 + n2 * n2);
  const double n[3] = {n0 / len, n1 / len, n2 / len};
  const double c = std::cos(angle), s = std::sin(angle);
  Rotation r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double cross = i == j ? 0 : (((j - i + 3) % 3 == 1) ? -1 : 1) * n[3 - i - j];
      r[size_t(i)][size_t(j)] = c * kIdentity[i][j] + (1 - c) * n[i] * n[j] + s * cross;
    }
  return r;
}

Rotation no_rotation() {
  Rotation r{};
  for (int i = 0; i < 3; ++i) r[size_t(i)][size_t(i)] = 1;
  return r;
}

std::array<double, 3> rotate(const Rotation& r, const double p[3]) {
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[size_t(i)] += r[size_t(i)][size_t(j)] * p[j];
  return out;
}

// R sigma R^T in Voigt order xx yy zz xy yz zx.
std::array<double, 6> rotate_stress(const Rotation& r, const double s[6]) {
  const double m[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
  double out[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) out[i][j] += r[size_t(i)][size_t(k)] * m[k][l] * r[size_t(j)][size_t(l)];
  return {out[0][0], out[1][1], out[2][2], out[0][1], out[1][2], out[2][0]};
}

std::string stress_card(const std::array<double, 6>& s, double eps = 0) {
  return fmt::format("{:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}\n", s[0], s[1], s[2], s[3], s[4],
                     s[5], eps);
}

std::string shell_card(double t, const std::array<double, 6>& s, double eps = 0) {
  return fmt::format("{:.17g}, ", t) + stress_card(s, eps);
}

double final_coordinate(const RunResult& r, int64_t node, int axis) {
  for (size_t i = 0; i < r.final_node_id.size(); ++i)
    if (r.final_node_id[i] == node) return r.final_xyz[3 * i + size_t(axis)];
  FAIL("node " << node << " is not in the final state");
  return 0;
}

// Consistent units, not special: E = 1000, rho = 1, so c = sqrt(E / rho) ~ 31.6.
constexpr double kE = 1000.0, kRho = 1.0, kSigma0 = 1.0;

// Two shells (or two hexes) of side 1 along the local x axis, the strip
// rotated by r. Element 1 spans x in [0, 1], element 2 [1, 2]. ends_fixed:
// the nodes at x = 0 and x = 2 have TC = 7.
std::string shell_strip(const Rotation& r, bool ends_fixed, int elements, const std::string& extra) {
  std::string d = "*KEYWORD\n*NODE\n";
  const int columns = elements + 1;
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < columns; ++col) {
      const double p[3] = {double(col), double(row), 0};
      const auto x = rotate(r, p);
      const bool end = col == 0 || col == elements;
      d += fmt::format("{}, {:.17g}, {:.17g}, {:.17g}, {}, 0\n", row * columns + col + 1, x[0], x[1], x[2],
                       ends_fixed && end ? 7 : 0);
    }
  d += "*ELEMENT_SHELL\n";
  for (int e = 0; e < elements; ++e)
    d += fmt::format("{}, 1, {}, {}, {}, {}\n", e + 1, e + 1, e + 2, columns + e + 2, columns + e + 1);
  d += fmt::format("*PART\nstrip\n1, 1, 1\n*SECTION_SHELL\n1, 2, 1.0, 2\n0.1, 0.1, 0.1, 0.1\n*MAT_ELASTIC\n1, {}, {}, 0.0\n",
                   kRho, kE);
  return d + extra;
}

std::string solid_strip(const Rotation& r, bool ends_fixed, int elements, int elform, const std::string& extra) {
  std::string d = "*KEYWORD\n*NODE\n";
  const int columns = elements + 1;
  // Node (col, j, k) has ID 1 + col + columns * (j + 2 k).
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int col = 0; col < columns; ++col) {
        const double p[3] = {double(col), double(j), double(k)};
        const auto x = rotate(r, p);
        const bool end = col == 0 || col == elements;
        d += fmt::format("{}, {:.17g}, {:.17g}, {:.17g}, {}, 0\n", 1 + col + columns * (j + 2 * k), x[0], x[1], x[2],
                         ends_fixed && end ? 7 : 0);
      }
  d += "*ELEMENT_SOLID\n";
  auto id = [&](int col, int j, int k) { return 1 + col + columns * (j + 2 * k); };
  for (int e = 0; e < elements; ++e)
    d += fmt::format("{}, 1, {}, {}, {}, {}, {}, {}, {}, {}\n", e + 1, id(e, 0, 0), id(e + 1, 0, 0), id(e + 1, 1, 0),
                     id(e, 1, 0), id(e, 0, 1), id(e + 1, 0, 1), id(e + 1, 1, 1), id(e, 1, 1));
  d += fmt::format("*PART\nblock\n1, 1, 1\n*SECTION_SOLID\n1, {}\n*MAT_ELASTIC\n1, {}, {}, 0.0\n", elform, kRho, kE);
  return d + extra;
}

// Damped settle to a kinetic-energy ratio of 1e-14 (displacement residual
// ~1e-7 of the motion), then a transient of a few cycles, at TSSFAC 0.9.
RunOptions settle_options() {
  RunOptions o;
  o.settle = Settle::Damped;
  o.damped_settle_fraction = 0.2;
  return o;
}
const std::string kSettleControls =
    "*CONTROL_DYNAMIC_RELAXATION\n50, 1.0e-12, 0.995, 2000.0\n*CONTROL_TIMESTEP\n0.0, 0.9\n"
    "*CONTROL_TERMINATION\n1.0e-4\n*END\n";


}  // namespace

TEST_CASE("a prestressed shell pushes on its nodes with sigma0 times the edge area, and keeps doing so",
          "[initial_stress][shell]") {
  // Square of side a = 2, t = 0.1, sigma_xx = sigma0 at both points: the
  // nodes at x = a together carry -sigma0 t a (the element pulls them in),
  // those at x = 0 +sigma0 t a; nothing along y or z, no moments.
  const double a = 2, t = 0.1, s0 = 250;
  auto c = test::unit_square(a);
  c.build(BlockInput{}, t);
  REQUIRE(c.block->stress_points() == 2);
  const double s[6] = {s0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 2; ++k) CHECK(c.block->set_initial_stress(0, k, s, 0.0, c.x.data()) == 0.0);
  c.step(0.0);
  const std::vector<double> first = c.fe;
  double right[6], right2[6], left[6], left2[6];
  c.node_load(1, right);
  c.node_load(2, right2);
  c.node_load(0, left);
  c.node_load(3, left2);
  const double edge = s0 * t * a;
  CHECK(right[0] + right2[0] == Approx(-edge).epsilon(1e-12));
  CHECK(left[0] + left2[0] == Approx(edge).epsilon(1e-12));
  CHECK(right[0] == Approx(right2[0]).epsilon(1e-12));
  for (int k : {1, 2, 3, 4, 5}) CHECK(std::abs(right[k]) + std::abs(left[k]) < 1e-12 * edge);
  // Held still (v = 0) it cannot deform: the same forces, bit for bit, for 1000 steps.
  for (int n = 0; n < 1000; ++n) c.step(1e-6);
  CHECK(c.fe == first);
}

TEST_CASE("a prestressed hex pushes on its nodes with sigma0 times the face area, and keeps doing so",
          "[initial_stress][solid]") {
  for (int elform : {1, 2}) {
    INFO("ELFORM " << elform);
    BlockInput in;
    in.part_id = 1;
    in.elform = elform;
    in.material = std::make_shared<ElasticMaterial>(1, ElasticConstants{kRho, kE, 0.3});
    in.element_id = {5};
    in.conn = {0, 1, 2, 3, 4, 5, 6, 7};
    in.nodes_per_element = 8;
    const double b = 2;  // cube of side 2: face area 4
    const std::vector<double> x = {0, 0, 0, b, 0, 0, b, b, 0, 0, b, 0, 0, 0, b, b, 0, b, b, b, b, 0, b, b};
    auto block = make_solid_block(in);
    std::vector<double> mass(8, 0.0);
    block->add_lumped_mass(x.data(), mass.data(), nullptr);
    const double s[6] = {0, 0, 40.0, 0, 0, 0};  // sigma_zz
    for (int p = 0; p < block->stress_points(); ++p) block->set_initial_stress(0, p, s, 0.0, x.data());
    std::vector<double> v(24, 0.0), fe(48, 0.0);
    NodalState st;
    st.x = st.x0 = x.data();
    st.v = v.data();
    st.nodes = 8;
    BlockEnergy energy;
    block->forces(st, 0.0, 0, 1, fe.data(), energy);
    const std::vector<double> first = fe;
    double top = 0, bottom = 0, lateral = 0;
    for (int n = 0; n < 8; ++n) {
      (n < 4 ? bottom : top) += fe[6 * size_t(n) + 2];
      lateral += std::abs(fe[6 * size_t(n)]) + std::abs(fe[6 * size_t(n) + 1]);
    }
    CHECK(top == Approx(-40.0 * b * b).epsilon(1e-12));
    CHECK(bottom == Approx(40.0 * b * b).epsilon(1e-12));
    CHECK(lateral < 1e-12 * 40.0 * b * b);
    for (int n = 0; n < 1000; ++n) block->forces(st, 1e-6, 0, 1, fe.data(), energy);
    CHECK(fe == first);
  }
}

TEST_CASE("a rotated shell given the rotated global stress exerts the rotated forces and moments",
          "[initial_stress][shell]") {
  // Local stress with every component the shell holds (membrane, in-plane
  // shear, transverse shears) and different values at the two points
  // (bending too). The rotated element's frame is R times the flat one's,
  // so sigma' = R sigma R^T must give f' = R f and m' = R m at every node.
  const double a = 1.5, t = 0.2;
  const double lower[6] = {120, -45, 0, 30, 12, -8}, upper[6] = {-60, 80, 0, -20, 5, 9};
  auto flat = test::unit_square(a);
  flat.build(BlockInput{}, t);
  flat.block->set_initial_stress(0, 0, lower, 0.0, flat.x.data());
  flat.block->set_initial_stress(0, 1, upper, 0.0, flat.x.data());
  flat.step(0.0);

  const Rotation r = general_rotation();
  auto turned = test::unit_square(a);
  for (size_t n = 0; n < 4; ++n) {
    const auto p = rotate(r, &turned.x[3 * n]);
    std::copy(p.begin(), p.end(), turned.x.begin() + long(3 * n));
  }
  turned.build(BlockInput{}, t);
  const auto lower_g = rotate_stress(r, lower), upper_g = rotate_stress(r, upper);
  CHECK(turned.block->set_initial_stress(0, 0, lower_g.data(), 0.0, turned.x.data()) < 1e-12);
  CHECK(turned.block->set_initial_stress(0, 1, upper_g.data(), 0.0, turned.x.data()) < 1e-12);
  turned.step(0.0);

  const double scale = flat.max_abs_fe();
  REQUIRE(scale > 0);
  for (int n = 0; n < 4; ++n) {
    double f[6];
    flat.node_load(uint32_t(n), f);
    const auto force = rotate(r, f), moment = rotate(r, f + 3);
    double g[6];
    turned.node_load(uint32_t(n), g);
    for (int c = 0; c < 3; ++c) {
      CHECK(g[c] == Approx(force[size_t(c)]).margin(1e-12 * scale));
      CHECK(g[3 + c] == Approx(moment[size_t(c)]).margin(1e-12 * scale));
    }
  }

  // A global stress with a normal component along the shell's normal: that
  // part is what plane stress cannot hold; it is reported and dropped.
  const double normal[6] = {0, 0, 50, 0, 0, 0};
  const auto normal_g = rotate_stress(r, normal);
  CHECK(turned.block->set_initial_stress(0, 0, normal_g.data(), 0.0, turned.x.data()) == Approx(50).epsilon(1e-12));
}

TEST_CASE("*INITIAL_STRESS_SHELL cards go to the Gauss point their T names, in any order", "[initial_stress][shell]") {
  // NIP 2 in a unit square, t = 0.1: sigma_xx = +s at the bottom point
  // (T = -1/sqrt(3)) and -s at the top: no membrane force, and a bending
  // moment M_xx = sum sigma z dz = -s t^2 / (2 sqrt 3) per width, which the
  // nodes at x = 1 take as sum m_y = -M_xx (edge length 1).
  const double s = 300, t = 0.1;
  const std::array<double, 6> tension{s, 0, 0, 0, 0, 0}, compression{-s, 0, 0, 0, 0, 0};
  const std::string bottom_first =
      "*INITIAL_STRESS_SHELL\n1, 1, 2\n" + shell_card(-kInvSqrt3, tension) + shell_card(kInvSqrt3, compression);
  const std::string top_first =
      "*INITIAL_STRESS_SHELL\n1, 1, 2\n" + shell_card(kInvSqrt3, compression) + shell_card(-kInvSqrt3, tension);
  auto a = build_with_initial_stress(shell_strip(no_rotation(), false, 1, bottom_first + "*END\n"));
  auto b = build_with_initial_stress(shell_strip(no_rotation(), false, 1, top_first + "*END\n"));
  const std::vector<double> fa = first_forces(a.model), fb = first_forces(b.model);
  CHECK(fa == fb);
  // Element nodes 1, 2, 5, 4 are slots 0..3; slots 1 and 2 sit at x = 1.
  const double my = fa[6 * 1 + 4] + fa[6 * 2 + 4];
  CHECK(my == Approx(s * t * t / (2 * std::sqrt(3.0))).epsilon(1e-9));
  double membrane = 0;
  for (int n = 0; n < 4; ++n) membrane += std::abs(fa[6 * size_t(n)]) + std::abs(fa[6 * size_t(n) + 1]);
  CHECK(membrane < 1e-9 * s * t);
}

TEST_CASE("a released prestressed shell springs back with the strain energy sigma0^2 V / (2E)",
          "[initial_stress][shell][run]") {
  // One free unit-square shell, t = 0.1, nu = 0, sigma_xx = sigma0: it
  // vibrates in its x-stretch mode (period pi L / c ~ 0.099) about the
  // unstressed shape. Energy starts as internal 0 (the initial stress is a
  // state, not work done in the run), kinetic 0; at the unstressed shape
  // the kinetic energy is the strain energy released, U0 = sigma0^2 V /
  // (2E), and the internal energy -U0. TSSFAC 0.05 puts ~70 steps in a
  // period: the central-difference and sampling errors are below 0.2 %.
  const std::array<double, 6> s{kSigma0, 0, 0, 0, 0, 0};
  const std::string cards = "*INITIAL_STRESS_SHELL\n1, 1, 2\n" + shell_card(-kInvSqrt3, s) + shell_card(kInvSqrt3, s) +
                            "*CONTROL_TIMESTEP\n0.0, 0.05\n*CONTROL_TERMINATION\n0.2\n*END\n";
  RunOptions o;
  o.history_interval = 1e-5;
  const RunResult r = run(Deck::parse(shell_strip(no_rotation(), false, 1, cards)), o);
  INFO(r.stop_reason);
  REQUIRE(r.status == RunResult::Status::Completed);
  REQUIRE(r.energies.size() > 100);
  const double u0 = kSigma0 * kSigma0 * (1.0 * 0.1) / (2 * kE);
  CHECK(r.energies.front().internal == 0.0);
  CHECK(r.energies.front().kinetic == 0.0);
  const auto [peak_kinetic, lowest_internal, drift] = spring_back(r);
  CHECK(peak_kinetic == Approx(u0).epsilon(0.01));
  CHECK(lowest_internal == Approx(-u0).epsilon(0.01));
  CHECK(drift < 0.01 * u0);
}

TEST_CASE("a released prestressed hex springs back with the strain energy sigma0^2 V / (2E)",
          "[initial_stress][solid][run]") {
  // One free unit cube (ELFORM 1, nu = 0, bulk viscosity 1e-12 so nothing
  // damps: 0 reads as the defaults), sigma_yy = sigma0: the same closed
  // form as the shell's, V = 1.
  const std::string cards = "*INITIAL_STRESS_SOLID\n1, 1\n" + stress_card({0, kSigma0, 0, 0, 0, 0}) +
                            "*CONTROL_BULK_VISCOSITY\n1.0e-12, 1.0e-12\n*CONTROL_TIMESTEP\n0.0, 0.05\n"
                            "*CONTROL_TERMINATION\n0.2\n*END\n";
  RunOptions o;
  o.history_interval = 1e-5;
  const RunResult r = run(Deck::parse(solid_strip(no_rotation(), false, 1, 1, cards)), o);
  INFO(r.stop_reason);
  REQUIRE(r.status == RunResult::Status::Completed);
  const double u0 = kSigma0 * kSigma0 / (2 * kE);
  const SpringBack b = spring_back(r);
  const double peak_kinetic = b.peak_kinetic, lowest_internal = b.lowest_internal;
  CHECK(r.energies.front().internal == 0.0);
  CHECK(peak_kinetic == Approx(u0).epsilon(0.01));
  CHECK(lowest_internal == Approx(-u0).epsilon(0.01));
}

TEST_CASE("a prestressed shell between a fixed end and a stress-free neighbour settles at sigma0 / 2",
          "[initial_stress][shell][run]") {
  // Two unit shells in series between fixed ends, nu = 0; element 1 starts
  // at sigma_xx = sigma0 in its own axes. Balance: both end at sigma0 / 2,
  // so element 1 shortens by sigma0 L / (2E) and the shared nodes 2, 5 move
  // by -sigma0 L / (2E) along the strip. Rotated, the global stress is R
  // sigma R^T and the displacement R (u, 0, 0).
  const double u = -kSigma0 / (2 * kE);
  for (const bool turned : {false, true}) {
    INFO((turned ? "rotated strip" : "strip along x"));
    const Rotation r = turned ? general_rotation() : no_rotation();
    const double local[6] = {kSigma0, 0, 0, 0, 0, 0};
    const auto s = rotate_stress(r, local);
    const std::string cards =
        "*INITIAL_STRESS_SHELL\n1, 1, 2\n" + shell_card(-kInvSqrt3, s) + shell_card(kInvSqrt3, s) + kSettleControls;
    const RunResult res = run(Deck::parse(shell_strip(r, true, 2, cards)), settle_options());
    INFO(res.stop_reason << "; relaxation " << res.relaxation_cycles << " cycles to " << res.relaxation_time);
    REQUIRE(res.status == RunResult::Status::Completed);
    CHECK(res.relaxation_converged);
    const double shift[3] = {u, 0, 0};
    const auto d = rotate(r, shift);
    for (int64_t node : {2, 5}) {
      const double p[3] = {1.0, node == 2 ? 0.0 : 1.0, 0.0};
      const auto x0 = rotate(r, p);
      for (int c = 0; c < 3; ++c)
        CHECK(final_coordinate(res, node, c) - x0[size_t(c)] == Approx(d[size_t(c)]).margin(1e-3 * std::abs(u)));
    }
  }
}

TEST_CASE("a prestressed hex between a fixed end and a stress-free neighbour settles at sigma0 / 2",
          "[initial_stress][solid][run]") {
  // The shell strip's closed form with hexes: ELFORM 1 (one card), ELFORM 2
  // with eight cards, ELFORM 2 with one card for all eight points; rotated.
  const double u = -kSigma0 / (2 * kE);
  struct Case {
    int elform, cards;
    bool turned;
  };
  for (const Case k : {Case{1, 1, false}, Case{2, 8, false}, Case{2, 1, false}, Case{1, 1, true}, Case{2, 8, true}}) {
    INFO("ELFORM " << k.elform << ", " << k.cards << " card(s), " << (k.turned ? "rotated" : "along x"));
    const Rotation r = k.turned ? general_rotation() : no_rotation();
    const double local[6] = {kSigma0, 0, 0, 0, 0, 0};
    std::string cards = fmt::format("*INITIAL_STRESS_SOLID\n1, {}\n", k.cards);
    for (int c = 0; c < k.cards; ++c) cards += stress_card(rotate_stress(r, local));
    const RunResult res = run(Deck::parse(solid_strip(r, true, 2, k.elform, cards + kSettleControls)), settle_options());
    INFO(res.stop_reason);
    REQUIRE(res.status == RunResult::Status::Completed);
    CHECK(res.relaxation_converged);
    const double shift[3] = {u, 0, 0};
    const auto d = rotate(r, shift);
    // The four nodes at x = 1: IDs 2, 5, 8, 11 (col 1 of 3 columns).
    for (int j = 0; j < 2; ++j)
      for (int kk = 0; kk < 2; ++kk) {
        const int64_t node = 2 + 3 * (j + 2 * kk);
        const double p[3] = {1.0, double(j), double(kk)};
        const auto x0 = rotate(r, p);
        for (int c = 0; c < 3; ++c)
          CHECK(final_coordinate(res, node, c) - x0[size_t(c)] == Approx(d[size_t(c)]).margin(1e-3 * std::abs(u)));
      }
  }
}

TEST_CASE("MAT_024 started at an EPS beyond a curve point yields at the hardened stress", "[initial_stress][shell]") {
  // Curve: sigma_y = 100 at eps_p = 0, 200 at 0.1 (slope 1000). Started at
  // EPS 0.05 the point yields at 150. A unit square (nu = 0) is stretched
  // along x in steps of strain 1e-4 (only the x = 1 nodes move, so the
  // lateral strain is 0): elastic, sigma_xx = E eps and sigma_yy = 0; once
  // it flows, sigma_yy grows. The von Mises stress q from the edge forces
  // (sigma_xx from the x = 1 nodes, sigma_yy from the y = 1 nodes) is then
  // E eps up to 150, and past it 150 + 1000 eps_p (eps_p < 6e-4 here, so
  // within 1 of 150). From EPS 0 the same stretch flows at ~100.
  PiecewiseLinearParams p;
  p.id = 1;
  p.elastic = ElasticConstants{kRho, 1.0e5, 0.0};
  p.hardening = Curve{1, {0.0, 0.1}, {100.0, 200.0}};
  auto material = std::make_shared<PiecewiseLinearPlasticity>(p);
  auto von_mises_after = [&](double eps0, double strain) {
    auto c = test::unit_square(1.0);
    BlockInput in;
    in.material = material;
    in.hourglass_coefficient = 0;
    c.build(in, 0.1);
    const double zero[6] = {0, 0, 0, 0, 0, 0};
    for (int k = 0; k < 2; ++k) c.block->set_initial_stress(0, k, zero, eps0, c.x.data());
    const double dt = 1e-3, increment = 1e-4;
    const int steps = int(std::lround(strain / increment));
    for (int n = 0; n < steps; ++n) {
      for (uint32_t node : {1u, 2u}) c.v[3 * node] = increment / dt;
      for (size_t k = 0; k < c.x.size(); ++k) c.x[k] += c.v[k] * dt;
      c.step(dt);
    }
    double f1[6], f2[6], f3[6];
    c.node_load(1, f1);
    c.node_load(2, f2);
    c.node_load(3, f3);
    const double sxx = -(f1[0] + f2[0]) / 0.1;  // times edge length 1 (to 2e-3: the stretch)
    const double syy = -(f2[1] + f3[1]) / 0.1;
    return std::sqrt(sxx * sxx - sxx * syy + syy * syy);
  };
  CHECK(von_mises_after(0.05, 0.0014) == Approx(140.0).epsilon(2e-3));  // still elastic
  CHECK(von_mises_after(0.0, 0.0014) == Approx(100.0).margin(1.0));     // flowing at the virgin yield
  CHECK(von_mises_after(0.05, 0.0021) == Approx(150.0).margin(1.0));    // flowing at the hardened yield
}

TEST_CASE("initial stresses the solver cannot honour are refused before the run, naming the field",
          "[initial_stress][run]") {
  const std::array<double, 6> s{1, 0, 0, 0, 0, 0};
  const std::string two_points = shell_card(-kInvSqrt3, s) + shell_card(kInvSqrt3, s);
  struct Case {
    const char* what;
    std::string deck;
    const char* field;
    const char* says;
  };
  const std::vector<Case> cases = {
      {"history variables", shell_strip(no_rotation(), false, 1, "*INITIAL_STRESS_SHELL\n1, 1, 2, 3\n" + two_points),
       "nhisv", "NHISV"},
      {"the large format", shell_strip(no_rotation(), false, 1, "*INITIAL_STRESS_SHELL\n1, 1, 2, 0, 0, 1\n"),
       "large", "LARGE"},
      {"NTHICK other than NIP", shell_strip(no_rotation(), false, 1,
                                            "*INITIAL_STRESS_SHELL\n1, 1, 3\n" + two_points + shell_card(0.0, s)),
       "nthick", "NTHICK 3"},
      {"NPLANE other than 1", shell_strip(no_rotation(), false, 1, "*INITIAL_STRESS_SHELL\n1, 2, 1\n" + two_points),
       "nplane", "NPLANE 2"},
      {"T off the Gauss points", shell_strip(no_rotation(), false, 1,
                                             "*INITIAL_STRESS_SHELL\n1, 1, 2\n" + shell_card(-1.0, s) + shell_card(1.0, s)),
       "t", "T = -1"},
      {"an unknown shell", shell_strip(no_rotation(), false, 1, "*INITIAL_STRESS_SHELL\n99, 1, 2\n" + two_points),
       "eid", "shell element 99 is not defined"},
      {"an element given twice", shell_strip(no_rotation(), false, 1,
                                             "*INITIAL_STRESS_SHELL\n1, 1, 2\n" + two_points + "1, 1, 2\n" + two_points),
       "eid", "twice"},
      {"NINT 8 for ELFORM 1", [&] {
         std::string c = "*INITIAL_STRESS_SOLID\n1, 8\n";
         for (int k = 0; k < 8; ++k) c += stress_card(s);
         return solid_strip(no_rotation(), false, 1, 1, c);
       }(),
       "nint", "NINT 8"},
      {"an unknown solid", solid_strip(no_rotation(), false, 1, 1, "*INITIAL_STRESS_SOLID\n7, 1\n" + stress_card(s)),
       "eid", "solid element 7 is not defined"},
      {"solid history variables", solid_strip(no_rotation(), false, 1, 2, "*INITIAL_STRESS_SOLID\n1, 1, 2\n" + stress_card(s)),
       "nhisv", "NHISV"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const std::vector<Diagnostic> refused = unsupported_keywords(Deck::parse(c.deck + "*CONTROL_TERMINATION\n0.01\n*END\n"), {});
    REQUIRE(refused.size() >= 1);
    const Diagnostic& d = refused.front();
    INFO(d.message);
    CHECK(d.where.field == c.field);
    CHECK(d.where.line > 0);
    CHECK(d.where.keyword.find("INITIAL_STRESS") != std::string::npos);
    CHECK(d.message.find(c.says) != std::string::npos);
  }
  // The T refusal points at the stress card's own line (the 2nd after the header).
  const std::string t_deck = shell_strip(no_rotation(), false, 1, "*INITIAL_STRESS_SHELL\n1, 1, 2\n" +
                                                                      shell_card(-kInvSqrt3, s) + shell_card(0.9, s));
  const std::vector<Diagnostic> refused = unsupported_keywords(Deck::parse(t_deck + "*END\n"), {});
  REQUIRE(refused.size() == 1);
  const auto header = t_deck.find("*INITIAL_STRESS_SHELL");
  const auto line_of_header = uint32_t(std::count(t_deck.begin(), t_deck.begin() + long(header), '\n') + 1);
  CHECK(refused.front().where.line == line_of_header + 3);
}
