#pragma once
// What the beam blocks share: connectivity and orientation, section
// properties, the per-element copies of the nodal rotations, lumped mass
// and rotary inertia, the time step, and the initial frame the initial
// state (*INITIAL_STRESS_BEAM) is given in.
#include <memory>
#include <string>
#include <vector>

#include "beam/beam_corotation.hpp"
#include "beam/beam_initial_state.hpp"
#include "beam/beam_section.hpp"
#include "rigkit/solver/element_block.hpp"
#include "thermal/temperature_receiver.hpp"

namespace rigkit::solver::beam {

// Section properties the formulations use (local s and t axes).
struct SectionProperties {
  double area = 0, iss = 0, itt = 0, torsion = 0, shear_area = 0, nsm = 0;
};

// TemperatureReceiver: materials at the section points get the element temperature.
// InitialStateReceiver: each formulation takes the state it has (section
// points or resultants); the other setter throws std::logic_error.
class BeamBlockBase : public ElementBlock, public TemperatureReceiver, public InitialStateReceiver {
 public:
  int64_t part_id() const override { return part_id_; }
  size_t size() const override { return ids_.size(); }
  int nodes_per_element() const override { return 2; }
  const uint32_t* connectivity() const override { return conn_.data(); }
  bool has_rotations() const override { return true; }
  int64_t element_id(size_t i) const override { return ids_[i]; }

  // Mass (rho A + NSM) L / 2 per node. Rotary inertia per node
  // (rho + NSM / A) L / 2 (3 I + A L^2 / 4), I the larger of Iss and Itt:
  // scaled above the physical value (as explicit codes do for beams) so
  // that the bending modes of one element allow the bending time step
  // below (see stable_time_steps) and the isotropic nodal inertia also
  // covers torsion.
  void add_lumped_mass(const double* x0, double* mass, double* rotary_inertia) const override;
  // L / c with c = sqrt(E / rho); with bending_time_step_ (ELFORM 2), also
  // the bending step 0.5 L / (c sqrt(3 I (1 / (A L^2) + 1 / (12 I + A L^2)))),
  // the highest frequency of one element's bending modes with the masses
  // above, whichever is smaller.
  void stable_time_steps(const NodalState& s, double* dt) const override;
  size_t bytes() const override;

  void initial_axes(const double* x0, size_t i, double axes[9]) const override;
  int section_rule() const override { return section_rule_; }
  bool tubular_section() const override { return tubular_; }
  double set_initial_point(size_t i, int point, const PointState& state) override;
  void set_initial_resultants(size_t i, double axial_force, double torque) override;

 protected:
  BeamBlockBase(const BlockInput& in, const SectionProperties& p, bool bending_time_step);
  // Element e's co-rotated state at s.x with the rotations it has (no
  // advance): what a restart file reads the state in.
  CorotatedState current_state(const NodalState& s, size_t e) const;
  // The state of a point whose axial and transverse shear stresses in the
  // current frame are given, as a global tensor (restart files).
  static void global_point_stress(const Mat3& frame, double axial, double shear_s, double shear_t, double out[6]);
  // Advance element e's nodal rotations by omega dt and measure its
  // co-rotated deformation; throws std::runtime_error naming element and
  // part for a beam of zero length.
  CorotatedState advance(const NodalState& s, double dt, size_t e);
  Mat3 initial_frame_of(const double* x0, size_t e) const;
  double initial_length(const double* x0, size_t e) const;

  int64_t part_id_ = 0;
  int elform_ = 0;
  std::shared_ptr<const Material> material_;
  std::vector<int64_t> ids_;
  std::vector<uint32_t> conn_, orientation_;
  SectionProperties section_;
  double density_ = 0, youngs_ = 0, shear_modulus_ = 0, wave_speed_ = 0;
  bool bending_time_step_ = false;
  std::vector<double> rotations_;  // 18 per element: R1, R2 column-major
  int section_rule_ = 0;           // QR of an integrated section (restart files name it), 0 otherwise
  bool tubular_ = false;           // CST 1: the section points are rigkit's own layout
};

}  // namespace rigkit::solver::beam
