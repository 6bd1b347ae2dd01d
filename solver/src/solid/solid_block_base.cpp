#include "solid/solid_block_base.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "solid/solid_point.hpp"

namespace rigkit::solver::solid {

SolidBlockBase::SolidBlockBase(const BlockInput& in, int points_per_element)
    : part_id_(in.part_id), elform_(in.elform), material_(in.material), ids_(in.element_id), conn_(in.conn),
      q1_(in.q1), q2_(in.q2), points_(points_per_element) {
  if (!material_) throw std::invalid_argument(fmt::format("part {}: solid block without a material", part_id_));
  if (material_->is_rigid())
    throw std::invalid_argument(fmt::format("part {}: {} is rigid; rigid parts are not element blocks", part_id_,
                                            material_->keyword()));
  if (in.nodes_per_element != 8 || conn_.size() != 8 * ids_.size())
    throw std::invalid_argument(fmt::format("part {}: solid blocks take 8 node rows per element ({} given for {} elements)",
                                            part_id_, conn_.size(), ids_.size()));
  const ElasticConstants ec = material_->elastic();
  if (!(ec.density > 0) || !(ec.youngs > 0))
    throw std::invalid_argument(fmt::format("part {}: material {} has no positive density and Young's modulus",
                                            part_id_, material_->id()));
  density_ = ec.density;
  wave_speed_ = ec.solid_wave_speed();
  nh_ = material_->history_size();
  const size_t n = ids_.size();
  tetrahedron_.resize(n);
  for (size_t e = 0; e < n; ++e) tetrahedron_[e] = distinct_nodes(&conn_[8 * e]) == 4;
  stress_.assign(n * size_t(points_) * 6, 0.0);
  history_.assign(n * size_t(points_) * size_t(nh_), 0.0);
  volumetric_rate_.assign(n, 0.0);
}

void SolidBlockBase::negative_volume(size_t e, double value, const char* what) const {
  throw std::runtime_error(fmt::format("negative volume in solid element {} of part {} ({} = {:.6g}, ELFORM {})",
                                       ids_[e], part_id_, what, value, elform_));
}

void SolidBlockBase::add_lumped_mass(const double* x0, double* mass, double* /*rotary_inertia*/) const {
  std::vector<double> v0(size());
  for (size_t e = 0; e < size(); ++e) {
    Nodes8 x;
    gather(x0, &conn_[8 * e], x);
    const double v = volume(x);
    if (!(v > 0)) negative_volume(e, v, "initial volume");
    v0[e] = v;
    for (int I = 0; I < 8; ++I) mass[conn_[8 * e + I]] += density_ * v / 8;
  }
  volume0_ = std::move(v0);
}

double SolidBlockBase::initial_volume(const double* x0, size_t e) const {
  if (e < volume0_.size()) return volume0_[e];
  Nodes8 x;
  gather(x0, &conn_[8 * e], x);
  return volume(x);
}

void SolidBlockBase::stable_time_steps(const NodalState& s, double* dt) const {
  for (size_t e = 0; e < size(); ++e) {
    Nodes8 x;
    gather(s.x, &conn_[8 * e], x);
    const double v = volume(x);
    if (!(v > 0)) negative_volume(e, v, "volume");
    const double length = characteristic_length(x, v, tetrahedron_[e] != 0);
    dt[e] = solid_time_step(length, wave_speed_, volumetric_rate_[e], q1_, q2_);
  }
}

double SolidBlockBase::set_initial_stress(size_t e, int point, const double global_stress[6], double plastic_strain,
                                          const double* /*x0*/) {
  if (e >= size() || point < 0 || point >= points_)
    throw std::out_of_range(fmt::format("solid initial stress: no point {} in element {}", point, e));
  std::copy(global_stress, global_stress + 6, stress_at(e, point));
  if (nh_ > 0) history_at(e, point)[0] = plastic_strain;
  return 0;
}

bool SolidBlockBase::point_state(size_t e, int point, const NodalState& /*s*/, RestartPoint& out) const {
  if (e >= size() || point < 0 || point >= points_) return false;
  if (const auto& gone = eroded(); !gone.empty() && gone[e]) return false;
  std::copy(stress(e, point), stress(e, point) + 6, out.stress);
  out.plastic_strain = nh_ > 0 ? history_[(e * size_t(points_) + size_t(point)) * size_t(nh_)] : 0;
  return true;
}

size_t SolidBlockBase::bytes() const {
  const size_t n = std::max<size_t>(size(), 1);
  return (ids_.size() * sizeof(int64_t) + conn_.size() * sizeof(uint32_t) + tetrahedron_.size() +
          (stress_.size() + history_.size() + volumetric_rate_.size()) * sizeof(double)) / n;
}

}  // namespace rigkit::solver::solid
