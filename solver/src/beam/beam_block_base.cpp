#include "beam/beam_block_base.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rigkit::solver::beam {

namespace {
Vec3 point(const double* x, uint32_t row) { return Vec3(x[3 * size_t(row)], x[3 * size_t(row) + 1], x[3 * size_t(row) + 2]); }
}  // namespace

BeamBlockBase::BeamBlockBase(const BlockInput& in, const SectionProperties& p, bool bending_time_step)
    : part_id_(in.part_id), elform_(in.elform), material_(in.material), ids_(in.element_id), section_(p),
      bending_time_step_(bending_time_step) {
  if (!material_) throw std::invalid_argument(fmt::format("part {}: beam block without a material", part_id_));
  if (material_->is_rigid())
    throw std::invalid_argument(fmt::format("part {}: {} is rigid; rigid parts are not element blocks", part_id_,
                                            material_->keyword()));
  const size_t n = ids_.size();
  const int npe = in.nodes_per_element;
  if (npe < 2 || in.conn.size() != size_t(npe) * n)
    throw std::invalid_argument(fmt::format("part {}: beam blocks need at least 2 node rows per element", part_id_));
  if (!in.orientation_node.empty() && in.orientation_node.size() != n)
    throw std::invalid_argument(fmt::format("part {}: {} orientation nodes for {} beams", part_id_,
                                            in.orientation_node.size(), n));
  conn_.resize(2 * n);
  orientation_.assign(n, UINT32_MAX);
  for (size_t e = 0; e < n; ++e) {
    conn_[2 * e] = in.conn[size_t(npe) * e];
    conn_[2 * e + 1] = in.conn[size_t(npe) * e + 1];
    if (!in.orientation_node.empty()) orientation_[e] = in.orientation_node[e];
    else if (npe >= 3) orientation_[e] = in.conn[size_t(npe) * e + 2];
  }
  const ElasticConstants ec = material_->elastic();
  if (!(ec.density > 0) || !(ec.youngs > 0))
    throw std::invalid_argument(fmt::format("part {}: material {} has no positive density and Young's modulus",
                                            part_id_, material_->id()));
  if (!(section_.area > 0))
    throw std::invalid_argument(fmt::format("part {}: the beam section has no cross-section area", part_id_));
  density_ = ec.density;
  youngs_ = ec.youngs;
  shear_modulus_ = ec.shear();
  wave_speed_ = ec.bar_wave_speed();
  rotations_.resize(18 * n);
  for (size_t e = 0; e < n; ++e)
    for (int k = 0; k < 2; ++k) {
      Eigen::Map<Mat3> R(&rotations_[18 * e + 9 * size_t(k)]);
      R.setIdentity();
    }
}

double BeamBlockBase::initial_length(const double* x0, size_t e) const {
  return (point(x0, conn_[2 * e + 1]) - point(x0, conn_[2 * e])).norm();
}

Mat3 BeamBlockBase::initial_frame_of(const double* x0, size_t e) const {
  const Vec3 x1 = point(x0, conn_[2 * e]), x2 = point(x0, conn_[2 * e + 1]);
  Mat3 frame;
  const uint32_t o = orientation_[e];
  const bool has_node = o != UINT32_MAX && o != conn_[2 * e] && o != conn_[2 * e + 1];
  const Vec3 xo = has_node ? point(x0, o) : Vec3::Zero();
  if (!initial_frame(x1, x2, has_node ? &xo : nullptr, frame))
    throw std::runtime_error(fmt::format("beam element {} of part {}: zero length or orientation node on its axis",
                                         ids_[e], part_id_));
  return frame;
}

void BeamBlockBase::add_lumped_mass(const double* x0, double* mass, double* rotary_inertia) const {
  const double A = section_.area, I = std::max(section_.iss, section_.itt);
  const double rho = density_ + section_.nsm / A;
  for (size_t e = 0; e < size(); ++e) {
    const double L = initial_length(x0, e);
    const double m = rho * A * L / 2;
    const double j = rho * L / 2 * (3 * I + A * L * L / 4);
    for (int k = 0; k < 2; ++k) {
      mass[conn_[2 * e + k]] += m;
      if (rotary_inertia) rotary_inertia[conn_[2 * e + k]] += j;
    }
  }
}

void BeamBlockBase::stable_time_steps(const NodalState& s, double* dt) const {
  const double A = section_.area, I = std::max(section_.iss, section_.itt);
  for (size_t e = 0; e < size(); ++e) {
    const double L = (point(s.x, conn_[2 * e + 1]) - point(s.x, conn_[2 * e])).norm();
    double step = L / wave_speed_;
    if (bending_time_step_ && I > 0)
      step = std::min(step, 0.5 * L / (wave_speed_ * std::sqrt(3 * I * (1 / (A * L * L) + 1 / (12 * I + A * L * L)))));
    dt[e] = step;
  }
}

CorotatedState BeamBlockBase::advance(const NodalState& s, double dt, size_t e) {
  Eigen::Map<Mat3> R1(&rotations_[18 * e]), R2(&rotations_[18 * e + 9]);
  const uint32_t a = conn_[2 * e], b = conn_[2 * e + 1];
  if (s.omega) {
    R1 = (rotation(dt * point(s.omega, a)) * R1).eval();
    R2 = (rotation(dt * point(s.omega, b)) * R2).eval();
  }
  const Vec3 x1 = point(s.x, a), x2 = point(s.x, b);
  if (!((x2 - x1).norm() > 0))
    throw std::runtime_error(fmt::format("beam element {} of part {} has collapsed to zero length", ids_[e], part_id_));
  return corotate(x1, x2, R1, R2, initial_frame_of(s.x0, e));
}

CorotatedState BeamBlockBase::current_state(const NodalState& s, size_t e) const {
  Eigen::Map<const Mat3> R1(&rotations_[18 * e]), R2(&rotations_[18 * e + 9]);
  const uint32_t a = conn_[2 * e], b = conn_[2 * e + 1];
  return corotate(point(s.x, a), point(s.x, b), R1, R2, initial_frame_of(s.x0, e));
}

void BeamBlockBase::global_point_stress(const Mat3& frame, double axial, double shear_s, double shear_t, double out[6]) {
  const Vec3 r = frame.col(0), s = frame.col(1), t = frame.col(2);
  const Mat3 m = axial * r * r.transpose() + shear_s * (r * s.transpose() + s * r.transpose()) +
                 shear_t * (r * t.transpose() + t * r.transpose());
  out[0] = m(0, 0);
  out[1] = m(1, 1);
  out[2] = m(2, 2);
  out[3] = m(0, 1);
  out[4] = m(1, 2);
  out[5] = m(2, 0);
}

void BeamBlockBase::initial_axes(const double* x0, size_t i, double axes[9]) const {
  Eigen::Map<Mat3> out(axes);  // column-major: r, s, t
  out = initial_frame_of(x0, i);
}

double BeamBlockBase::set_initial_point(size_t /*i*/, int /*point*/, const PointState& /*state*/) {
  throw std::logic_error(formulation() + " takes initial resultants, not section-point stresses");
}

void BeamBlockBase::set_initial_resultants(size_t /*i*/, double /*axial_force*/, double /*torque*/) {
  throw std::logic_error(formulation() + " takes section-point stresses, not initial resultants");
}

size_t BeamBlockBase::bytes() const {
  return (conn_.size() + orientation_.size()) * sizeof(uint32_t) / std::max<size_t>(size(), 1) + sizeof(int64_t) +
         18 * sizeof(double);
}

}  // namespace rigkit::solver::beam
