// *SECTION_BEAM ELFORM 1: Hughes-Liu beam with cross-section integration.
//
// Simplifications (said in the report too): the kinematics are the
// co-rotational ones of beam_corotation.hpp with one integration station
// at mid-length (as Hughes-Liu has), rather than Hughes-Liu's degenerated
// 8-node solid with fibre directors; strains come from the total
// co-rotated deformation,
//   axial at section point (s, t):  eps = e0 - s k_t + t k_s,
//   e0 = (L - L0) / L0, k_s, k_t = end-rotation differences / L0,
// and each point's stress follows incrementally through the material's
// update_uniaxial. Transverse shear (shear area SHRF A, strains from the
// mean end rotations relative to the chord) and torsion (G J) are elastic.
//
// Initial state (*INITIAL_STRESS_BEAM): each point's axial stress and
// plastic strain start where given; its transverse shear stresses, which
// the points do not carry, start the shear forces and torque as their
// section integrals Q_s = sum w sigma_rs, Q_t = sum w sigma_rt,
// T = sum w (s sigma_rt - t sigma_rs), to which the elastic resultants add.
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "beam/beam_block_base.hpp"
#include "beam/beam_blocks.hpp"
#include "beam/beam_cross_section.hpp"

namespace rigkit::solver::beam {

namespace {

SectionProperties integrated_properties(const IntegratedSection& cs, const BeamSection& s) {
  SectionProperties p;
  p.area = cs.area;
  p.iss = cs.iss;
  p.itt = cs.itt;
  p.torsion = cs.torsion;
  p.shear_area = s.shear_factor * cs.area;
  p.nsm = s.nsm;
  return p;
}

class HughesLiuBeam final : public BeamBlockBase {
 public:
  HughesLiuBeam(const BlockInput& in, const BeamSection& s, IntegratedSection cs)
      : BeamBlockBase(in, integrated_properties(cs, s), false), points_(std::move(cs.points)),
        nh_(material_->history_size()) {
    section_rule_ = s.quadrature == 0 ? 2 : s.quadrature;
    tubular_ = s.cst == 1;
    for (const SectionPoint& q : points_) polar_ += q.weight * (q.s * q.s + q.t * q.t);
    const size_t n = size() * points_.size();
    stress_.assign(n, 0.0);
    strain_.assign(n, 0.0);
    history_.assign(n * size_t(nh_), 0.0);
    elastic_energy_.assign(size(), 0.0);
  }

  std::string formulation() const override {
    return fmt::format("Hughes-Liu beam (ELFORM 1), {} section points, co-rotational, elastic shear and torsion",
                       points_.size());
  }

  int section_points() const override { return int(points_.size()); }

  double set_initial_point(size_t e, int point, const PointState& state) override {
    if (e >= size() || point < 0 || size_t(point) >= points_.size())
      throw std::out_of_range(fmt::format("Hughes-Liu initial stress: no point {} in element {}", point, e));
    const size_t at = e * points_.size() + size_t(point);
    stress_[at] = state.axial;
    if (nh_ > 0) history_[at * size_t(nh_)] = state.plastic_strain;
    if (state.shear_s == 0 && state.shear_t == 0 && point_shear_.empty()) return 0;
    if (point_shear_.empty()) {
      point_shear_.assign(2 * stress_.size(), 0.0);
      initial_resultants_.assign(3 * size(), 0.0);
    }
    // Replace this point's share of the element's initial shear and torque.
    const SectionPoint& q = points_[size_t(point)];
    const double change_s = state.shear_s - point_shear_[2 * at], change_t = state.shear_t - point_shear_[2 * at + 1];
    double* r = &initial_resultants_[3 * e];
    r[0] += q.weight * change_s;
    r[1] += q.weight * change_t;
    r[2] += q.weight * (q.s * change_t - q.t * change_s);
    point_shear_[2 * at] = state.shear_s;
    point_shear_[2 * at + 1] = state.shear_t;
    return 0;
  }

  int restart_points() const override { return int(points_.size()); }
  int extra_history_values() const override { return std::max(0, nh_ - 1); }

  // The axial stress of the point, and the element's transverse shears
  // Q_s, Q_t and torque T (elastic, from the co-rotated deformation) as
  // point shears that give them back through set_initial_point: Q / A
  // uniform, and T as tau_s = -T t / J_p, tau_t = T s / J_p with J_p the
  // points' polar moment (they add no shear force on a symmetric section).
  bool point_state(size_t e, int point, const NodalState& s, RestartPoint& out) const override {
    if (e >= size() || point < 0 || size_t(point) >= points_.size()) return false;
    const CorotatedState k = current_state(s, e);
    const double L0 = initial_length(s.x0, e);
    const double gamma_s = -0.5 * (k.theta1.z() + k.theta2.z()), gamma_t = 0.5 * (k.theta1.y() + k.theta2.y());
    const double twist = k.theta2.x() - k.theta1.x();
    const double* r0 = initial_resultants_.empty() ? kNoResultants : &initial_resultants_[3 * e];
    const double Qs = r0[0] + shear_modulus_ * section_.shear_area * gamma_s;
    const double Qt = r0[1] + shear_modulus_ * section_.shear_area * gamma_t;
    const double T = r0[2] + shear_modulus_ * section_.torsion / L0 * twist;
    const SectionPoint& q = points_[size_t(point)];
    const double torsion = polar_ > 0 ? T / polar_ : 0;
    const size_t at = e * points_.size() + size_t(point);
    global_point_stress(k.frame, stress_[at], Qs / section_.area - torsion * q.t, Qt / section_.area + torsion * q.s,
                        out.stress);
    out.plastic_strain = nh_ > 0 ? history_[at * size_t(nh_)] : 0;
    return true;
  }

  void forces(const NodalState& s, double dt, size_t begin, size_t end, double* fe, BlockEnergy& energy) override {
    const size_t np = points_.size();
    PointInput pin;
    pin.dt = dt;
    for (size_t e = begin; e < end; ++e) {
      const CorotatedState k = advance(s, dt, e);
      const double L0 = initial_length(s.x0, e);
      pin.characteristic_length = L0;
      pin.temperature = mean_temperature(&conn_[2 * e], 2);
      const double e0 = (k.length - L0) / L0;
      const double ks = (k.theta2.y() - k.theta1.y()) / L0, kt = (k.theta2.z() - k.theta1.z()) / L0;
      double N = 0, Ms = 0, Mt = 0;
      for (size_t p = 0; p < np; ++p) {
        const SectionPoint& q = points_[p];
        const size_t at = e * np + p;
        const double eps = e0 - q.s * kt + q.t * ks;
        const double de = eps - strain_[at];
        const double before = stress_[at];
        material_->update_uniaxial(de, stress_[at], &history_[at * size_t(nh_)], pin);
        strain_[at] = eps;
        energy.internal += 0.5 * (before + stress_[at]) * de * q.weight * L0;
        N += q.weight * stress_[at];
        Ms += q.weight * stress_[at] * q.t;
        Mt -= q.weight * stress_[at] * q.s;
      }
      const double gamma_s = -0.5 * (k.theta1.z() + k.theta2.z()), gamma_t = 0.5 * (k.theta1.y() + k.theta2.y());
      const double twist = k.theta2.x() - k.theta1.x();
      const double* r0 = initial_resultants_.empty() ? kNoResultants : &initial_resultants_[3 * e];
      const double shear_k = shear_modulus_ * section_.shear_area, torsion_k = shear_modulus_ * section_.torsion / L0;
      const double Qs = r0[0] + shear_k * gamma_s, Qt = r0[1] + shear_k * gamma_t, T = r0[2] + torsion_k * twist;
      LocalForces f;
      f.axial = N;
      f.moment1 = Vec3(-T, -Ms + 0.5 * Qt * L0, -Mt - 0.5 * Qs * L0);
      f.moment2 = Vec3(T, Ms + 0.5 * Qt * L0, Mt - 0.5 * Qs * L0);
      // Work of the shear forces and torque from the initial state on.
      const double U = (r0[0] + 0.5 * shear_k * gamma_s) * gamma_s * L0 + (r0[1] + 0.5 * shear_k * gamma_t) * gamma_t * L0 +
                       (r0[2] + 0.5 * torsion_k * twist) * twist;
      energy.internal += U - elastic_energy_[e];
      elastic_energy_[e] = U;
      nodal_forces(k, f, fe + 12 * e);
    }
  }

  size_t bytes() const override {
    return BeamBlockBase::bytes() + points_.size() * (2 + size_t(nh_)) * sizeof(double) + sizeof(double);
  }

 private:
  std::vector<SectionPoint> points_;
  int nh_;
  double polar_ = 0;  // sum of w (s^2 + t^2) over the section points
  std::vector<double> stress_, strain_, history_;  // per element and section point
  std::vector<double> elastic_energy_;             // shear and torsion strain energy
  // Initial state: per point sigma_rs, sigma_rt; per element Q_s, Q_t, T. Empty without initial shear.
  std::vector<double> point_shear_, initial_resultants_;
  static constexpr double kNoResultants[3] = {0, 0, 0};
};

}  // namespace

std::unique_ptr<ElementBlock> make_hughes_liu_beam(const BlockInput& in, const BeamSection& section) {
  return std::make_unique<HughesLiuBeam>(in, section, integrate_section(section));
}

}  // namespace rigkit::solver::beam
