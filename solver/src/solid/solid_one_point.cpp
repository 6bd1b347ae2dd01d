// *SECTION_SOLID ELFORM 1: constant stress hex with Flanagan-Belytschko
// hourglass control.
//
// Strain rate and spin are taken at the mid-step geometry x - dt v / 2
// (for a rigid rotation from x^n to x^n+1 that gradient is exactly skew,
// so no strain appears); forces use the end-of-step geometry. The mean
// gradient of the element is the volume average of dN/dx, exact for any
// trilinear shape (Flanagan & Belytschko's uniform strain gradient).
//
// Hourglass (LS-DYNA IHQ), forces from FB's vectors gamma built with the
// exact volume-averaged gradient:
//   1, 2, 3  viscous, Q = a_h q with a_h = QH rho c V^(2/3) / 4 (LS-DYNA's
//            coefficient).
//   4, 5     stiffness, Q accumulates k q dt with k = QH (lambda + 2 mu) V
//            b_iI b_iI / 3 (FB's stiffness form; LS-DYNA's exact scaling of
//            type 4 was not available to check), rotated with the element's
//            spin to first order.
// Approximation: as we read the manual, LS-DYNA's types 3 and 5 are the ones
// with exact volume integration, types 2 and 4 evaluate at the centre, and
// type 1 projects on the raw base vectors h; here 1-3 are one formula and
// 4-5 another. They coincide for parallelepipeds; formulation() says so.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solid/hex_hourglass.hpp"
#include "solid/solid_block_base.hpp"
#include "solid/solid_blocks.hpp"
#include "solid/solid_point.hpp"

namespace rigkit::solver::solid {

namespace {

class OnePointHex final : public SolidBlockBase {
 public:
  explicit OnePointHex(const BlockInput& in)
      : SolidBlockBase(in, 1), ihq_(in.hourglass_type == 0 ? 1 : in.hourglass_type), qh_(in.hourglass_coefficient) {
    if (ihq_ < 1 || ihq_ > 5)
      throw std::invalid_argument(fmt::format(
          "part {}: hourglass type IHQ {} is not supported for ELFORM 1 solids (IHQ 1-5 are)", part_id_, ihq_));
    if (stiffness()) hourglass_force_.assign(size() * 12, 0.0);
  }

  bool viscous_hourglass() const override { return !stiffness(); }

  std::string formulation() const override {
    const char* note = ihq_ == 3 || ihq_ == 5 ? "" : stiffness() ? " (run as IHQ 5)" : " (run as IHQ 3)";
    return fmt::format("constant stress solid (ELFORM 1), Flanagan-Belytschko {} hourglass IHQ {}{}",
                       stiffness() ? "stiffness" : "viscous", ihq_, note);
  }

  void forces(const NodalState& s, double dt, size_t begin, size_t end, double* fe, BlockEnergy& energy) override {
    for (size_t e = begin; e < end; ++e) element_forces(s, dt, e, fe + e * 48, energy);
  }

  size_t bytes() const override {
    return SolidBlockBase::bytes() + (size() ? hourglass_force_.size() * sizeof(double) / size() : 0);
  }

 private:
  bool stiffness() const { return ihq_ >= 4; }

  void element_forces(const NodalState& s, double dt, size_t e, double* out, BlockEnergy& energy) {
    const uint32_t* c = &conn_[8 * e];
    Nodes8 x, v, xm;
    gather(s.x, c, x);
    gather(s.v, c, v);
    for (int I = 0; I < 8; ++I)
      for (int i = 0; i < 3; ++i) xm[I][i] = x[I][i] - 0.5 * dt * v[I][i];

    // Stress update at mid-step.
    double bm[8][3];
    const double vm = mean_gradient(xm, bm);
    if (!(vm > 0)) negative_volume(e, vm, "mid-step volume");
    double L[3][3], de[6], W[3][3];
    velocity_gradient(v, bm, L);
    split_rate(L, dt, de, W);
    double* sig = stress_at(e, 0);
    jaumann_rotate(sig, W, dt);
    double before[6];
    std::copy(sig, sig + 6, before);
    PointInput pin;
    pin.dt = dt;
    pin.characteristic_length = std::cbrt(vm);
    pin.temperature = mean_temperature(&conn_[8 * e], 8);
    material_->update_3d(de, sig, history_at(e, 0), pin);
    energy.internal += 0.5 * (stress_work(before, de) + stress_work(sig, de)) * vm;

    // Forces at the end of the step.
    double b[8][3];
    const double vol = mean_gradient(x, b);
    if (!(vol > 0)) negative_volume(e, vol, "volume");
    const double rate = L[0][0] + L[1][1] + L[2][2];
    volumetric_rate_[e] = rate;
    const double rho = density_ * initial_volume(s.x0, e) / vol;
    const double q = bulk_viscosity(rho, std::cbrt(vol), wave_speed_, rate, q1_, q2_);
    energy.internal -= q * rate * vm * dt;
    const double S[3][3] = {{sig[0] - q, sig[3], sig[5]}, {sig[3], sig[1] - q, sig[4]}, {sig[5], sig[4], sig[2] - q}};

    double gamma[4][8], qrate[3][4], Q[3][4], fhg[8][3];
    hourglass_shape_vectors(x, b, gamma);
    hourglass_rates(v, gamma, qrate);
    if (stiffness()) {
      double* H = &hourglass_force_[12 * e];
      double bb = 0;
      for (int I = 0; I < 8; ++I) bb += b[I][0] * b[I][0] + b[I][1] * b[I][1] + b[I][2] * b[I][2];
      const double k = qh_ * rho * wave_speed_ * wave_speed_ * vol * bb / 3;
      double rotated[12];
      for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 4; ++a) {
          double wq = 0;
          for (int j = 0; j < 3; ++j) wq += W[i][j] * H[4 * j + a];
          rotated[4 * i + a] = H[4 * i + a] + dt * wq + k * qrate[i][a] * dt;
        }
      std::copy(rotated, rotated + 12, H);
      for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 4; ++a) Q[i][a] = H[4 * i + a];
    } else {
      const double ah = qh_ * rho * wave_speed_ * std::pow(vol, 2.0 / 3.0) / 4;
      for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 4; ++a) Q[i][a] = ah * qrate[i][a];
    }
    hourglass_nodal_forces(Q, gamma, fhg);

    double hourglass_power = 0;
    for (int I = 0; I < 8; ++I) {
      for (int i = 0; i < 3; ++i) {
        const double f = vol * (S[i][0] * b[I][0] + S[i][1] * b[I][1] + S[i][2] * b[I][2]);
        out[6 * I + i] = -(f + fhg[I][i]);
        hourglass_power += fhg[I][i] * v[I][i];
      }
      out[6 * I + 3] = out[6 * I + 4] = out[6 * I + 5] = 0;
    }
    energy.hourglass += hourglass_power * dt;
  }

  int ihq_;
  double qh_;
  std::vector<double> hourglass_force_;  // 12 per element (stiffness types): Q[i][a], global axes
};

}  // namespace

std::unique_ptr<ElementBlock> make_one_point_hex(const BlockInput& in) { return std::make_unique<OnePointHex>(in); }

}  // namespace rigkit::solver::solid
