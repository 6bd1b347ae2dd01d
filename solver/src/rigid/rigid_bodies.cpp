// RigidBodies: mass properties from the lumped nodal masses, initial
// velocities fitted to the nodes', translational central difference and the
// rotation step of rotation_step.hpp; slave nodes placed rigidly.
#include "rigkit/solver/rigid_bodies.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <optional>
#include <tsl/robin_map.h>

#include "model/parallel.hpp"
#include "rigid/rigid_body_definitions.hpp"
#include "rigid/rotation_step.hpp"
#include "rigkit/core/mass_moments.hpp"

namespace rigkit::solver {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Body {
  RigidBodyState state;
  rigid::BodyRotation rotation;
  std::vector<Vector3d> local;  // node offsets from the CG, body axes
  rigid::LockedDofs locked;
  std::optional<std::array<double, 6>> initial_velocity;
  std::vector<rigid::GivenInertia> given;  // the deck's own mass properties, placed at the start
  Vector3d cg0 = Vector3d::Zero();         // the CG at the start (body axes are the global axes then)
  // Point masses the body loads leave out (a tied slave's share: the slave
  // is loaded itself): their total and first moment about the origin, at the start.
  double unloaded_mass = 0;
  Vector3d unloaded_first = Vector3d::Zero();
  bool fixed() const { return locked.translation == 7 && locked.rotation == 7; }
};

Vector3d node_vector(const std::vector<double>& a, uint32_t row) {
  return {a[3 * size_t(row)], a[3 * size_t(row) + 1], a[3 * size_t(row) + 2]};
}
void set_node_vector(std::vector<double>& a, uint32_t row, const Vector3d& v) {
  for (int k = 0; k < 3; ++k) a[3 * size_t(row) + size_t(k)] = v(k);
}
Matrix3d to_eigen(const Mat3& m) {
  Matrix3d e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e(r, c) = m(r, c);
  return e;
}

// A body whose nodes lie on a line (or one point) has no inertia about that
// line, which the rotation step cannot invert. APPROXIMATION: principal
// values below 1e-9 of the largest are raised to 1e-6 of it; the rotation
// about that axis then carries almost no energy, as it physically should.
Matrix3d invertible_inertia(const Matrix3d& inertia, double mass) {
  Eigen::SelfAdjointEigenSolver<Matrix3d> eig(inertia);
  Vector3d values = eig.eigenvalues();
  const double largest = values.maxCoeff();
  const double floor = largest > 0 ? 1e-6 * largest : 1e-12 * mass;
  bool raised = false;
  for (int k = 0; k < 3; ++k)
    if (values(k) < (largest > 0 ? 1e-9 * largest : floor)) {
      values(k) = floor;
      raised = true;
    }
  if (!raised) return inertia;
  return eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose();
}

void zero_locked(Vector3d& v, unsigned axes) {
  for (int k = 0; k < 3; ++k)
    if (axes & (1u << k)) v(k) = 0;
}

void store_state(Body& b) {
  const Matrix3d inertia = b.rotation.inertia_global();
  const Vector3d w = b.rotation.omega();
  for (int r = 0; r < 3; ++r) {
    b.state.omega[r] = w(r);
    for (int c = 0; c < 3; ++c) b.state.inertia[3 * r + c] = inertia(r, c);
  }
}

// Body velocity that best fits the nodes' velocities in the mass-weighted
// least-squares sense (exact when the nodes move rigidly).
void fit_velocity(const NodalArrays& nodes, const Body& b, Vector3d& v_cg, Vector3d& omega) {
  double total = 0;
  for (uint32_t row : b.state.nodes) total += nodes.mass[row];
  auto weight = [&](uint32_t row) { return total > 0 ? nodes.mass[row] : 1.0; };
  double w_sum = 0;
  Vector3d centre = Vector3d::Zero(), v_centre = Vector3d::Zero();
  for (uint32_t row : b.state.nodes) {
    w_sum += weight(row);
    centre += weight(row) * node_vector(nodes.x, row);
    v_centre += weight(row) * node_vector(nodes.v, row);
  }
  centre /= w_sum;
  v_centre /= w_sum;
  Matrix3d a = Matrix3d::Zero();
  Vector3d rhs = Vector3d::Zero();
  for (uint32_t row : b.state.nodes) {
    const Vector3d r = node_vector(nodes.x, row) - centre;
    a += weight(row) * (r.squaredNorm() * Matrix3d::Identity() - r * r.transpose());
    rhs += weight(row) * r.cross(node_vector(nodes.v, row) - v_centre);
  }
  if (b.state.nodes.size() == 1 && nodes.omega.size() >= nodes.x.size()) {
    omega = node_vector(nodes.omega, b.state.nodes[0]);
  } else {
    // Least-norm solution: nodes on a line say nothing about the spin about it.
    Eigen::JacobiSVD<Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    svd.setThreshold(1e-12);
    omega = svd.solve(rhs);
  }
  const Vector3d cg(b.state.cg[0], b.state.cg[1], b.state.cg[2]);
  v_cg = v_centre + omega.cross(cg - centre);
}

// *ELEMENT_INERTIA on a body's nodes: the model lumps its tensor T into
// nodes.rotary as the isotropic tr(T)/3 (model.cpp), which is all a free
// node can carry. A rigid body can carry the whole tensor, so it adds the
// rest, T - tr(T)/3 1. (If the model ever stops adding tr(T)/3, this must go.)
void add_point_inertia_anisotropy(const PointInertias& points, const tsl::robin_map<uint32_t, std::vector<size_t>>& at_node,
                                  const rigid::BodyDefinition& d, MassMoments& moments) {
  for (size_t i = 0; i < d.nodes.size(); ++i) {
    auto it = at_node.find(d.nodes[i]);
    if (it == at_node.end() || !d.counts_mass[i]) continue;
    for (size_t p : it->second) {
      const Mat3& t = points.inertia[p];
      const double iso = t.trace() / 3;
      moments.second += second_moment_from_inertia(t - Mat3::diagonal(iso, iso, iso));
    }
  }
}

}  // namespace

struct RigidBodies::Impl {
  std::vector<Body> bodies;
  std::vector<uint8_t> slave;
  // The previous step: velocities live at half steps, so the kick of a step
  // spans (dt_prev + dt) / 2, and the first one (dt_prev = 0) is a half step,
  // as for the nodes (simulation.hpp).
  double dt_prev = 0;
  double dt_kick = 0;  // the interval the last update's kick spanned
  std::vector<uint8_t> loaded;  // per body: the body loads act on it
};

RigidBodies::RigidBodies() : impl_(std::make_unique<Impl>()) {}
RigidBodies::RigidBodies(RigidBodies&&) noexcept = default;
RigidBodies& RigidBodies::operator=(RigidBodies&&) noexcept = default;
RigidBodies::~RigidBodies() = default;

RigidBodies RigidBodies::build(const Deck& deck, const ResolvedModel& model, const NodalArrays& nodes,
                               const std::vector<std::vector<int64_t>>& node_parts) {
  std::vector<rigid::BodyDefinition> defs = rigid::read_rigid_bodies(deck, model, node_parts);
  RigidBodies out;
  Impl& impl = *out.impl_;
  impl.slave.assign(nodes.size(), 0);
  std::vector<Diagnostic> problems;
  // Positions at the start: the nodal arrays', or the model's if they are not filled in yet.
  const std::vector<double>& x = nodes.x.size() == 3 * nodes.size() ? nodes.x : model.nodes.xyz;
  tsl::robin_map<uint32_t, std::vector<size_t>> inertia_at_node;
  for (size_t p = 0; p < model.point_inertias.size(); ++p) inertia_at_node[model.point_inertias.node[p]].push_back(p);
  for (rigid::BodyDefinition& d : defs) {
    MassMoments moments;
    for (const rigid::GivenInertia& g : d.given) moments += moments_of(g.mass, g.cg, g.inertia);
    for (size_t i = 0; i < d.nodes.size(); ++i) {
      if (!d.counts_mass[i]) continue;
      const uint32_t row = d.nodes[i];
      const double m = nodes.mass[row];
      const Vec3 p{x[3 * size_t(row)], x[3 * size_t(row) + 1], x[3 * size_t(row) + 2]};
      moments += MassMoments{m, m * p, m * outer(p, p)};
      if (row < nodes.rotary.size() && nodes.rotary[row] > 0) {
        const double j = nodes.rotary[row];
        moments.second += second_moment_from_inertia(Mat3::diagonal(j, j, j));
      }
    }
    add_point_inertia_anisotropy(model.point_inertias, inertia_at_node, d, moments);
    if (!(moments.mass > 0)) {
      Diagnostic problem;
      problem.code = "massless-rigid-body";
      problem.where = d.where;
      problem.message = fmt::format("{} has no mass", d.what);
      problems.push_back(std::move(problem));
      continue;
    }
    Body b;
    b.state.id = d.id;
    b.state.what = d.what;
    b.state.mass = moments.mass;
    const Vec3 cg = (1 / moments.mass) * moments.first;
    for (int k = 0; k < 3; ++k) b.state.cg[k] = cg[size_t(k)];
    const Mat3 inertia = inertia_from_second_moment(moments.second - moments.mass * outer(cg, cg));
    b.rotation.inertia_body = invertible_inertia(to_eigen(inertia), moments.mass);
    b.rotation.inverse_body = b.rotation.inertia_body.inverse();
    b.state.nodes = std::move(d.nodes);
    const Vector3d c(cg[0], cg[1], cg[2]);
    for (uint32_t row : b.state.nodes) {
      b.local.push_back(node_vector(x, row) - c);
      impl.slave[row] = 1;
    }
    b.locked = d.locked;
    b.initial_velocity = d.initial_velocity;
    b.given = std::move(d.given);
    b.cg0 = c;
    store_state(b);
    impl.bodies.push_back(std::move(b));
  }
  if (!problems.empty()) throw DeckError(std::move(problems));
  return out;
}

std::vector<CarriedInertia> RigidBodies::carried_inertias() const {
  std::vector<CarriedInertia> out;
  auto eigen = [](const Vec3& v) { return Vector3d(v[0], v[1], v[2]); };
  for (const Body& b : impl_->bodies) {
    if (b.fixed()) continue;  // it has not moved
    // The body's axes were the global axes at the start, so its rotation is
    // the turn since then; a piece's centre keeps its offset in body axes.
    const Matrix3d r = b.rotation.rotation();
    const Vector3d cg(b.state.cg[0], b.state.cg[1], b.state.cg[2]);
    for (const rigid::GivenInertia& g : b.given) {
      CarriedInertia c;
      c.body_id = b.state.id;
      c.keyword = g.keyword;
      c.first_card = g.first_card;
      c.cg_at_node = g.cg_at_node;
      c.local_axes = g.local_axes;
      const Vector3d at = cg + r * (eigen(g.cg) - b.cg0);
      const Matrix3d turned = r * to_eigen(g.inertia) * r.transpose();
      const Vector3d x_axis = r * eigen(g.x_axis), in_plane = r * eigen(g.in_plane);
      for (int i = 0; i < 3; ++i) {
        c.cg[i] = at(i);
        c.x_axis[i] = x_axis(i);
        c.in_plane[i] = in_plane(i);
        for (int j = 0; j < 3; ++j) c.inertia[3 * i + j] = turned(i, j);
      }
      out.push_back(c);
    }
  }
  return out;
}

size_t RigidBodies::size() const { return impl_->bodies.size(); }
const std::vector<uint8_t>& RigidBodies::is_slave() const { return impl_->slave; }
const RigidBodyState& RigidBodies::body(size_t i) const { return impl_->bodies.at(i).state; }
bool RigidBodies::translation_fixed(size_t i) const { return impl_->bodies.at(i).locked.translation == 7; }
bool RigidBodies::translation_held(size_t i) const { return impl_->bodies.at(i).locked.translation != 0; }

void RigidBodies::add_point_mass(size_t i, const double at[3], double m, double rotary, bool loaded) {
  Body& b = impl_->bodies.at(i);
  const Vector3d p(at[0], at[1], at[2]), old_cg(b.state.cg[0], b.state.cg[1], b.state.cg[2]);
  if (!loaded) {
    b.unloaded_mass += m;
    b.unloaded_first += m * p;
  }
  const double mass = b.state.mass + m;
  const Vector3d cg = (b.state.mass * old_cg + m * p) / mass;
  // Parallel axes: each piece's inertia about the new centre. The body's axes
  // are still the global axes, as before any step.
  auto shifted = [](double piece, const Vector3d& d) {
    return Matrix3d(piece * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose()));
  };
  const Matrix3d inertia = b.rotation.inertia_body + shifted(b.state.mass, old_cg - cg) + shifted(m, p - cg) +
                           rotary * Matrix3d::Identity();
  b.rotation.inertia_body = invertible_inertia(inertia, mass);
  b.rotation.inverse_body = b.rotation.inertia_body.inverse();
  b.state.mass = mass;
  for (int k = 0; k < 3; ++k) b.state.cg[k] = cg(k);
  for (Vector3d& l : b.local) l += old_cg - cg;  // the nodes' offsets from the new centre
  b.cg0 = cg;
  store_state(b);
}

void RigidBodies::adopt_node(size_t i, uint32_t row, const NodalArrays& nodes) {
  Body& b = impl_->bodies.at(i);
  const double rotary = row < nodes.rotary.size() ? nodes.rotary[row] : 0.0;
  add_point_mass(i, &nodes.x[3 * size_t(row)], nodes.mass[row], rotary);
  b.state.nodes.push_back(row);
  b.local.push_back(node_vector(nodes.x, row) - b.cg0);  // cg0: the centre add_point_mass just set
  impl_->slave[row] = 1;
}

void RigidBodies::initialise(NodalArrays& nodes) {
  impl_->dt_prev = 0;  // the velocities given are v^0: the next kick is a half step
  for (Body& b : impl_->bodies) {
    Vector3d v = Vector3d::Zero(), w = Vector3d::Zero();
    if (b.initial_velocity) {
      const auto& iv = *b.initial_velocity;
      v = {iv[0], iv[1], iv[2]};
      w = {iv[3], iv[4], iv[5]};
    } else if (!nodes.v.empty()) {
      fit_velocity(nodes, b, v, w);
    }
    zero_locked(v, b.locked.translation);
    zero_locked(w, b.locked.rotation);
    b.rotation.momentum = b.rotation.inertia_global() * w;
    for (int k = 0; k < 3; ++k) b.state.v[k] = v(k);
    store_state(b);
    const Vector3d cg(b.state.cg[0], b.state.cg[1], b.state.cg[2]);
    const Vector3d omega = b.rotation.omega();
    for (uint32_t row : b.state.nodes) {
      const Vector3d r = node_vector(nodes.x, row) - cg;
      set_node_vector(nodes.v, row, v + omega.cross(r));
      if (nodes.omega.size() >= nodes.x.size()) set_node_vector(nodes.omega, row, omega);
    }
  }
}

void RigidBodies::bring_to_rest() {
  impl_->dt_prev = 0;  // the next kick is a half step, as from rest
  for (Body& b : impl_->bodies) {
    for (double& v : b.state.v) v = 0;
    b.rotation.momentum = Vector3d::Zero();
    store_state(b);
  }
}

void RigidBodies::load_bodies(std::vector<uint8_t> loaded) { impl_->loaded = std::move(loaded); }

double RigidBodies::update(NodalArrays& nodes, double dt, const double* base_acceleration, RigidSettleStep* settle) {
  const bool has_moments = nodes.moment.size() >= nodes.x.size();
  const bool has_omega = nodes.omega.size() >= nodes.x.size();
  const bool has_acceleration = nodes.a.size() >= nodes.x.size();
  auto& bodies = impl_->bodies;
  if (dt <= 0) return 0;
  double load_work = 0, damping_work = 0;
  const double c = settle ? settle->c : 0.0, factor = settle ? settle->velocity_factor : 1.0;
  const double dt_kick = 0.5 * (impl_->dt_prev + dt);
  impl_->dt_prev = dt;
  impl_->dt_kick = dt_kick;
  // A few small bodies (the usual vehicle: wheels, hubs, the cab mounts) are
  // cheaper on one thread than a parallel region's fork and join.
  size_t body_nodes = 0;
  for (const Body& b : bodies) body_nodes += b.state.nodes.size();
#pragma omp parallel for schedule(dynamic, 4) reduction(+ : load_work, damping_work) if (body_nodes >= kParallelNodes)
  for (size_t i = 0; i < bodies.size(); ++i) {
    Body& b = bodies[i];
    if (b.fixed()) continue;
    Vector3d cg(b.state.cg[0], b.state.cg[1], b.state.cg[2]);
    Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
    Vector3d body_load = Vector3d::Zero();
    if (base_acceleration && i < impl_->loaded.size() && impl_->loaded[i]) {
      const Vector3d a(base_acceleration[0], base_acceleration[1], base_acceleration[2]);
      body_load = -(b.state.mass - b.unloaded_mass) * a;
      // The unloaded masses' load taken back where they sit: its moment about
      // the CG (whose work over a turn is not counted in the load's work).
      if (b.unloaded_mass > 0) moment -= (b.rotation.rotation() * (b.unloaded_first - b.unloaded_mass * b.cg0)).cross(-a);
    }
    force += body_load;
    if (settle && settle->relief)
      force += b.state.mass * Vector3d(settle->relief[0], settle->relief[1], settle->relief[2]);
    for (uint32_t row : b.state.nodes) {
      const Vector3d f = node_vector(nodes.f, row);
      force += f;
      moment += (node_vector(nodes.x, row) - cg).cross(f);
      if (has_moments) moment += node_vector(nodes.moment, row);
    }
    Vector3d v(b.state.v[0], b.state.v[1], b.state.v[2]);
    const Vector3d v0 = v, momentum0 = b.rotation.momentum;
    if (c > 0) {
      // (v1 - v0) / dt = F / m - c (v0 + v1) / 2, as the nodes are damped.
      const double keep = (1 - 0.5 * c * dt_kick) / (1 + 0.5 * c * dt_kick), push = dt_kick / (1 + 0.5 * c * dt_kick);
      v = keep * v + (push / b.state.mass) * force;
      b.rotation.momentum = keep * b.rotation.momentum + push * moment;
    } else {
      v += (dt_kick / b.state.mass) * force;
      b.rotation.momentum += dt_kick * moment;
    }
    v *= factor;
    b.rotation.momentum *= factor;
    zero_locked(v, b.locked.translation);
    rigid::rotate(b.rotation, b.locked.rotation, dt);
    if (c > 0) {
      // Work of the damping on the mean velocity; for the rotation on the
      // mean momentum with the step's end angular velocity (an approximation
      // second order in the step's change of inertia).
      const Vector3d vm = 0.5 * (v0 + v);
      damping_work += c * b.state.mass * vm.squaredNorm() * dt_kick;
      damping_work += c * (0.5 * (momentum0 + b.rotation.momentum)).dot(b.rotation.omega()) * dt_kick;
    }
    cg += dt * v;
    load_work += body_load.dot(dt * v);
    for (int k = 0; k < 3; ++k) {
      b.state.v[k] = v(k);
      b.state.cg[k] = cg(k);
    }
    store_state(b);
    const Matrix3d r = b.rotation.rotation();
    const Vector3d omega = b.rotation.omega();
    for (size_t n = 0; n < b.state.nodes.size(); ++n) {
      const uint32_t row = b.state.nodes[n];
      const Vector3d x_new = cg + r * b.local[n];
      // The chord velocity: exactly what moved the node this step (t + dt/2).
      const Vector3d v_new = (x_new - node_vector(nodes.x, row)) / dt;
      if (has_acceleration) set_node_vector(nodes.a, row, (v_new - node_vector(nodes.v, row)) / dt_kick);
      set_node_vector(nodes.v, row, v_new);
      set_node_vector(nodes.x, row, x_new);
      if (has_omega) set_node_vector(nodes.omega, row, omega);
    }
  }
  if (settle) settle->work = damping_work;
  return load_work;
}

double RigidBodies::set_velocity(NodalArrays& nodes, size_t i, int axis, double v) {
  Body& b = impl_->bodies.at(i);
  const size_t k = size_t(axis);
  const double free = b.state.v[k], dv = v - free;
  const double dt = impl_->dt_prev;  // the drift update() took
  b.state.v[k] = v;
  b.state.cg[k] += dv * dt;
  const bool has_acceleration = nodes.a.size() >= nodes.x.size() && impl_->dt_kick > 0;
  for (uint32_t row : b.state.nodes) {
    const size_t j = 3 * size_t(row) + k;
    nodes.x[j] += dv * dt;
    nodes.v[j] += dv;
    if (has_acceleration) nodes.a[j] += dv / impl_->dt_kick;
  }
  return free;
}

double RigidBodies::kinetic_energy() const {
  double e = 0;
  for (const Body& b : impl_->bodies) {
    const Vector3d v(b.state.v[0], b.state.v[1], b.state.v[2]);
    e += 0.5 * b.state.mass * v.squaredNorm() + b.rotation.energy();
  }
  return e;
}

}  // namespace rigkit::solver
