#pragma once
// *INITIAL_STRESS_BEAM as the beam blocks take it: a starting state in the
// element's initial local axes (r along the beam, s and t across it, the
// frame of beam_corotation.hpp's initial_frame), set once, one thread,
// before the first cycle. The reader (model/initial_stress_beam.hpp) turns
// global components into these axes; the blocks never see the keyword.
// Plain arrays, as in element_block.hpp: callers need no Eigen.
#include <cstddef>

namespace rigkit::solver::beam {

// One cross-section point: the axial stress sigma_rr, the transverse shear
// stresses sigma_rs and sigma_rt, the effective plastic strain.
struct PointState {
  double axial = 0, shear_s = 0, shear_t = 0, plastic_strain = 0;
};

class InitialStateReceiver {
 public:
  virtual ~InitialStateReceiver() = default;
  // Points that take a PointState: the section points of an integrated
  // beam, 1 for a truss; 0 for a resultant beam, which takes resultants.
  virtual int section_points() const = 0;
  // Initial axes of element i at the coordinates x0: r, s, t, each as
  // three global components (axes[0..2] = r).
  virtual void initial_axes(const double* x0, size_t i, double axes[9]) const = 0;
  // Returns the part of the state the point cannot hold (a truss: its
  // shear stresses, as the size of (shear_s, shear_t)); 0 when it took all.
  virtual double set_initial_point(size_t i, int point, const PointState& state) = 0;
  // Axial force (positive in tension) and torque (the internal torque
  // about +r, positive when the twist from node 1 to node 2 is).
  virtual void set_initial_resultants(size_t i, double axial_force, double torque) = 0;
  // The cross-section rule an *INITIAL_STRESS_BEAM of this block names
  // (RULE = QR), 0 for blocks without one; whether the section is a tube,
  // whose points follow rigkit's own layout.
  virtual int section_rule() const { return 0; }
  virtual bool tubular_section() const { return false; }
};

}  // namespace rigkit::solver::beam
