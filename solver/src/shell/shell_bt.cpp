#include "shell/shell_bt.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "shell/shell_geometry.hpp"
#include "shell/shell_hourglass.hpp"
#include "shell/shell_time_step.hpp"
#include "shell/through_thickness.hpp"

namespace rigkit::solver {

namespace {

using shell::Frame;

constexpr int kNodes = 4;
constexpr int kDofs = 6 * kNodes;  // fe values per element
constexpr int kStress = 5;         // xx yy xy yz zx per point
constexpr int kModes = 5;          // hourglass: membrane x, y; warping; bending x, y
constexpr int kMaxPoints = 10;     // through-thickness points (NIP 1-10)
// Below this many elements a parallel region costs more than the time-step loop.
constexpr size_t kParallelElements = 20000;

enum class HourglassForm : uint8_t { Viscous, Stiffness };

class ShellBtBlock final : public ElementBlock {
 public:
  ShellBtBlock(const BlockInput& in, const ShellHourglassCoefficients& hg);

  std::string formulation() const override { return formulation_; }
  int64_t part_id() const override { return part_id_; }
  size_t size() const override { return ids_.size(); }
  int nodes_per_element() const override { return kNodes; }
  const uint32_t* connectivity() const override { return conn_.data(); }
  bool has_rotations() const override { return true; }
  int64_t element_id(size_t i) const override { return ids_[i]; }

  void add_lumped_mass(const double* x0, double* mass, double* rotary_inertia) const override;
  double rotary_inertia_factor(double thickness, double area, double length) const;
  void stable_time_steps(const NodalState& s, double* dt) const override;
  void forces(const NodalState& s, double dt, size_t begin, size_t end, double* fe, BlockEnergy& energy) override;
  const std::vector<uint8_t>& eroded() const override { return eroded_; }
  int stress_points() const override { return nip_; }
  double set_initial_stress(size_t i, int point, const double global_stress[6], double plastic_strain,
                            const double* x0) override;
  bool point_state(size_t i, int point, const NodalState& s, RestartPoint& out) const override;
  int extra_history_values() const override { return std::max(0, history_size_ - 1); }
  bool viscous_hourglass() const override { return hourglass_form_ == HourglassForm::Viscous && any_hourglass_; }
  size_t bytes() const override;

 private:
  bool triangle(size_t i) const { return conn_[4 * i + 2] == conn_[4 * i + 3]; }
  // Whether every point of an element (its history rows from `history`) has failed.
  bool all_points_failed(const double* history) const {
    for (int k = 0; k < nip_; ++k)
      if (!material_->failed(history + k * history_size_)) return false;
    return true;
  }
  void gather(const double* field, size_t i, double out[4][3]) const {
    for (int n = 0; n < kNodes; ++n) {
      const double* p = field + 3 * size_t(conn_[4 * i + n]);
      out[n][0] = p[0];
      out[n][1] = p[1];
      out[n][2] = p[2];
    }
  }

  int64_t part_id_ = 0;
  std::string formulation_;
  std::shared_ptr<const Material> material_;
  std::vector<int64_t> ids_;
  std::vector<uint32_t> conn_;     // 4 node rows per element (node 4 = node 3 for triangles)
  std::vector<double> thickness_;  // current thickness, 1 per element
  std::vector<double> stress_;     // kStress per point, nip points per element
  std::vector<double> history_;    // history_size per point
  // kModes generalised hourglass forces per element: the stiffness form's
  // state, and the viscous form's last forces (its work is booked with the
  // midpoint of last and current force, as the stresses' is).
  std::vector<double> hourglass_;
  std::vector<uint8_t> eroded_;
  shell::ThicknessRule rule_;
  int nip_ = 2, history_size_ = 0;
  double shear_factor_ = 5.0 / 6.0, marea_ = 0;
  double youngs_ = 0, poisson_ = 0, density_ = 0, shear_modulus_ = 0, wave_speed_ = 0;
  double inv_wave_speed_ = 0;            // 1 / wave_speed_ (the loops multiply)
  shell::HourglassModuli hourglass_moduli_;
  // Hourglass coefficient of each mode: QM (membrane x, y), QW (warping),
  // QB (bending x, y); any_hourglass_ when one of them is positive.
  double coefficient_[kModes] = {0, 0, 0, 0, 0};
  bool any_hourglass_ = false;
  bool thickness_update_ = false;
  bool erodible_ = false;  // the material has a failure rule and history to keep it in
  HourglassForm hourglass_form_ = HourglassForm::Viscous;
};

std::string describe(const BlockInput& in, size_t triangles, bool ihq8_as_4, bool viscous) {
  std::string s = in.elform == 16 ? "Belytschko-Tsay shell (ELFORM 2, substituted for ELFORM 16)"
                                  : "Belytschko-Tsay shell (ELFORM 2)";
  if (triangles > 0)
    s += ", " + std::to_string(triangles) + " triangles run as degenerate quads (node 3 = node 4)";
  if (ihq8_as_4) s += ", IHQ 8 run as IHQ 4 (no warping stiffness)";
  if (viscous)
    s += ", IHQ " + std::to_string(std::max(in.hourglass_type, 1)) + " as rigkit's viscous hourglass";
  return s;
}

// Collapsed: no positive area in its own plane (nodes on a line or a point,
// or folded over). Its forces and its time step would be meaningless.
[[noreturn]] void collapsed(int64_t part, int64_t element) {
  throw std::runtime_error("shell element " + std::to_string(element) + " of part " + std::to_string(part) +
                           " has collapsed (zero or negative area)");
}

ShellBtBlock::ShellBtBlock(const BlockInput& in, const ShellHourglassCoefficients& hg)
    : part_id_(in.part_id), material_(in.material), ids_(in.element_id), shear_factor_(in.shear_factor),
      marea_(in.marea), thickness_update_(in.thickness_update) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("part " + std::to_string(in.part_id) + ": " + what);
  };
  if (in.elform != 2 && in.elform != 16 && in.elform != 0)
    fail("the Belytschko-Tsay block runs ELFORM 2 (and 16 as 2), not ELFORM " + std::to_string(in.elform));
  if (!material_) fail("shell part without a material");
  if (material_->is_rigid()) fail("rigid material given to a deformable shell block");
  if (in.nodes_per_element != 3 && in.nodes_per_element != 4) fail("shells need 3 or 4 nodes per element");
  const size_t n = in.element_id.size();
  if (in.conn.size() != n * size_t(in.nodes_per_element)) fail("connectivity size does not match element count");
  if (in.thickness.size() != 4 * n) fail("shells need 4 thicknesses per element");
  if (!(in.shear_factor > 0)) fail("shear factor must be positive");

  const int ihq = in.hourglass_type == 0 ? 1 : in.hourglass_type;
  bool ihq8_as_4 = false;
  if (ihq >= 1 && ihq <= 3) {
    hourglass_form_ = HourglassForm::Viscous;  // LS-DYNA: types 1-3 are the same viscous form for shells
  } else if (ihq == 4 || ihq == 5) {
    hourglass_form_ = HourglassForm::Stiffness;  // types 4-5 are the same stiffness form for shells
  } else if (ihq == 8 && in.elform == 16) {
    hourglass_form_ = HourglassForm::Stiffness;  // ELFORM 16's warping-stiffness type, on the substitute
    ihq8_as_4 = true;
  } else {
    fail("hourglass type IHQ " + std::to_string(ihq) + " is not supported for Belytschko-Tsay shells");
  }
  const double qm = in.hourglass_coefficient;
  const double qb = hg.bending < 0 ? qm : hg.bending;  // LS-DYNA: QB and QW default to QM
  const double qw = hg.warping < 0 ? qm : hg.warping;
  if (qm < 0) fail("negative hourglass coefficient");
  const double coefficients[kModes] = {qm, qm, qw, qb, qb};
  std::copy(coefficients, coefficients + kModes, coefficient_);
  any_hourglass_ = qm > 0 || qb > 0 || qw > 0;

  nip_ = in.nip <= 0 ? 2 : in.nip;  // NIP 0 means the default 2
  rule_ = shell::gauss_thickness_rule(nip_);
  history_size_ = std::max(0, material_->history_size());
  erodible_ = history_size_ > 0 && material_->can_fail();

  const ElasticConstants el = material_->elastic();
  youngs_ = el.youngs;
  poisson_ = el.poisson;
  density_ = el.density;
  shear_modulus_ = el.shear();
  if (!(youngs_ > 0) || !(density_ > 0)) fail("material needs positive density and Young's modulus");
  wave_speed_ = shell::plate_wave_speed(youngs_, poisson_, density_);
  inv_wave_speed_ = 1 / wave_speed_;
  hourglass_moduli_ = shell::HourglassModuli(youngs_, shear_modulus_, shear_factor_);

  conn_.resize(4 * n);
  size_t triangles = 0;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t* c = in.conn.data() + i * size_t(in.nodes_per_element);
    conn_[4 * i + 0] = c[0];
    conn_[4 * i + 1] = c[1];
    conn_[4 * i + 2] = c[2];
    conn_[4 * i + 3] = in.nodes_per_element == 4 ? c[3] : c[2];
    if (triangle(i)) ++triangles;
  }
  formulation_ = describe(in, triangles, ihq8_as_4, hourglass_form_ == HourglassForm::Viscous && any_hourglass_);
  if (qb != qm || qw != qm) {  // name the separate terms, so a run report shows they were read
    char text[96];
    std::snprintf(text, sizeof text, ", hourglass QM %g QB %g QW %g", qm, qb, qw);
    formulation_ += text;
  }

  // ELFORM 2 carries one thickness per element: the mean of the nodal ones.
  thickness_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double* t = in.thickness.data() + 4 * i;
    const double mean = triangle(i) ? (t[0] + t[1] + t[2]) / 3 : 0.25 * (t[0] + t[1] + t[2] + t[3]);
    if (!(mean > 0)) fail("element " + std::to_string(ids_[i]) + " has no positive thickness");
    thickness_[i] = mean;
  }
  stress_.assign(n * size_t(nip_) * kStress, 0.0);
  history_.assign(n * size_t(nip_) * size_t(history_size_), 0.0);
  hourglass_.assign(n * kModes, 0.0);
  eroded_.assign(n, 0);
}

// Mass: (rho t + MAREA) A, in equal shares to the distinct nodes (4 for a
// quad, 3 for a degenerate quad, so node 3 is not counted twice).
// Rotary inertia (isotropic, per node): m_node * alpha with
//   alpha = max((t^2 + A) / 12, L^2 / (4 (2 g^2 / (k (1 - nu)) - 1))),
// L the element's time-step length, k the shear factor, g = 0.9. The first
// term is the through-thickness t^2/12 plus an in-plane A/12; the second
// keeps the fastest rotational mode below the membrane one. That mode of a
// one-point element is transverse shear with the nodes' rotations in phase
// and the deflection out of phase: omega^2 = k G / rho (4 / L^2 + 1 / alpha),
// which must stay under g^2 times the step's 4 c^2 / L^2 (c the plate wave
// speed). With A/12 alone a nu = 0 plate went unstable at TSSFAC 0.9
// (omega 1.29 times the membrane's); steel (nu = 0.3) was 1.08 times.
// rigkit's rule, in the spirit of LS-DYNA's scaling of shell rotary inertia.
double ShellBtBlock::rotary_inertia_factor(double thickness, double area, double length) const {
  constexpr double g = 0.9;
  const double through = (thickness * thickness + area) / 12;
  const double room = 2 * g * g / (shear_factor_ * (1 - poisson_)) - 1;
  // room <= 0: transverse shear alone outruns the membrane (a shear factor
  // far above 1); no rotary inertia can fix that, the time step must.
  if (!(room > 0)) return through;
  return std::max(through, length * length / (4 * room));
}

void ShellBtBlock::add_lumped_mass(const double* x0, double* mass, double* rotary_inertia) const {
  for (size_t i = 0; i < size(); ++i) {
    double x[4][3];
    gather(x0, i, x);
    Frame f;
    if (!shell::make_frame(x, f)) continue;
    const double t = thickness_[i];
    const double total = (density_ * t + marea_) * f.area;
    const int distinct = triangle(i) ? 3 : 4;
    const double share = total / distinct;
    const double inertia = share * rotary_inertia_factor(t, f.area, shell::characteristic_length(x, triangle(i)));
    for (int n = 0; n < distinct; ++n) {
      const uint32_t row = conn_[4 * i + n];
      mass[row] += share;
      if (rotary_inertia) rotary_inertia[row] += inertia;
    }
  }
}

// Every cycle, so across the threads for a large block (it is called
// outside the force loop's parallel region). A collapsed element is named
// after the loop (exceptions must not leave a parallel region): the first
// one in element order, as a serial loop would.
void ShellBtBlock::stable_time_steps(const NodalState& s, double* dt) const {
  const long long n = (long long)size();
  long long first_collapsed = n;
#pragma omp parallel for schedule(static) reduction(min : first_collapsed) if (size() >= kParallelElements)
  for (long long e = 0; e < n; ++e) {
    const size_t i = size_t(e);
    if (eroded_[i]) {
      dt[i] = std::numeric_limits<double>::infinity();
      continue;
    }
    double x[4][3];
    gather(s.x, i, x);
    const double length = shell::characteristic_length(x, triangle(i));
    if (!(length > 0)) first_collapsed = std::min(first_collapsed, e);
    dt[i] = length / wave_speed_;
  }
  if (first_collapsed < n) collapsed(part_id_, ids_[size_t(first_collapsed)]);
}

// Kinematics and forces are written with sums over the nodes taken in the
// global frame and projected once on the local axes: the same quantities as
// transforming every nodal velocity to the local frame first, in fewer
// operations.
void ShellBtBlock::forces(const NodalState& s, double dt, size_t begin, size_t end, double* fe,
                          BlockEnergy& energy) {
  const double kappa = shear_factor_;
  const bool stiffness_form = hourglass_form_ == HourglassForm::Stiffness;
  double internal_work = 0, hourglass_work = 0;
  PointInput pin;
  pin.dt = dt;
  using shell::dot3;

  for (size_t i = begin; i < end; ++i) {
    double* out = fe + i * kDofs;
    double x[4][3], vg[4][3], wg[4][3];
    Frame f;
    if (eroded_[i]) {
      std::fill(out, out + kDofs, 0.0);
      continue;
    }
    gather(s.x, i, x);
    if (!shell::make_frame(x, f)) collapsed(part_id_, ids_[i]);
    gather(s.v, i, vg);
    if (s.omega) {
      gather(s.omega, i, wg);
    } else {
      std::fill(&wg[0][0], &wg[0][0] + 12, 0.0);
    }
    const double* e1 = f.e[0];
    const double* e2 = f.e[1];
    const double* e3 = f.e[2];
    double gamma[4] = {0, 0, 0, 0};
    if (any_hourglass_) shell::hourglass_gamma(f, gamma);

    // Global sums: B1.v, B2.v, B1.omega, B2.omega, mean omega, gamma.v, gamma.omega.
    // The one-point derivatives are opposite at opposite nodes (B_3 = -B_1,
    // B_4 = -B_2), so the B sums take differences of opposite nodes: half
    // the products.
    double b1v[3], b2v[3], b1w[3], b2w[3];
    double wm[3] = {0, 0, 0}, gv[3] = {0, 0, 0}, gw[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      const double v13 = vg[0][c] - vg[2][c], v24 = vg[1][c] - vg[3][c];
      const double w13 = wg[0][c] - wg[2][c], w24 = wg[1][c] - wg[3][c];
      b1v[c] = f.b1[0] * v13 + f.b1[1] * v24;
      b2v[c] = f.b2[0] * v13 + f.b2[1] * v24;
      b1w[c] = f.b1[0] * w13 + f.b1[1] * w24;
      b2w[c] = f.b2[0] * w13 + f.b2[1] * w24;
    }
    for (int n = 0; n < kNodes; ++n)
      for (int c = 0; c < 3; ++c) {
        wm[c] += 0.25 * wg[n][c];
        gv[c] += gamma[n] * vg[n][c];
        gw[c] += gamma[n] * wg[n][c];
      }

    // Local velocity v^m - z e3 x omega: strain rate at z is membrane + z *
    // curvature; transverse shear from w and the mean rotation.
    const double dm[3] = {dot3(e1, b1v), dot3(e2, b2v), dot3(e1, b2v) + dot3(e2, b1v)};
    const double curv[3] = {dot3(e2, b1w), -dot3(e1, b2w), dot3(e2, b2w) - dot3(e1, b1w)};
    const double gzx = dot3(e3, b1v) + dot3(e2, wm);
    const double gyz = dot3(e3, b2v) - dot3(e1, wm);

    const double t = thickness_[i];
    pin.characteristic_length = std::sqrt(f.area);
    double resultant_n[3] = {0, 0, 0}, resultant_m[3] = {0, 0, 0}, q_yz = 0, q_zx = 0;
    double work = 0, thickness_strain = 0;
    // The element's points go to the material in one call (it may overlap
    // their updates); increments and the stresses before it are kept here.
    double deps_all[kMaxPoints][kStress], old_all[kMaxPoints][kStress], zz[kMaxPoints];
    double* sig_all = stress_.data() + i * size_t(nip_) * kStress;
    double* hist_all = history_.data() + i * size_t(nip_) * size_t(history_size_);
    for (int k = 0; k < nip_; ++k) {
      const double z = 0.5 * t * rule_.zeta[k];
      double* deps = deps_all[k];
      deps[0] = (dm[0] + z * curv[0]) * dt;
      deps[1] = (dm[1] + z * curv[1]) * dt;
      deps[2] = (dm[2] + z * curv[2]) * dt;
      deps[3] = gyz * dt;
      deps[4] = gzx * dt;
      std::copy(sig_all + k * kStress, sig_all + (k + 1) * kStress, old_all[k]);
    }
    material_->update_plane_stress_points(nip_, &deps_all[0][0], sig_all, hist_all, pin, zz);
    for (int k = 0; k < nip_; ++k) {
      const double z = 0.5 * t * rule_.zeta[k];
      const double wz = 0.5 * t * rule_.weight[k];  // dz of this point
      const double* deps = deps_all[k];
      const double* old = old_all[k];
      const double* sig = sig_all + k * kStress;
      thickness_strain += 0.5 * rule_.weight[k] * zz[k];
      // Midpoint rule for the work; the shear factor scales transverse shear.
      work += 0.5 * wz *
              ((old[0] + sig[0]) * deps[0] + (old[1] + sig[1]) * deps[1] + (old[2] + sig[2]) * deps[2] +
               kappa * ((old[3] + sig[3]) * deps[3] + (old[4] + sig[4]) * deps[4]));
      for (int a = 0; a < 3; ++a) {
        resultant_n[a] += sig[a] * wz;
        resultant_m[a] += sig[a] * z * wz;
      }
      q_yz += kappa * sig[3] * wz;
      q_zx += kappa * sig[4] * wz;
    }
    if (erodible_ && all_points_failed(hist_all)) {
      eroded_[i] = 1;  // every point failed: the element is deleted and exerts nothing
      std::fill(out, out + kDofs, 0.0);
      continue;
    }
    internal_work += work * f.area;
    if (thickness_update_) thickness_[i] = t * (1 + thickness_strain);  // *CONTROL_SHELL ISTUPD

    // Hourglass: rates of the five modes (membrane x, y; warping; bending x,
    // y), generalised forces q, work.
    double q[kModes] = {0, 0, 0, 0, 0};
    if (any_hourglass_) {
      const double rate[kModes] = {dot3(e1, gv), dot3(e2, gv), dot3(e3, gv), dot3(e1, gw), dot3(e2, gw)};
      const shell::HourglassStiffness ks = shell::hourglass_stiffness(f, hourglass_moduli_, t);
      const double k[kModes] = {coefficient_[0] * ks.membrane, coefficient_[1] * ks.membrane,
                                coefficient_[2] * ks.warping, coefficient_[3] * ks.bending,
                                coefficient_[4] * ks.bending};
      double* stored = hourglass_.data() + i * kModes;
      if (stiffness_form) {
        for (int m = 0; m < kModes; ++m) {
          const double before = stored[m];
          stored[m] += k[m] * rate[m] * dt;
          q[m] = stored[m];
          hourglass_work += 0.5 * (before + stored[m]) * rate[m] * dt;
        }
      } else {
        // Viscous form (rigkit's): the stiffness form's stiffness times the
        // element's wave transit time sqrt(A)/c, acting on the mode rates.
        // Work: midpoint of the last and this force times this rate, the
        // rule the stresses and the stiffness form use and the one central
        // differences balance against (1/2) m v(n-1/2) . v(n+1/2). Booking
        // q . rate alone over-counted it whenever the rate changes from step
        // to step (a lagged viscous force does less work than that): a
        // clamped strip stretching in its plane, whose Poisson contraction
        // feeds the membrane mode, "gained" 3 % of its energy in 1 ms.
        const double transit = std::sqrt(f.area) * inv_wave_speed_;
        for (int m = 0; m < kModes; ++m) {
          q[m] = k[m] * transit * rate[m];
          hourglass_work += 0.5 * (stored[m] + q[m]) * rate[m] * dt;
          stored[m] = q[m];
        }
      }
    }

    // Internal forces and moments from the power
    // A (N . d_m + M . curvature + Q . gamma_s) + q . hourglass rates, as
    // global vectors: node n gets B1_n p1 + B2_n p2 + gamma_n h (forces) and
    // B1_n r1 + B2_n r2 + r0 + gamma_n hb (moments). fe is minus that.
    const double a = f.area;
    double p1[3], p2[3], r1[3], r2[3], r0[3], h[3], hb[3];
    for (int c = 0; c < 3; ++c) {
      p1[c] = a * (resultant_n[0] * e1[c] + resultant_n[2] * e2[c] + q_zx * e3[c]);
      p2[c] = a * (resultant_n[2] * e1[c] + resultant_n[1] * e2[c] + q_yz * e3[c]);
      r1[c] = a * (resultant_m[0] * e2[c] - resultant_m[2] * e1[c]);
      r2[c] = a * (resultant_m[2] * e2[c] - resultant_m[1] * e1[c]);
      r0[c] = 0.25 * a * (q_zx * e2[c] - q_yz * e1[c]);
      h[c] = q[0] * e1[c] + q[1] * e2[c] + q[2] * e3[c];
      hb[c] = q[3] * e1[c] + q[4] * e2[c];
    }
    // With B_3 = -B_1 and B_4 = -B_2 node n + 2 takes node n's B terms
    // negated (the same numbers: negation is exact).
    for (int n = 0; n < 2; ++n) {
      const double b1 = f.b1[n], b2 = f.b2[n], g = gamma[n], g_opposite = gamma[n + 2];
      double* near = out + 6 * n;
      double* opposite = out + 6 * (n + 2);
      for (int c = 0; c < 3; ++c) {
        const double force = b1 * p1[c] + b2 * p2[c], moment = b1 * r1[c] + b2 * r2[c];
        near[c] = -(force + g * h[c]);
        near[3 + c] = -(moment + r0[c] + g * hb[c]);
        opposite[c] = -(g_opposite * h[c] - force);
        opposite[3 + c] = -(r0[c] - moment + g_opposite * hb[c]);
      }
    }
  }
  energy.internal += internal_work;
  energy.hourglass += hourglass_work;
}

// Stresses live in the co-rotational frame, so a global stress is turned
// into the frame of the initial geometry; point k sits at zeta_k of the
// Gauss rule. The through-thickness normal stress is dropped (plane stress).
double ShellBtBlock::set_initial_stress(size_t i, int point, const double global_stress[6], double plastic_strain,
                                        const double* x0) {
  if (i >= size() || point < 0 || point >= nip_)
    throw std::out_of_range("shell initial stress: no point " + std::to_string(point) + " in element " +
                            std::to_string(i));
  double x[4][3];
  gather(x0, i, x);
  Frame f;
  if (!shell::make_frame(x, f)) collapsed(part_id_, ids_[i]);
  const size_t p = i * size_t(nip_) + size_t(point);
  const double normal = shell::stress_in_frame(f, global_stress, stress_.data() + p * kStress);
  if (history_size_ > 0) history_[p * size_t(history_size_)] = plastic_strain;
  return std::abs(normal);
}

// The stored stress is in the co-rotational frame of the current geometry.
bool ShellBtBlock::point_state(size_t i, int point, const NodalState& s, RestartPoint& out) const {
  if (i >= size() || point < 0 || point >= nip_ || eroded_[i]) return false;
  double xi[4][3];
  gather(s.x, i, xi);
  Frame f;
  if (!shell::make_frame(xi, f)) return false;
  const size_t p = i * size_t(nip_) + size_t(point);
  shell::stress_to_global(f, stress_.data() + p * kStress, out.stress);
  out.plastic_strain = history_size_ > 0 ? history_[p * size_t(history_size_)] : 0;
  out.zeta = rule_.zeta[size_t(point)];
  return true;
}

size_t ShellBtBlock::bytes() const {
  const size_t n = std::max<size_t>(size(), 1);
  const size_t total = ids_.capacity() * sizeof(int64_t) + conn_.capacity() * sizeof(uint32_t) +
                       (thickness_.capacity() + stress_.capacity() + history_.capacity() + hourglass_.capacity()) *
                           sizeof(double) +
                       eroded_.capacity();
  return total / n;
}

}  // namespace

std::unique_ptr<ElementBlock> make_shell_bt_block(const BlockInput& in, const ShellHourglassCoefficients& hg) {
  return std::make_unique<ShellBtBlock>(in, hg);
}

std::unique_ptr<ElementBlock> make_shell_bt_block(const BlockInput& in) {
  return make_shell_bt_block(in, ShellHourglassCoefficients{});
}

}  // namespace rigkit::solver
