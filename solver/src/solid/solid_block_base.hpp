#pragma once
// What the one-point and the selectively reduced hex blocks share: inputs,
// per-point stress and history storage, lumped mass, time step and the
// negative-volume stop.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "rigkit/solver/element_block.hpp"
#include "thermal/temperature_receiver.hpp"
#include "solid/hex_geometry.hpp"

namespace rigkit::solver::solid {

// TemperatureReceiver: materials at the integration points get the element temperature.
class SolidBlockBase : public ElementBlock, public TemperatureReceiver {
 public:
  int64_t part_id() const override { return part_id_; }
  size_t size() const override { return ids_.size(); }
  int nodes_per_element() const override { return 8; }
  const uint32_t* connectivity() const override { return conn_.data(); }
  bool has_rotations() const override { return false; }
  int64_t element_id(size_t i) const override { return ids_[i]; }

  // rho V0 / 8 to each of the eight node slots (a repeated node of a
  // degenerate hex receives one share per slot it fills).
  void add_lumped_mass(const double* x0, double* mass, double* rotary_inertia) const override;
  // LS-DYNA's rule (solid_point.hpp). Measured limitation, kept because the
  // rule is LS-DYNA's: one hex whose eight nodes are all free (a lone
  // element, or one held only by soft springs) has a dilatational mode at
  // sqrt((12 lambda + 8 mu) / (4 lambda + 8 mu)) times 2 c / L (1.36 at
  // nu = 0.3), so it is stable only with TSSFAC below 0.73 at nu = 0.3;
  // a 4 x 4 x 2 block at nu = 0.3 and TSSFAC 0.9 ran stably (test_solid_spin).
  void stable_time_steps(const NodalState& s, double* dt) const override;
  size_t bytes() const override;
  // Stresses are kept in global axes, so an initial stress is copied as
  // given. Points of ELFORM 2 are in the order of kCorner (hex_geometry.hpp).
  int stress_points() const override { return points_; }
  double set_initial_stress(size_t e, int point, const double global_stress[6], double plastic_strain,
                            const double* x0) override;
  bool point_state(size_t e, int point, const NodalState& s, RestartPoint& out) const override;
  int extra_history_values() const override { return std::max(0, nh_ - 1); }

  // Stress of integration point p of element e (Voigt, global axes).
  const double* stress(size_t e, int p = 0) const { return &stress_[(e * size_t(points_) + size_t(p)) * 6]; }

 protected:
  SolidBlockBase(const BlockInput& in, int points_per_element);
  [[noreturn]] void negative_volume(size_t e, double value, const char* what) const;
  // Initial volume of element e (for the current density rho0 V0 / V):
  // kept by add_lumped_mass, computed from x0 when forces() runs without it.
  double initial_volume(const double* x0, size_t e) const;
  double* stress_at(size_t e, int p) { return &stress_[(e * size_t(points_) + size_t(p)) * 6]; }
  double* history_at(size_t e, int p) { return history_.data() + (e * size_t(points_) + size_t(p)) * size_t(nh_); }

  int64_t part_id_ = 0;
  int elform_ = 0;
  std::shared_ptr<const Material> material_;
  std::vector<int64_t> ids_;
  std::vector<uint32_t> conn_;
  std::vector<uint8_t> tetrahedron_;  // 1: a tet written as a hex (4 distinct nodes)
  double q1_ = 1.5, q2_ = 0.06;
  double density_ = 0, wave_speed_ = 0;
  int points_ = 1, nh_ = 0;
  std::vector<double> stress_, history_;
  std::vector<double> volumetric_rate_;  // tr d of the last step, for the time step's bulk viscosity term
  // Filled once by add_lumped_mass (which the model calls, on one thread,
  // before any forces()); forces() only reads it.
  mutable std::vector<double> volume0_;
};

}  // namespace rigkit::solver::solid
