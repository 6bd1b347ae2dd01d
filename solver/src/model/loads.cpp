#include "model/loads.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <fmt/format.h>

#include "curve/curve_table.hpp"
#include "model/deck_records.hpp"
#include "model/parallel.hpp"

namespace rigkit::solver {

double CurveRef::at(double t) const { return curve ? value_factor * (*curve)(t / time_factor) : 0.0; }

CurveRef curve_ref(const Deck& /*deck*/, const CurveTable& curves, int64_t lcid, const Location& who, double mass_dim,
                   double length_dim, double time_dim) {
  CurveRef c;
  c.curve = &curves.at(lcid, who);
  const CurveUnits u = curves.units(lcid);
  c.time_factor = u.time;
  c.value_factor = std::pow(u.mass, mass_dim) * std::pow(u.length, length_dim) * std::pow(u.time, -time_dim);
  c.sidr = curves.sidr(lcid);
  return c;
}

Loads Loads::build(const Deck& deck, const Model& model, const SetIndex& sets, const CurveTable& curves) {
  Loads l;
  const size_t n = model.nodes.size();
  std::vector<Diagnostic> problems;
  for (const Record& r : records_with_base(deck, "LOAD_BODY")) {
    const std::string& opt = r.keyword().layout->options.at(0);
    Body b;
    b.dir = opt == "X" ? 0 : opt == "Y" ? 1 : 2;
    b.sf = r.real("sf", 1.0);
    try {
      b.transient = curve_ref(deck, curves, effective_id(deck, r, "lcid", "curve"), r.where("lcid"), 0, 1, 2);
      if (const int64_t dr = effective_id(deck, r, "lciddr", "curve"); dr != 0) {
        b.relaxation = curve_ref(deck, curves, dr, r.where("lciddr"), 0, 1, 2);
        b.relaxation.sidr = 1;  // LCIDDR is the relaxation curve whatever its own SIDR says
        if (b.transient.sidr == 2) b.transient.sidr = 0;
      }
    } catch (const DeckError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
      continue;
    }
    l.body_.push_back(b);
  }
  // *LOAD_BODY_PARTS limits every body load to the parts of its set.
  l.body_nodes_.assign(n, 1);
  auto parts_cards = records_with_base(deck, "LOAD_BODY_PARTS");
  if (!parts_cards.empty()) {
    l.body_nodes_.assign(n, 0);
    for (const Record& r : parts_cards) {
      const int64_t psid = effective_id(deck, r, "psid", "set_part");
      const auto* members = sets.part_set(psid);
      if (!members) {
        problems.push_back({Severity::Error, "dangling-reference", r.where("psid"), fmt::format("part set {} is not defined", psid)});
        continue;
      }
      for (size_t i = 0; i < n; ++i)
        for (int64_t pid : model.node_parts[i])
          if (std::binary_search(members->begin(), members->end(), pid)) l.body_nodes_[i] = 1;
    }
  }
  for (const Record& r : records_with_base(deck, "LOAD_NODE")) {
    std::vector<int64_t> ids;
    const bool set = has_option(r.keyword(), "SET");
    if (set) {
      const int64_t sid = effective_id(deck, r, "nsid", "set_node");
      if (const auto* m = sets.node_set(sid)) ids = *m;
      else problems.push_back({Severity::Error, "dangling-reference", r.where("nsid"), fmt::format("node set {} is not defined", sid)});
    } else {
      ids.push_back(effective_id(deck, r, "nid", "node"));
    }
    NodeLoad nl;
    nl.dir = int(r.integer("dof", 1)) - 1;
    nl.sf = r.real("sf", 1.0);
    try {
      nl.curve = curve_ref(deck, curves, effective_id(deck, r, "lcid", "curve"), r.where("lcid"), 1, 1, 2);
    } catch (const DeckError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
      continue;
    }
    for (int64_t id : ids) {
      auto row = model.resolved.nodes.find(id);
      if (!row && set) continue;  // set IDs without a node: gaps of a _GENERATE range
      if (!row) {
        problems.push_back({Severity::Error, "dangling-reference", r.where(set ? "nsid" : "nid"), fmt::format("node {} is not defined", id)});
        continue;
      }
      nl.node = *row;
      l.node_.push_back(nl);
    }
  }
  if (!problems.empty()) throw DeckError(std::move(problems));
  return l;
}

// The acceleration body load b gives in `phase` at t; nullopt when it does not act then.
std::optional<double> Loads::body_value(const Body& b, Phase phase, double t) const {
  if (phase == Phase::Relaxation && b.relaxation.curve) return b.sf * b.relaxation.at(t);
  if (b.transient.acts_in(phase)) return b.sf * b.transient.at(t);
  if (phase == Phase::Relaxation && ramp_ > 0)  // brought in from 0 to its transient value at t = 0
    return b.sf * b.transient.at(0) * std::min(1.0, t / ramp_);
  return std::nullopt;
}

void Loads::body_acceleration(Phase phase, double t, double a[3]) const {
  a[0] = a[1] = a[2] = 0;
  for (const Body& b : body_)
    if (const auto v = body_value(b, phase, t)) a[b.dir] += *v;
}

bool Loads::any_in_relaxation() const {
  for (const Body& b : body_)
    if (body_value(b, Phase::Relaxation, 0).has_value()) return true;
  for (const NodeLoad& nl : node_)
    if (nl.curve.acts_in(Phase::Relaxation)) return true;
  return false;
}

bool Loads::ramped_in_relaxation() const {
  for (const Body& b : body_)
    if (!b.relaxation.curve && !b.transient.acts_in(Phase::Relaxation) && ramp_ > 0) return true;
  return false;
}

void Loads::add(Phase phase, double t, const NodalArrays& nodes, double* f) const {
  const long long n = (long long)nodes.size();
  for (const Body& b : body_) {
    const std::optional<double> value = body_value(b, phase, t);
    // A base acceleration: the inertial force points against it (gravity is
    // LOAD_BODY_Z with +g). The physical mass is loaded, not the mass DT2MS added.
    const double acc = value.value_or(0);
    if (acc == 0) continue;
    const uint8_t* rigid = rigid_slave_.empty() ? nullptr : rigid_slave_.data();
    const double* tied = tied_in_.empty() ? nullptr : tied_in_.data();
#pragma omp parallel for schedule(static) if (size_t(n) >= kParallelNodes)
    for (long long i = 0; i < n; ++i)
      if (body_nodes_[size_t(i)] && !(rigid && rigid[i]))
        f[3 * i + b.dir] -= (nodes.mass[size_t(i)] - nodes.added_mass[size_t(i)] - (tied ? tied[i] : 0.0)) * acc;
  }
  for (const NodeLoad& nl : node_)
    if (nl.curve.acts_in(phase)) f[3 * size_t(nl.node) + size_t(nl.dir)] += nl.sf * nl.curve.at(t);
}

}  // namespace rigkit::solver
