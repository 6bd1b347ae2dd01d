// The discrete element block: kinematics (deflection along the element, or
// the relative displacement / rotation of coincident nodes), the section's
// dynamic magnification and failure, and the law of discrete_law.hpp.
#include <fmt/format.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <tsl/robin_map.h>

#include "discrete/discrete.hpp"
#include "discrete/discrete_law.hpp"
#include "rigkit/core/records.hpp"

namespace rigkit::solver {

namespace {

using discrete::DiscreteLaw;
using discrete::LawHistory;

[[noreturn]] void fail(const Location& where, const std::string& code, const std::string& message) {
  throw DeckError({Diagnostic{Severity::Error, code, where, message}});
}

template <class Fn>
void each_record(const Deck& deck, std::string_view base, Fn&& fn) {
  for (KeywordRef ref : deck.keywords_in_order()) {
    const Keyword& kw = deck.keyword(ref);
    if (kw.kind != SegmentKind::Keyword || kw.verbatim() || kw.layout->base != base) continue;
    for (const Record& rec : records_of(deck, ref)) fn(rec);
  }
}

int64_t effective(const Deck& deck, const Record& rec, const char* field, const char* space) {
  const int64_t raw = rec.integer(field);
  return raw == 0 ? 0 : raw + deck.id_offset(rec.ref().file, deck.schema().space(space));
}

struct Section {
  bool rotational = false;  // DRO = 1
  double kd = 0, v0 = 0, fd = 0;
};

Section read_section(const Deck& deck, int64_t secid) {
  std::optional<Section> out;
  each_record(deck, "SECTION_DISCRETE", [&](const Record& rec) {
    if (out || effective(deck, rec, "secid", "section") != secid) return;
    Section s;
    const int64_t dro = rec.integer("dro");
    if (dro != 0 && dro != 1) fail(rec.where("dro"), "unsupported", fmt::format("DRO={} (only 0 and 1)", dro));
    s.rotational = dro == 1;
    s.kd = rec.real("kd");
    s.v0 = rec.real("v0");
    s.fd = rec.real("fd");
    for (const char* field : {"cl", "cdl", "tdl"})
      if (rec.real(field) != 0)
        fail(rec.where(field), "unsupported", fmt::format("{} (clearance / deflection limits) is not supported", field));
    if (s.kd != 0 && !(s.v0 > 0)) fail(rec.where("v0"), "bad-value", "KD needs a positive test velocity V0");
    out = s;
  });
  if (!out) fail({}, "dangling-reference", fmt::format("*SECTION_DISCRETE {} is not defined", secid));
  return *out;
}

struct ElementCard {
  double scale = 1, offset = 0;
  KeywordRef keyword;  // where the element's card is (restart decks edit its OFFSET)
  uint32_t first_card = 0;
};

// S and OFFSET of the block's elements, by effective element ID.
tsl::robin_map<int64_t, ElementCard> read_element_cards(const Deck& deck, int64_t part_id) {
  tsl::robin_map<int64_t, ElementCard> out;
  each_record(deck, "ELEMENT_DISCRETE", [&](const Record& rec) {
    if (effective(deck, rec, "pid", "part") != part_id) return;
    if (rec.integer("vid") != 0)
      fail(rec.where("vid"), "unsupported", "VID (*DEFINE_SD_ORIENTATION) is not supported: the force acts along the element");
    if (rec.integer("lcid") != 0 || rec.integer("lciddr") != 0)
      fail(rec.where("lcid"), "unsupported", "_LCO offset curves are not supported");
    ElementCard c;
    c.scale = rec.is_blank("s") ? 1.0 : rec.real("s");
    c.offset = rec.real("offset");
    c.keyword = rec.ref();
    c.first_card = rec.first_card();
    out[effective(deck, rec, "eid", "discrete")] = c;
  });
  return out;
}

int64_t part_material(const Deck& deck, int64_t part_id) {
  int64_t mid = 0;
  each_record(deck, "PART", [&](const Record& rec) {
    if (mid == 0 && rec.value("pid") && effective(deck, rec, "pid", "part") == part_id) mid = effective(deck, rec, "mid", "material");
  });
  return mid;
}

struct Element {
  double length0 = 0;  // initial length; 0 (coincident nodes): the relative motion in any direction counts
  double scale = 1, offset = 0;
  KeywordRef keyword;  // the element's *ELEMENT_DISCRETE card
  uint32_t first_card = 0;
  double deflection = 0, force = 0;
  std::array<double, 3> twist{};  // DRO = 1: integral of the relative angular velocity
  LawHistory history;
  bool started = false;  // length0 and the initial deflection taken from the first state seen
};

using V3 = std::array<double, 3>;
V3 load3(const double* a, uint32_t row) { return {a[3 * size_t(row)], a[3 * size_t(row) + 1], a[3 * size_t(row) + 2]}; }
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot3(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double len3(const V3& a) { return std::sqrt(dot3(a, a)); }

// Nodes closer than this fraction of their distance from the origin (or
// of one length unit) are coincident: round-off of equal coordinates.
constexpr double kCoincident = 1e-12;

class SpringDamperBlock final : public DiscreteBlock {
 public:
  SpringDamperBlock(const BlockInput& in, Section section, DiscreteLaw law, std::vector<Element> elements)
      : part_(in.part_id), ids_(in.element_id), conn_(in.conn), section_(section), law_(std::move(law)),
        elements_(std::move(elements)), eroded_(elements_.size(), 0) {}

  std::string formulation() const override {
    return fmt::format("discrete {} (*{})", section_.rotational ? "rotational spring/damper" : "spring/damper",
                       law_.keyword());
  }
  int64_t part_id() const override { return part_; }
  size_t size() const override { return elements_.size(); }
  int nodes_per_element() const override { return 2; }
  const uint32_t* connectivity() const override { return conn_.data(); }
  bool has_rotations() const override { return section_.rotational; }
  int64_t element_id(size_t i) const override { return ids_[i]; }
  const std::vector<uint8_t>& eroded() const override { return eroded_; }
  size_t bytes() const override { return sizeof(Element) + sizeof(int64_t) + 2 * sizeof(uint32_t) + 1; }

  // Massless elements: nothing to add; remember the arrays for the time step.
  void add_lumped_mass(const double* /*x0*/, double* mass, double* rotary_inertia) const override {
    if (!mass_) {
      mass_ = mass;
      rotary_ = rotary_inertia;
    }
  }
  void use_nodal_masses(const double* mass, const double* rotary_inertia) override {
    mass_ = mass;
    rotary_ = rotary_inertia;
  }
  void use_rigid_body_masses(const RigidBodies& bodies, const double* x, const std::vector<int32_t>& body_of_node,
                             const std::vector<int32_t>& ends_on_body) override {
    end_mass_.assign(2 * elements_.size(), -1.0);
    end_rotary_.assign(2 * elements_.size(), -1.0);
    // Each body's principal inertias (the ones that are not zero), once.
    struct Principal {
      Eigen::Vector3d lambda;
      Eigen::Matrix3d axes;
      double tiny = 0, smallest = std::numeric_limits<double>::infinity();
    };
    std::vector<std::optional<Principal>> principal(bodies.size());
    auto principal_of = [&](size_t b) -> const Principal& {
      if (!principal[b]) {
        const RigidBodyState& s = bodies.body(b);
        Eigen::Matrix3d j;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) j(r, c) = s.inertia[3 * r + c];
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(j);
        Principal p{solver.eigenvalues(), solver.eigenvectors()};
        p.tiny = 1e-12 * std::max(p.lambda.maxCoeff(), 0.0);
        for (int a = 0; a < 3; ++a)
          if (p.lambda(a) > p.tiny) p.smallest = std::min(p.smallest, p.lambda(a));
        principal[b] = p;
      }
      return *principal[b];
    };
    for (size_t i = 0; i < elements_.size(); ++i)
      for (int k = 0; k < 2; ++k) {
        const uint32_t row = conn_[2 * i + size_t(k)], other = conn_[2 * i + size_t(1 - k)];
        if (row >= body_of_node.size() || body_of_node[row] < 0) continue;
        const size_t b = size_t(body_of_node[row]);
        const RigidBodyState& s = bodies.body(b);
        const Principal& p = principal_of(b);
        const Eigen::Vector3d r(x[3 * size_t(row)] - s.cg[0], x[3 * size_t(row) + 1] - s.cg[1], x[3 * size_t(row) + 2] - s.cg[2]);
        Eigen::Vector3d n(x[3 * size_t(other)] - x[3 * size_t(row)], x[3 * size_t(other) + 1] - x[3 * size_t(row) + 1],
                          x[3 * size_t(other) + 2] - x[3 * size_t(row) + 2]);
        double mobility = 1 / s.mass;
        if (n.norm() > kCoincident * std::max(1.0, r.norm())) {
          const Eigen::Vector3d w = p.axes.transpose() * r.cross(n.normalized());
          for (int a = 0; a < 3; ++a)
            if (p.lambda(a) > p.tiny) mobility += w(a) * w(a) / p.lambda(a);
        } else if (std::isfinite(p.smallest)) {
          mobility += r.squaredNorm() / p.smallest;  // no axis: the direction the body gives most easily
        }
        const double share = double(std::max<int32_t>(1, ends_on_body[b]));
        end_mass_[2 * i + size_t(k)] = 1 / mobility / share;
        end_rotary_[2 * i + size_t(k)] = std::isfinite(p.smallest) ? p.smallest / share : 0.0;
      }
  }
  void use_fixed_nodes(const std::vector<uint8_t>& fixed_dofs) override { fixed_ = &fixed_dofs; }
  std::vector<MasslessEnd> massless_ends() const override {
    std::vector<MasslessEnd> out;
    for (size_t i = 0; i < elements_.size(); ++i)
      for (int k = 0; k < 2; ++k) {
        const uint32_t row = conn_[2 * i + size_t(k)];
        if (!(moving_mass(i, k) > 0)) out.push_back({ids_[i], row, section_.rotational});
      }
    return out;
  }

  // Two masses on a spring k: 2 sqrt(m1 m2 / ((m1 + m2) k)); on a damper c
  // the explicit update of the relative velocity is stable for
  // dt <= 2 m1 m2 / ((m1 + m2) c).
  void stable_time_steps(const NodalState& /*s*/, double* dt) const override {
    const double* m = section_.rotational ? rotary_ : mass_;
    const double k = law_.stiffness(), c = law_.damping();
    for (size_t i = 0; i < elements_.size(); ++i) {
      dt[i] = std::numeric_limits<double>::infinity();
      if (!m || eroded_[i]) continue;
      const double m1 = moving_mass(i, 0), m2 = moving_mass(i, 1);
      if (!(m1 + m2 > 0)) continue;
      if (std::isinf(m1) && std::isinf(m2)) continue;  // both ends held: nothing moves
      const double m_eff = std::isinf(m1) ? m2 : std::isinf(m2) ? m1 : m1 * m2 / (m1 + m2);
      const double s = std::abs(elements_[i].scale);
      if (k * s > 0) dt[i] = std::min(dt[i], 2 * std::sqrt(m_eff / (k * s)));
      if (c * s > 0) dt[i] = std::min(dt[i], 2 * m_eff / (c * s));
    }
  }

  void forces(const NodalState& s, double dt, size_t begin, size_t end, double* fe, BlockEnergy& energy) override {
    for (size_t i = begin; i < end; ++i) {
      double* f = fe + 12 * i;
      std::fill(f, f + 12, 0.0);
      if (eroded_[i]) continue;
      const uint32_t n1 = conn_[2 * i], n2 = conn_[2 * i + 1];
      Element& e = elements_[i];
      if (!e.started) start(e, s, n1, n2);
      V3 axis{}, relative_rate{};
      double deflection = 0, rate = 0;
      if (!section_.rotational) {
        const V3 u = sub(load3(s.x, n2), load3(s.x, n1));
        relative_rate = sub(load3(s.v, n2), load3(s.v, n1));
        const double length = len3(u);
        if (length > 0) axis = {u[0] / length, u[1] / length, u[2] / length};
        deflection = (e.length0 > 0 ? length - e.length0 : length) + e.offset;
      } else {
        relative_rate = sub(load3(s.omega, n2), load3(s.omega, n1));
        for (int k = 0; k < 3; ++k) e.twist[size_t(k)] += dt * relative_rate[size_t(k)];
        if (e.length0 > 0) {
          // APPROXIMATION: the twist about the element axis is the integral of
          // the relative angular velocity projected on the current axis
          // (exact for rotation about a fixed axis).
          const V3 u = sub(load3(s.x, n2), load3(s.x, n1));
          const double length = len3(u);
          if (length > 0) axis = {u[0] / length, u[1] / length, u[2] / length};
          deflection = dot3(e.twist, axis) + e.offset;
        } else {
          // Coincident nodes, no orientation: the relative rotation vector,
          // resisted in whatever direction it points.
          const double t = len3(e.twist);
          if (t > 0) axis = {e.twist[0] / t, e.twist[1] / t, e.twist[2] / t};
          deflection = t + e.offset;
        }
      }
      rate = dot3(relative_rate, axis);
      const double increment = deflection - e.deflection;
      double force = e.scale * law_.force(deflection, rate, increment, dt, e.history);
      if (section_.kd != 0) force *= 1 + section_.kd * std::log(std::max(1.0, std::abs(rate) / section_.v0));
      if ((section_.fd > 0 && deflection > section_.fd) || (section_.fd < 0 && deflection < section_.fd)) {
        eroded_[i] = 1;  // failure deflection FD passed: the element carries nothing from now on
        force = 0;
      }
      energy.internal += 0.5 * (e.force + force) * increment;
      e.deflection = deflection;
      e.force = force;
      // A damper between coincident nodes resists the whole relative velocity.
      V3 vec{force * axis[0], force * axis[1], force * axis[2]};
      if (law_.kind() == DiscreteLaw::Kind::Damper && e.length0 == 0 && !eroded_[i])
        for (int k = 0; k < 3; ++k) vec[size_t(k)] = e.scale * law_.damping() * relative_rate[size_t(k)];
      const int offset = section_.rotational ? 3 : 0;
      for (int k = 0; k < 3; ++k) {
        f[offset + k] = vec[size_t(k)];       // node 1 pulled towards node 2 by a tensile force
        f[6 + offset + k] = -vec[size_t(k)];  // node 2: equal and opposite
      }
    }
  }

  std::vector<Restart> restart_state() const override {
    std::vector<Restart> out;
    out.reserve(elements_.size());
    for (size_t i = 0; i < elements_.size(); ++i) {
      const Element& e = elements_[i];
      Restart r;
      r.element_id = ids_[i];
      r.keyword = e.keyword;
      r.first_card = e.first_card;
      r.offset = e.deflection;
      r.force = e.force;
      r.lost = lost_state(e, i);
      out.push_back(std::move(r));
    }
    return out;
  }

 private:
  // What OFFSET cannot give back of element e's state (empty: nothing).
  std::string lost_state(const Element& e, size_t i) const {
    if (eroded_[i]) return "failed (FD passed): the restart deck has it whole again";
    if (e.length0 == 0 && !section_.rotational && e.deflection != e.offset)
      return "coincident nodes at the start: its deflection had no sign, an offset along the new axis does";
    switch (law_.kind()) {
      case DiscreteLaw::Kind::GeneralNonlinear:
        if (e.history.on_branch || e.history.plastic != 0)
          return "*MAT_SPRING_GENERAL_NONLINEAR unloading branch or hardening";
        return {};
      case DiscreteLaw::Kind::Maxwell:
        // The restart starts with the relaxed force Ki d; h is what the
        // Maxwell branch still adds.
        if (std::abs(e.history.hereditary) > 1e-3 * std::max(std::abs(e.force), 1e-300))
          return fmt::format("*MAT_SPRING_MAXWELL branch not relaxed ({:.3g} of the force of {:.6g})",
                             e.history.hereditary / e.force, e.force);
        return {};
      default: return {};
    }
  }

  static void start(Element& e, const NodalState& s, uint32_t n1, uint32_t n2) {
    const V3 a = load3(s.x0, n1), b = load3(s.x0, n2);
    const double length = len3(sub(b, a));
    e.length0 = length > kCoincident * std::max({1.0, len3(a), len3(b)}) ? length : 0;
    e.deflection = e.offset;  // the state at t = 0: no motion yet, the offset only
    e.started = true;
  }

  // The mass (rotary inertia for DRO = 1) that moves end k of element i:
  // its body's share for a rigid-body slave, else the node's own; infinite
  // for a node held in every DOF the element loads.
  double moving_mass(size_t i, int k) const {
    const uint32_t row = conn_[2 * i + size_t(k)];
    const uint8_t held = section_.rotational ? 0x38 : 0x07;
    if (fixed_ && row < fixed_->size() && ((*fixed_)[row] & held) == held) return std::numeric_limits<double>::infinity();
    const auto& body = section_.rotational ? end_rotary_ : end_mass_;
    if (!body.empty() && body[2 * i + size_t(k)] >= 0) return body[2 * i + size_t(k)];
    const double* m = section_.rotational ? rotary_ : mass_;
    return m ? m[row] : 0.0;
  }

  int64_t part_;
  const std::vector<uint8_t>* fixed_ = nullptr;  // per node: its fixed DOFs (bits 0-2 translations, 3-5 rotations); the constraints'
  std::vector<int64_t> ids_;
  std::vector<uint32_t> conn_;
  Section section_;
  DiscreteLaw law_;
  std::vector<Element> elements_;
  std::vector<uint8_t> eroded_;
  mutable const double* mass_ = nullptr;
  mutable const double* rotary_ = nullptr;
  std::vector<double> end_mass_, end_rotary_;  // per element end on a rigid body: its share of the body (-1: not on one)
};

}  // namespace

std::unique_ptr<ElementBlock> make_discrete_block(const BlockInput& in, const Deck& deck, int64_t effective_section_id,
                                                  const CurveTable& curves) {
  if (in.nodes_per_element != 2 || in.conn.size() != 2 * in.element_id.size())
    throw std::invalid_argument("discrete elements need two node rows per element");
  const Section section = read_section(deck, effective_section_id);
  const int64_t mid = in.material ? in.material->id() : part_material(deck, in.part_id);
  DiscreteLaw law = DiscreteLaw::read(deck, mid, curves, section.rotational);
  const auto cards = read_element_cards(deck, in.part_id);
  std::vector<Element> elements(in.element_id.size());
  for (size_t i = 0; i < elements.size(); ++i) {
    Element& e = elements[i];
    if (auto it = cards.find(in.element_id[i]); it != cards.end()) {
      e.scale = it->second.scale;
      e.offset = it->second.offset;
      e.keyword = it->second.keyword;
      e.first_card = it->second.first_card;
    }
    law.start(e.history);
  }
  auto block = std::make_unique<SpringDamperBlock>(in, section, std::move(law), std::move(elements));
  return block;
}

}  // namespace rigkit::solver
