// Rigid bodies: torque-free rotation with a full inertia tensor, constant
// force, *CONSTRAINED_NODAL_RIGID_BODY_INERTIA, merged *MAT_RIGID parts with
// extra nodes, and MAT_RIGID constraint flags.
#include <catch2/catch.hpp>

// Eigen is private to rigkit_solver; the tests reach it by its system path.
#include <eigen3/Eigen/Dense>
#include <cmath>
#include <numbers>

#include "rigkit/core/deck.hpp"
#include "rigkit/core/resolve.hpp"
#include "rigkit/solver/rigid_bodies.hpp"

using namespace rigkit;
using namespace rigkit::solver;

namespace {

NodalArrays nodal_arrays_for(const ResolvedModel& model) {
  NodalArrays n;
  const size_t count = model.nodes.size();
  n.x0 = model.nodes.xyz;
  n.x = model.nodes.xyz;
  for (auto* a : {&n.v, &n.a, &n.omega, &n.alpha, &n.f, &n.moment}) a->assign(3 * count, 0.0);
  n.mass.assign(count, 0.0);
  n.rotary.assign(count, 0.0);
  n.added_mass.assign(count, 0.0);
  return n;
}

// Which parts each node's shells belong to (what the model hands build()).
std::vector<std::vector<int64_t>> parts_of_nodes(const ResolvedModel& model) {
  std::vector<std::vector<int64_t>> parts(model.nodes.size());
  for (const ResolvedElements& t : model.element_tables)
    for (size_t e = 0; e < t.size(); ++e)
      for (int c = 0; c < t.stride; ++c) {
        const uint32_t row = t.nodes(e)[c];
        if (row == kNoNode) continue;
        auto& list = parts[row];
        if (std::find(list.begin(), list.end(), t.pid[e]) == list.end()) list.push_back(t.pid[e]);
      }
  return parts;
}

void clear_forces(NodalArrays& n) {
  std::fill(n.f.begin(), n.f.end(), 0.0);
  std::fill(n.moment.begin(), n.moment.end(), 0.0);
}

Eigen::Matrix3d inertia_of(const RigidBodyState& b) { return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(b.inertia); }
Eigen::Vector3d omega_of(const RigidBodyState& b) { return {b.omega[0], b.omega[1], b.omega[2]}; }

// A nodal rigid body of four nodes whose _INERTIA card gives mass 2 at
// (0.25, 0.25, 0.25), a full tensor (all off-diagonal terms non-zero; its
// principal axes are off the global axes) and a spin (1, 2, 0.5) rad/s.
const char* kSpinningBody =
    "*KEYWORD\n"
    "*NODE\n"
    "1, 0.0, 0.0, 0.0\n"
    "2, 1.0, 0.0, 0.0\n"
    "3, 0.0, 1.0, 0.0\n"
    "4, 0.0, 0.0, 1.0\n"
    "*SET_NODE_LIST\n"
    "7\n"
    "1, 2, 3, 4\n"
    "*CONSTRAINED_NODAL_RIGID_BODY_INERTIA\n"
    "10, 0, 7\n"
    "0.25, 0.25, 0.25, 2.0, 0, 0\n"
    "4.0, -0.5, 0.3, 5.0, -0.2, 6.0\n"
    "0.0, 0.0, 0.0, 1.0, 2.0, 0.5\n"
    "*END\n";

// Reference for the spin: R' = w^ R with w = R J^-1 R^T L, classical RK4 on
// the quaternion with a step 100 times smaller than the tested one.
Eigen::Vector3d reference_omega(const Eigen::Matrix3d& j_body, const Eigen::Vector3d& w0, double t, int steps) {
  const Eigen::Matrix3d j_inv = j_body.inverse();
  const Eigen::Vector3d l = j_body * w0;  // R(0) = 1
  auto rate = [&](const Eigen::Vector4d& q) {
    Eigen::Quaterniond qq(q(0), q(1), q(2), q(3));
    qq.normalize();
    const Eigen::Vector3d w = qq * (j_inv * (qq.conjugate() * l));
    Eigen::Quaterniond dq = Eigen::Quaterniond(0, w.x(), w.y(), w.z()) * qq;
    return Eigen::Vector4d(0.5 * dq.w(), 0.5 * dq.x(), 0.5 * dq.y(), 0.5 * dq.z());
  };
  Eigen::Vector4d q(1, 0, 0, 0);
  const double h = t / steps;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector4d k1 = rate(q), k2 = rate(q + 0.5 * h * k1), k3 = rate(q + 0.5 * h * k2), k4 = rate(q + h * k3);
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  Eigen::Quaterniond qq(q(0), q(1), q(2), q(3));
  qq.normalize();
  return qq * (j_inv * (qq.conjugate() * l));
}

}  // namespace

TEST_CASE("rigid: CNRB _INERTIA takes the given mass, centre and full tensor", "[rigid]") {
  Deck deck = Deck::parse(kSpinningBody, "spin.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  REQUIRE(bodies.size() == 1);
  const RigidBodyState& b = bodies.body(0);
  CHECK(b.id == 10);
  CHECK(b.nodes.size() == 4);
  CHECK(b.mass == 2.0);
  for (double c : b.cg) CHECK(c == 0.25);
  // Exact: the card's values pass through unchanged (no transformation).
  const double expected[9] = {4.0, -0.5, 0.3, -0.5, 5.0, -0.2, 0.3, -0.2, 6.0};
  for (int k = 0; k < 9; ++k) CHECK(b.inertia[k] == expected[k]);
  CHECK(bodies.is_slave() == std::vector<uint8_t>{1, 1, 1, 1});
  bodies.initialise(nodes);
  CHECK(omega_of(bodies.body(0)).isApprox(Eigen::Vector3d(1.0, 2.0, 0.5), 1e-15));
  // Node 2 at r = (0.75, -0.25, -0.25) from the CG moves with w x r.
  const Eigen::Vector3d v2(nodes.v[3], nodes.v[4], nodes.v[5]);
  CHECK((v2 - Eigen::Vector3d(1.0, 2.0, 0.5).cross(Eigen::Vector3d(0.75, -0.25, -0.25))).norm() < 1e-15);
}

TEST_CASE("rigid: a torque-free body with an off-axis tensor keeps its energy and angular momentum", "[rigid]") {
  Deck deck = Deck::parse(kSpinningBody, "spin.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  bodies.initialise(nodes);
  const RigidBodyState& b = bodies.body(0);
  const Eigen::Matrix3d j0 = inertia_of(b);
  const Eigen::Vector3d l0 = j0 * omega_of(b);
  const double e0 = bodies.kinetic_energy();
  CHECK(e0 == Approx(0.5 * omega_of(b).dot(l0)).epsilon(1e-14));

  // dt |w| = 2.3e-3: an explicit step's size relative to the spin.
  const double dt = 1e-3;
  const Eigen::Vector3d node2_offset(0.75, -0.25, -0.25);
  double worst_energy = 0, worst_momentum = 0, worst_length = 0;
  for (int step = 1; step <= 100000; ++step) {
    clear_forces(nodes);
    bodies.update(nodes, dt);
    if (step == 2000) {
      // Accuracy, not only conservation: the spin after t = 2 against RK4
      // with dt / 100. The midpoint rule is second order: its error here
      // is ~ (dt |w|)^2 |w| t ~ 3e-5 relative; 1e-3 leaves margin and still
      // fails for a step in the wrong frame or the wrong sense.
      const Eigen::Vector3d ref = reference_omega(j0, Eigen::Vector3d(1.0, 2.0, 0.5), 2.0, 200000);
      CHECK((omega_of(b) - ref).norm() < 1e-3 * ref.norm());
      CHECK((omega_of(b) - Eigen::Vector3d(1.0, 2.0, 0.5)).norm() > 0.1);  // it does precess
    }
    if (step % 100 == 0) {
      const Eigen::Vector3d l = inertia_of(b) * omega_of(b);
      worst_energy = std::max(worst_energy, std::abs(bodies.kinetic_energy() - e0) / e0);
      worst_momentum = std::max(worst_momentum, (l - l0).norm() / l0.norm());
      const Eigen::Vector3d cg(b.cg[0], b.cg[1], b.cg[2]), x2(nodes.x[3], nodes.x[4], nodes.x[5]);
      worst_length = std::max(worst_length, std::abs((x2 - cg).norm() - node2_offset.norm()));
    }
  }
  // Tolerance 1e-6 relative over 1e5 steps (the requirement). The scheme
  // conserves both exactly but for round-off, which grows to ~1e-12 here.
  CHECK(worst_energy < 1e-6);
  CHECK(worst_momentum < 1e-6);
  // Measured: 4e-14 and 2e-15. 1e-10 guards the exact conservation itself.
  CHECK(worst_energy < 1e-10);
  CHECK(worst_momentum < 1e-10);
  CHECK(worst_length < 1e-12);  // nodes stay at their distance from the CG
  for (double c : b.cg) CHECK(c == 0.25);  // no force: the CG does not move
}

namespace {

// Part 1: a rigid unit plate (nodes 1-4), MAT_RIGID with CMO/CON1/CON2
// substituted; nodes get masses 0.5 each from the test (the model's lumping).
std::string rigid_plate(const char* constraints) {
  return std::string(
             "*KEYWORD\n"
             "*NODE\n"
             "1, 0.0, 0.0, 0.0\n"
             "2, 1.0, 0.0, 0.0\n"
             "3, 1.0, 1.0, 0.0\n"
             "4, 0.0, 1.0, 0.0\n"
             "*ELEMENT_SHELL\n"
             "1, 1, 1, 2, 3, 4\n"
             "*PART\n"
             "plate\n"
             "1, 1, 1\n"
             "*SECTION_SHELL\n"
             "1, 2\n"
             "0.1\n"
             "*MAT_RIGID\n"
             "1, 7.8e-3, 2.0e5, 0.3\n") +
         constraints + "\n*END\n";
}

}  // namespace

TEST_CASE("rigid: a rigid part under a constant force accelerates by F / m", "[rigid]") {
  Deck deck = Deck::parse(rigid_plate("0.0, 0.0, 0.0"), "plate.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  std::fill(nodes.mass.begin(), nodes.mass.end(), 0.5);
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  REQUIRE(bodies.size() == 1);
  const RigidBodyState& b = bodies.body(0);
  CHECK(b.mass == 2.0);
  CHECK(b.cg[0] == 0.5);
  CHECK(b.cg[1] == 0.5);
  bodies.initialise(nodes);
  // (1, 2, 3) on every node: F = (4, 8, 12), no moment about the CG.
  const double dt = 1e-3;
  const int steps = 1000;
  for (int s = 0; s < steps; ++s) {
    clear_forces(nodes);
    for (size_t i = 0; i < 4; ++i) {
      nodes.f[3 * i] = 1;
      nodes.f[3 * i + 1] = 2;
      nodes.f[3 * i + 2] = 3;
    }
    bodies.update(nodes, dt);
  }
  // Central difference from rest with the half-step start (v^{1/2} = a dt /
  // 2): v after n steps = a (n - 1/2) dt, and the CG has moved a (n dt)^2 / 2,
  // exactly the constant-acceleration path. Tolerance 1e-12 relative: sums
  // of 1000 terms.
  const double a[3] = {2.0, 4.0, 6.0};
  const double x0[3] = {0.5, 0.5, 0.0};
  for (int k = 0; k < 3; ++k) {
    CHECK(b.v[k] == Approx(a[k] * (steps - 0.5) * dt).epsilon(1e-12));
    CHECK(b.cg[k] - x0[k] == Approx(a[k] * dt * dt * steps * steps / 2).epsilon(1e-12));
    CHECK(std::abs(b.omega[k]) < 1e-12);  // round-off of the moment sum only
    for (size_t i = 0; i < 4; ++i) CHECK(nodes.v[3 * i + size_t(k)] == Approx(a[k] * (steps - 0.5) * dt).epsilon(1e-9));
  }
}

TEST_CASE("rigid: MAT_RIGID CMO = 1 locks global translations and rotations", "[rigid]") {
  // CON1 = 3: z fixed; CON2 = 6: rotations about z and x fixed (y free).
  Deck deck = Deck::parse(rigid_plate("1.0, 3.0, 6.0"), "plate.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  std::fill(nodes.mass.begin(), nodes.mass.end(), 0.5);
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  bodies.initialise(nodes);
  const double dt = 1e-3;
  for (int s = 0; s < 100; ++s) {
    clear_forces(nodes);
    nodes.f[3 * 1 + 0] = 4;  // node 2 pushed in x and z: moments about y and z
    nodes.f[3 * 1 + 2] = 4;
    nodes.f[3 * 2 + 1] = 8;  // node 3 pushed in y: moment about z
    bodies.update(nodes, dt);
  }
  const RigidBodyState& b = bodies.body(0);
  REQUIRE(b.what == "part 1 (MAT_RIGID)");
  CHECK(b.v[0] == Approx(2.0 * 99.5 * dt).epsilon(1e-12));  // the first kick is a half step
  CHECK(b.v[1] == Approx(4.0 * 99.5 * dt).epsilon(1e-12));
  CHECK(b.v[2] == 0);
  CHECK(b.omega[0] == 0);
  CHECK(b.omega[2] == 0);
  CHECK(b.omega[1] != 0);  // the free axis turns
  for (size_t i = 0; i < 4; ++i) CHECK(nodes.v[3 * i + 1] == Approx(b.v[1]).epsilon(1e-9));
}

TEST_CASE("rigid: MAT_RIGID CMO = -1 in global axes fixes the DOF its digits name", "[rigid]") {
  // CON2 = 110001: x and y translations and the rotation about z fixed.
  Deck deck = Deck::parse(rigid_plate("-1.0, 0.0, 110001.0"), "plate.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  std::fill(nodes.mass.begin(), nodes.mass.end(), 0.5);
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  bodies.initialise(nodes);
  clear_forces(nodes);
  for (size_t i = 0; i < 4; ++i) nodes.f[3 * i] = nodes.f[3 * i + 1] = nodes.f[3 * i + 2] = 1.0;
  nodes.f[3 * 2 + 1] = 5.0;  // and a moment about z
  bodies.update(nodes, 1e-3);
  const RigidBodyState& b = bodies.body(0);
  CHECK(b.v[0] == 0);
  CHECK(b.v[1] == 0);
  CHECK(b.v[2] == Approx(4.0 / 2.0 * 0.5e-3).epsilon(1e-12));  // one half-step kick from rest
  CHECK(b.omega[2] == 0);
}

TEST_CASE("rigid: merged MAT_RIGID parts with extra nodes form one body", "[rigid]") {
  const char* text =
      "*KEYWORD\n"
      "*NODE\n"
      "1, 0.0, 0.0, 0.0\n2, 1.0, 0.0, 0.0\n3, 1.0, 1.0, 0.0\n4, 0.0, 1.0, 0.0\n"
      "5, 2.0, 0.0, 0.0\n6, 2.0, 1.0, 0.0\n7, 5.0, 5.0, 5.0\n8, 6.0, 5.0, 5.0\n"
      "*ELEMENT_SHELL\n"
      "1, 1, 1, 2, 3, 4\n"
      "2, 2, 2, 5, 6, 3\n"
      "*PART\nleft\n1, 1, 1\n"
      "*PART\nright\n2, 1, 2\n"
      "*SECTION_SHELL\n1, 2\n0.1\n"
      "*MAT_RIGID\n1, 7.8e-3, 2.0e5, 0.3\n0.0, 0.0, 0.0\n"
      "*MAT_RIGID\n2, 7.8e-3, 2.0e5, 0.3\n1.0, 7.0, 7.0\n"
      "*CONSTRAINED_RIGID_BODIES\n1, 2\n"
      "*CONSTRAINED_EXTRA_NODES_NODE\n2, 7\n"
      "*END\n";
  Deck deck = Deck::parse(text, "merged.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  for (size_t i = 0; i < nodes.mass.size(); ++i) nodes.mass[i] = double(i + 1);
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  REQUIRE(bodies.size() == 1);
  const RigidBodyState& b = bodies.body(0);
  CHECK(b.id == 1);
  CHECK(b.nodes.size() == 7);
  CHECK(b.mass == 1 + 2 + 3 + 4 + 5 + 6 + 7);  // node 8 is not in the body
  // CG: sum m x / M over nodes 1-7 (exact in binary for these values).
  CHECK(b.cg[0] == Approx((2 * 1.0 + 3 * 1.0 + 5 * 2.0 + 6 * 2.0 + 7 * 5.0) / 28).epsilon(1e-15));
  CHECK(bodies.is_slave() == std::vector<uint8_t>{1, 1, 1, 1, 1, 1, 1, 0});
  // Part 2's constraints (all fixed) hold for the merged body.
  bodies.initialise(nodes);
  clear_forces(nodes);
  nodes.f[0] = 100;
  bodies.update(nodes, 1e-3);
  CHECK(b.v[0] == 0);
  CHECK(nodes.x[0] == 0.0);
}

TEST_CASE("rigid: unsupported constraint forms and nodes in two bodies are reported", "[rigid]") {
  CHECK_THROWS_AS([] {
    // CMO = -1 with CON1 = 5: constraints in local system 5.
    Deck deck = Deck::parse(rigid_plate("-1.0, 5.0, 0.0"), "plate.k");
    ResolvedModel model = resolve(deck);
    NodalArrays nodes = nodal_arrays_for(model);
    RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  }(), DeckError);
  std::string text = rigid_plate("0.0, 0.0, 0.0");
  text.replace(text.find("*END"), 4, "*SET_NODE_LIST\n3\n1, 2\n*CONSTRAINED_NODAL_RIGID_BODY\n20, 0, 3\n*END");
  Deck deck = Deck::parse(text, "two.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  std::fill(nodes.mass.begin(), nodes.mass.end(), 0.5);
  try {
    RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
    FAIL("a node in two rigid bodies must be reported");
  } catch (const DeckError& e) {
    // Nodes 1 and 2 each once; CNRB 20 is then left without nodes.
    auto count = [&](const char* code) {
      return std::count_if(e.diagnostics().begin(), e.diagnostics().end(), [&](const Diagnostic& d) { return d.code == code; });
    };
    CHECK(count("node-in-two-rigid-bodies") == 2);
    CHECK(count("empty-rigid-body") == 1);
  }
}

TEST_CASE("rigid: a constant torque about a principal axis spins the body up as T t / I", "[rigid]") {
  // The plate of nodes 1-4 (0.5 each) turns about z through its CG: I_zz =
  // 4 x 0.5 x 0.5 = 1. A couple of forces +-1 along y at nodes 2 and 1
  // (each 0.5 from the CG along x) gives T_z = 1 with no net force.
  Deck deck = Deck::parse(rigid_plate("0.0, 0.0, 0.0"), "plate.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  std::fill(nodes.mass.begin(), nodes.mass.end(), 0.5);
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  bodies.initialise(nodes);
  const RigidBodyState& b = bodies.body(0);
  CHECK(b.inertia[8] == Approx(1.0).epsilon(1e-15));
  const double dt = 1e-4;
  const int steps = 1000;
  for (int s = 0; s < steps; ++s) {
    // The couple turns with the body: forces normal to the arm 1 -> 2.
    clear_forces(nodes);
    const double ax = nodes.x[3] - nodes.x[0], ay = nodes.x[4] - nodes.x[1];
    const double arm = std::hypot(ax, ay);
    nodes.f[3] = -ay / arm;
    nodes.f[4] = ax / arm;
    nodes.f[0] = ay / arm;
    nodes.f[1] = -ax / arm;
    bodies.update(nodes, dt);
  }
  // About a principal axis the rotation is planar: w_z = T t / I exactly
  // in the scheme at the half step (the kick is exact, the first one is a
  // half step, the drift does not change w_z): w^{n-1/2} = T (n - 1/2) dt / I;
  // tolerance 1e-12 relative for the sum of 1000 kicks.
  CHECK(b.omega[2] == Approx(1.0 * (steps - 0.5) * dt / 1.0).epsilon(1e-12));
  CHECK(std::abs(b.omega[0]) < 1e-12);
  CHECK(std::abs(b.omega[1]) < 1e-12);
  CHECK(b.cg[0] == Approx(0.5).epsilon(1e-12));
  // Node 2 has turned by the angle sum w dt about the CG (Cayley: 2 atan(w dt / 2)
  // per step, 3e-10 rad short of w t here): 1e-8 absolute.
  double angle = 0;
  for (int s = 1; s <= steps; ++s) angle += 2 * std::atan(0.5 * (s - 0.5) * dt * dt);
  const double x2 = 0.5 + std::sqrt(0.5) * std::cos(angle - std::numbers::pi / 4),
               y2 = 0.5 + std::sqrt(0.5) * std::sin(angle - std::numbers::pi / 4);
  CHECK(nodes.x[3] == Approx(x2).margin(1e-8));
  CHECK(nodes.x[4] == Approx(y2).margin(1e-8));
}

TEST_CASE("rigid: *PART_INERTIA replaces the nodal properties; extra nodes count with IFLAG = 1", "[rigid]") {
  std::string text = rigid_plate("0.0, 0.0, 0.0");
  text.replace(text.find("*PART\nplate\n1, 1, 1\n"), 20,
               "*PART_INERTIA\nplate\n1, 1, 1\n"
               "0.5, 0.5, 0.0, 10.0, 0, 0\n"
               "3.0, 0.0, 0.0, 3.0, 0.0, 6.0\n"
               "0.0, 0.0, 0.0, 0.0, 0.0, 0.0\n");
  text.replace(text.find("*END"), 4,
               "*NODE\n9, 0.5, 0.5, 2.0\n10, 0.5, 0.5, -2.0\n"
               "*CONSTRAINED_EXTRA_NODES_NODE\n1, 9, 0\n1, 10, 1\n*END");
  Deck deck = Deck::parse(text, "inertia.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  std::fill(nodes.mass.begin(), nodes.mass.end(), 0.5);
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  REQUIRE(bodies.size() == 1);
  const RigidBodyState& b = bodies.body(0);
  CHECK(b.nodes.size() == 6);
  // TM = 10 at (0.5, 0.5, 0) plus node 10 (IFLAG = 1, 0.5 at z = -2); node 9
  // (IFLAG = 0) moves with the body but its mass is taken to be in TM.
  CHECK(b.mass == 10.5);
  const double zc = 0.5 * -2.0 / 10.5;
  CHECK(b.cg[2] == Approx(zc).epsilon(1e-15));
  // Parallel axes: I_xx = 3 + 10 zc^2 + 0.5 (2 + zc)^2.
  CHECK(b.inertia[0] == Approx(3.0 + 10 * zc * zc + 0.5 * (2 + zc) * (2 + zc)).epsilon(1e-14));
  CHECK(b.inertia[8] == Approx(6.0).epsilon(1e-14));
}

TEST_CASE("rigid: initial velocities are fitted to the nodes' rigid motion", "[rigid]") {
  // Nodes moving as v0 + w x (x - c), as *INITIAL_VELOCITY_GENERATION sets
  // them about a centre c away from the CG.
  Deck deck = Deck::parse(rigid_plate("0.0, 0.0, 0.0"), "plate.k");
  ResolvedModel model = resolve(deck);
  NodalArrays nodes = nodal_arrays_for(model);
  std::fill(nodes.mass.begin(), nodes.mass.end(), 0.5);
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  const Eigen::Vector3d v0(1.0, -2.0, 0.5), w(0.3, -0.4, 2.0), c(3.0, 1.0, -1.0);
  for (uint32_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d x(nodes.x[3 * i], nodes.x[3 * i + 1], nodes.x[3 * i + 2]);
    const Eigen::Vector3d v = v0 + w.cross(x - c);
    for (int k = 0; k < 3; ++k) nodes.v[3 * i + size_t(k)] = v(k);
  }
  bodies.initialise(nodes);
  const RigidBodyState& b = bodies.body(0);
  const Eigen::Vector3d expected_v = v0 + w.cross(Eigen::Vector3d(0.5, 0.5, 0.0) - c);
  // Least squares on exact data: round-off only, 1e-13 absolute on O(1) values.
  for (int k = 0; k < 3; ++k) {
    CHECK(b.v[k] == Approx(expected_v(k)).margin(1e-13));
    CHECK(b.omega[k] == Approx(w(k)).margin(1e-13));
  }
}

TEST_CASE("rigid: an *ELEMENT_INERTIA on a body's node adds its full tensor", "[rigid]") {
  // CNRB of nodes 1-4 (no _INERTIA); node 1 carries an *ELEMENT_INERTIA
  // with mass 2 and an off-diagonal tensor. The nodal arrays are filled the
  // way the model lumps it: mass += 2, rotary += tr(T) / 3.
  std::string text = kSpinningBody;
  text.replace(text.find("*CONSTRAINED_NODAL_RIGID_BODY_INERTIA"), std::string::npos,
               "*CONSTRAINED_NODAL_RIGID_BODY\n10, 0, 7\n"
               "*ELEMENT_INERTIA\n1, 1\n0.3, 0.05, -0.02, 0.4, 0.01, 0.5, 2.0\n*END\n");
  Deck deck = Deck::parse(text, "element_inertia.k");
  ResolvedModel model = resolve(deck);
  REQUIRE(model.point_inertias.size() == 1);
  NodalArrays nodes = nodal_arrays_for(model);
  std::fill(nodes.mass.begin(), nodes.mass.end(), 1.0);
  nodes.mass[0] += 2.0;
  nodes.rotary[0] += (0.3 + 0.4 + 0.5) / 3;
  RigidBodies bodies = RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  const RigidBodyState& b = bodies.body(0);
  CHECK(b.mass == 6.0);
  // Expected: point masses 3, 1, 1, 1 at the nodes about their CG, plus T.
  const double m[4] = {3, 1, 1, 1};
  const Eigen::Vector3d xs[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) cg += m[i] / 6.0 * xs[i];
  Eigen::Matrix3d expected;
  expected << 0.3, 0.05, -0.02, 0.05, 0.4, 0.01, -0.02, 0.01, 0.5;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r = xs[i] - cg;
    expected += m[i] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  // Sums of a few products: 1e-14 absolute on O(1) entries.
  CHECK((inertia_of(b) - expected).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("a node a tie hands to a rigid body, or a point mass added to it, moves its mass, centre and inertia as if the body had it from the start",
          "[rigid]") {
  // Four nodes of a nodal rigid body with masses 1..4 and a fifth node of
  // mass 5 off their plane: the body built of all five is the reference.
  // Parallel axes and sums of a few products: 1e-12 on O(10) entries.
  auto deck_text = [](const char* members) {
    return std::string("*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n2, 1.0, 0.0, 0.0\n3, 0.0, 1.0, 0.0\n"
                       "4, 0.0, 0.0, 1.0\n5, 0.7, 0.4, -0.9\n*SET_NODE_LIST\n7\n") +
           members + "\n*CONSTRAINED_NODAL_RIGID_BODY\n10, 0, 7\n*END\n";
  };
  auto built = [&](const char* members, Deck& deck, ResolvedModel& model, NodalArrays& nodes) {
    deck = Deck::parse(deck_text(members), "cnrb.k");
    model = resolve(deck);
    nodes = nodal_arrays_for(model);
    for (size_t i = 0; i < nodes.mass.size(); ++i) nodes.mass[i] = double(model.nodes.id[i]);
    nodes.rotary[4] = 0.25;
    return RigidBodies::build(deck, model, nodes, parts_of_nodes(model));
  };
  Deck deck_all, deck_four;
  ResolvedModel model_all, model_four;
  NodalArrays nodes_all, nodes_four;
  const RigidBodies all = built("1, 2, 3, 4, 5", deck_all, model_all, nodes_all);
  RigidBodies adopted = built("1, 2, 3, 4", deck_four, model_four, nodes_four);
  RigidBodies added = built("1, 2, 3, 4", deck_four, model_four, nodes_four);
  const uint32_t fifth = 4;
  REQUIRE(model_four.nodes.id[fifth] == 5);
  adopted.adopt_node(0, fifth, nodes_four);
  added.add_point_mass(0, &nodes_four.x[3 * fifth], 5.0, 0.25);
  CHECK(adopted.is_slave()[fifth] == 1);
  CHECK(added.is_slave()[fifth] == 0);
  for (const RigidBodies* b : {&adopted, &added}) {
    CHECK(b->body(0).mass == Approx(all.body(0).mass).epsilon(1e-14));
    for (int k = 0; k < 3; ++k) CHECK(b->body(0).cg[k] == Approx(all.body(0).cg[k]).margin(1e-14));
    CHECK((inertia_of(b->body(0)) - inertia_of(all.body(0))).cwiseAbs().maxCoeff() < 1e-12);
  }
  CHECK(adopted.body(0).nodes.size() == 5);
}
