// *SECTION_BEAM ELFORM 3: truss, axial force only, constant area A. The
// axial strain increment is the logarithmic one, ln(L / L_previous), and
// the stress follows the material's update_uniaxial. An initial state
// (*INITIAL_STRESS_BEAM) sets the axial stress and the plastic strain.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "beam/beam_block_base.hpp"
#include "beam/beam_blocks.hpp"

namespace rigkit::solver::beam {

namespace {

SectionProperties truss_properties(const BlockInput& in, const BeamSection& s) {
  SectionProperties p;
  p.area = s.area > 0 ? s.area : in.area;
  p.nsm = s.nsm;
  return p;
}

class Truss final : public BeamBlockBase {
 public:
  Truss(const BlockInput& in, const BeamSection& s)
      : BeamBlockBase(in, truss_properties(in, s), false), nh_(material_->history_size()) {
    stress_.assign(size(), 0.0);
    length_.assign(size(), 0.0);
    history_.assign(size() * size_t(nh_), 0.0);
  }

  std::string formulation() const override { return "truss (ELFORM 3)"; }
  bool has_rotations() const override { return false; }

  int section_points() const override { return 1; }

  double set_initial_point(size_t e, int point, const PointState& state) override {
    if (e >= size() || point != 0)
      throw std::out_of_range(fmt::format("truss initial stress: no point {} in element {}", point, e));
    stress_[e] = state.axial;
    if (nh_ > 0) history_[e * size_t(nh_)] = state.plastic_strain;
    return std::hypot(state.shear_s, state.shear_t);
  }

  int restart_points() const override { return 1; }
  int extra_history_values() const override { return std::max(0, nh_ - 1); }

  // The axial stress along the current axis.
  bool point_state(size_t e, int point, const NodalState& s, RestartPoint& out) const override {
    if (e >= size() || point != 0) return false;
    const uint32_t a = conn_[2 * e], b = conn_[2 * e + 1];
    Vec3 d(s.x[3 * size_t(b)] - s.x[3 * size_t(a)], s.x[3 * size_t(b) + 1] - s.x[3 * size_t(a) + 1],
           s.x[3 * size_t(b) + 2] - s.x[3 * size_t(a) + 2]);
    if (!(d.norm() > 0)) return false;
    d.normalize();
    Mat3 frame = Mat3::Identity();
    frame.col(0) = d;
    global_point_stress(frame, stress_[e], 0, 0, out.stress);
    out.plastic_strain = nh_ > 0 ? history_[e * size_t(nh_)] : 0;
    return true;
  }

  void forces(const NodalState& s, double dt, size_t begin, size_t end, double* fe, BlockEnergy& energy) override {
    PointInput pin;
    pin.dt = dt;
    for (size_t e = begin; e < end; ++e) {
      const uint32_t a = conn_[2 * e], b = conn_[2 * e + 1];
      const Vec3 d(s.x[3 * size_t(b)] - s.x[3 * size_t(a)], s.x[3 * size_t(b) + 1] - s.x[3 * size_t(a) + 1],
                   s.x[3 * size_t(b) + 2] - s.x[3 * size_t(a) + 2]);
      const double L = d.norm();
      if (!(L > 0))
        throw std::runtime_error(fmt::format("truss element {} of part {} has collapsed to zero length", ids_[e], part_id_));
      if (length_[e] == 0) length_[e] = initial_length(s.x0, e);
      const double de = std::log(L / length_[e]);
      const double before = stress_[e];
      pin.characteristic_length = L;
      pin.temperature = mean_temperature(&conn_[2 * e], 2);
      material_->update_uniaxial(de, stress_[e], &history_[e * size_t(nh_)], pin);
      energy.internal += 0.5 * (before + stress_[e]) * de * section_.area * 0.5 * (L + length_[e]);
      length_[e] = L;
      const Vec3 pull = (stress_[e] * section_.area / L) * d;  // tension pulls the nodes together
      double* out = fe + 12 * e;
      for (int i = 0; i < 3; ++i) {
        out[i] = pull[i];
        out[6 + i] = -pull[i];
        out[3 + i] = out[9 + i] = 0;
      }
    }
  }

 private:
  int nh_;
  std::vector<double> stress_, length_, history_;
};

}  // namespace

std::unique_ptr<ElementBlock> make_truss(const BlockInput& in, const BeamSection& section) {
  return std::make_unique<Truss>(in, section);
}

}  // namespace rigkit::solver::beam
