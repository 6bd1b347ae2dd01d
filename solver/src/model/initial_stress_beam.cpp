#include "model/initial_stress_beam.hpp"

#include <fmt/format.h>
#include <tsl/robin_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "beam/beam_corotation.hpp"
#include "beam/beam_cross_section.hpp"
#include "beam/beam_initial_state.hpp"
#include "beam/beam_section.hpp"
#include "model/block_factory.hpp"
#include "model/deck_records.hpp"
#include "model/initial_stress_layout.hpp"
#include "model/model.hpp"
#include "rigkit/core/records.hpp"

namespace rigkit::solver {

namespace {

// The seven values of a card, by the schema's names (the integrated beam's
// meaning; a resultant beam's F11 T11 M12 M13 M22 M23 PARM sit in the same
// positions), and the resultant names for messages.
constexpr const char* kFields[7] = {"sig11", "sig22", "sig33", "sig12", "sig23", "sig31", "eps"};
constexpr const char* kResultantNames[7] = {"F11", "T11", "M12", "M13", "M22", "M23", "PARM"};

enum class Form { Integrated, Resultant, Truss };

struct BeamStress {
  int64_t element_id = 0, part_id = 0;
  Form form = Form::Integrated;
  bool local = false;
  // Per card, in main-file units: stresses (or force, torque, moments) and EPS (or PARM).
  std::vector<std::array<double, 7>> cards;
};

struct Reading {
  std::vector<BeamStress> elements;
  std::vector<Diagnostic> refused;
};

// Header fields that select a layout the schema does not describe.
constexpr LayoutField kLayout[] = {
    {"large", "the large format (LARGE = 1)"},
    {"nhisv", "history variables (NHISV > 0)"},
    {"naxes", "local axes cards (NAXES > 0)"},
};

class Reader {
 public:
  Reader(const Deck& deck, const ResolvedModel& model) : deck_(deck), model_(model) {
    const ResolvedElements& beams = model.elements(TableKind::Beam);
    for (uint32_t row = 0; row < beams.size(); ++row) rows_.emplace(beams.id[row], row);
  }

  Reading read() {
    std::vector<KeywordRef> abandoned;  // blocks whose cards can no longer be trusted
    tsl::robin_map<int64_t, Location> seen;
    for (const Record& r : records_with_base(deck_, "INITIAL_STRESS_BEAM")) {
      if (std::find(abandoned.begin(), abandoned.end(), r.ref()) != abandoned.end()) continue;
      if (!layout_supported(r)) {
        abandoned.push_back(r.ref());
        continue;
      }
      BeamStress e;
      if (!read_record(r, e)) continue;
      if (auto it = seen.find(e.element_id); it != seen.end()) {
        refuse(r.where("eid"), fmt::format("beam element {} has initial stresses twice (also at {}:{})", e.element_id,
                                           it->second.file, it->second.line));
        continue;
      }
      seen.emplace(e.element_id, r.where("eid"));
      out_.elements.push_back(std::move(e));
    }
    return std::move(out_);
  }

 private:
  void refuse(Location where, std::string message) {
    out_.refused.push_back(Diagnostic{Severity::Error, "unsupported", std::move(where), std::move(message)});
  }

  // The first field that selects another layout refuses the record and the
  // rest of its block (the reader split it by the layout it knows).
  bool layout_supported(const Record& r) {
    if (auto d = unreadable_initial_stress(r, model_, kLayout, "LARGE = 0, no history variables and no axes cards")) {
      out_.refused.push_back(std::move(*d));
      return false;
    }
    return true;
  }

  const BeamSection* section(int64_t id) {
    if (auto it = sections_.find(id); it != sections_.end()) return &it->second;
    try {
      return &sections_.emplace(id, beam_section_from_deck(deck_, id)).first->second;
    } catch (const std::invalid_argument&) {
      return nullptr;  // the part check names the missing section
    }
  }

  // The element, its part and formulation, and its cards; false (with a
  // refusal, or silently when the part check refuses the part).
  bool read_record(const Record& r, BeamStress& e) {
    e.element_id = effective_id(deck_, r, "eid", "beam");
    const auto row = rows_.find(e.element_id);
    if (row == rows_.end()) {
      refuse(r.where("eid"), fmt::format("beam element {} is not defined (no *ELEMENT_BEAM has it)", e.element_id));
      return false;
    }
    e.part_id = model_.elements(TableKind::Beam).pid[row->second];
    const ResolvedPart* part = model_.part(e.part_id);
    const ResolvedSection* rs = part ? model_.section(part->section_id) : nullptr;
    const ResolvedMaterial* material = part ? model_.material(part->material_id) : nullptr;
    if (!rs || !material || rs->kind != SectionKind::Beam) return false;  // the part check
    if (is_rigid_material(*material)) {
      refuse(r.where("eid"), fmt::format("beam element {} belongs to part {} of *MAT_RIGID, which carries no stress",
                                         e.element_id, e.part_id));
      return false;
    }
    const BeamSection* s = section(rs->id);
    if (!s) return false;
    const int64_t local = r.integer("local", 0);
    if (local != 0 && local != 1) {
      refuse(r.where("local"), fmt::format("beam element {}: LOCAL {} is not 0 (global axes) or 1 (the beam's axes)",
                                           e.element_id, local));
      return false;
    }
    e.local = local == 1;
    switch (s->elform) {
      case 1: e.form = Form::Integrated; break;
      case 2: e.form = Form::Resultant; break;
      case 3: e.form = Form::Truss; break;
      default: return false;  // the part check names the formulation
    }
    if (!points_match(r, *s, e)) return false;
    read_cards(r, e);
    const int64_t npts = r.integer("npts", 0);
    if (int64_t(e.cards.size()) != npts) {
      refuse(r.where("npts"), fmt::format("beam element {}: {} stress cards follow, NPTS = {} expected", e.element_id,
                                          e.cards.size(), npts));
      return false;
    }
    return e.form != Form::Resultant || moments_zero(r, e);
  }

  // RULE and NPTS against what the element has: an integrated beam's
  // section rule (RULE = QR, the n x n Gauss rule of a rectangle) and its
  // points (n^2 cards, or 1 for all points); one card for trusses and
  // resultant beams, which have no cross-section rule to match.
  bool points_match(const Record& r, const BeamSection& s, const BeamStress& e) {
    const int64_t npts = r.integer("npts", 0);
    if (e.form == Form::Resultant && npts != 1) {
      refuse(r.where("npts"), fmt::format("beam element {}: NPTS {} for a Belytschko-Schwer resultant beam (ELFORM 2, "
                                          "section {}), which takes one card of resultants (NPTS 1)",
                                          e.element_id, npts, s.id));
      return false;
    }
    if (e.form == Form::Truss && npts != 1) {
      refuse(r.where("npts"), fmt::format("beam element {}: NPTS {} for a truss (ELFORM 3, section {}), which has one "
                                          "axial stress (NPTS 1)", e.element_id, npts, s.id));
      return false;
    }
    if (e.form != Form::Integrated) return true;
    size_t points = 0;
    try {
      points = beam::integrate_section(s).points.size();
    } catch (const std::invalid_argument&) {
      return false;  // the block refuses the section itself
    }
    const int rule = s.quadrature == 0 ? 2 : s.quadrature;
    const int64_t given = r.integer("rule", 2);
    if (given != rule) {
      refuse(r.where("rule"), fmt::format("beam element {}: RULE {} does not match the cross-section rule of section {} "
                                          "(QR {}{})", e.element_id, given, s.id, rule,
                                          s.cst == 0 ? fmt::format(": {0} x {0} Gauss points", rule) : ""));
      return false;
    }
    // A tube's points are rigkit's own layout: one card for all of them, or
    // one per point in rigkit's order (what rigkit gravity-init writes).
    if (s.cst != 0 && npts != 1 && npts != int64_t(points)) {
      refuse(r.where("npts"), fmt::format("beam element {}: NPTS {} for the tubular section {}, whose {} points are "
                                          "rigkit's own layout; give one card (NPTS 1) for all points, or {} in "
                                          "rigkit's order", e.element_id, npts, s.id, points, points));
      return false;
    }
    if (npts != int64_t(points) && npts != 1) {
      refuse(r.where("npts"), fmt::format("beam element {}: NPTS {} does not match the {} section points of section {} "
                                          "(QR {}); give {} cards, or 1 for all points", e.element_id, npts, points,
                                          s.id, rule, points));
      return false;
    }
    return true;
  }

  void read_cards(const Record& r, BeamStress& e) {
    const FileFrame frame = r.ref().file < model_.frames.size() ? model_.frames[r.ref().file] : FileFrame{};
    const double force = frame.mass * frame.length / (frame.time * frame.time);
    const double stress = force / (frame.length * frame.length), torque = force * frame.length;
    for (const Card& c : r.cards()) {
      const CardDef& def = r.definition(c);
      if (def.name != "stress") continue;
      std::array<double, 7> v{};
      for (size_t k = 0; k < 7; ++k) {
        const Value* value = card_value(def, c, kFields[k]);
        v[k] = value ? value->as_real(0) : 0;
      }
      if (e.form == Form::Resultant) {
        v[0] *= force;
        for (size_t k = 1; k < 6; ++k) v[k] *= torque;
      } else {
        for (size_t k = 0; k < 6; ++k) v[k] *= stress;
      }
      e.cards.push_back(v);
      card_lines_.push_back(c.line);
    }
  }

  // The end moments M12 M13 M22 M23: the manual names them (moment at node
  // 1 or 2 about local axis 2 or 3) but not their sign convention.
  bool moments_zero(const Record& r, const BeamStress& e) {
    bool ok = true;
    for (size_t k = 2; k < 6; ++k) {
      if (e.cards[0][k] == 0) continue;
      refuse(deck_.where(r.ref(), card_lines_.back(), kFields[k]),
             fmt::format("beam element {}: the resultant beam's end moment {} = {} is not supported (the manual names "
                         "M12 M13 M22 M23 but not their sign convention); the axial force F11 and the torque T11 are",
                         e.element_id, kResultantNames[k], e.cards[0][k]));
      ok = false;
    }
    return ok;
  }

  const Deck& deck_;
  const ResolvedModel& model_;
  tsl::robin_map<int64_t, uint32_t> rows_;
  tsl::robin_map<int64_t, BeamSection> sections_;
  std::vector<uint32_t> card_lines_;  // line of every card read, the last is the current record's
  Reading out_;
};

// A card's stress in the beam's initial axes: sigma_rr, sigma_rs and
// sigma_rt are the beam's stress state; the size of sigma_ss, sigma_tt and
// sigma_st, which it does not have, goes to `across`.
beam::PointState point_state(const std::array<double, 7>& v, bool local, const beam::Mat3& axes, double& across) {
  beam::Mat3 s;
  s << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
  const beam::Mat3 l = local ? s : beam::Mat3(axes.transpose() * s * axes);
  across = std::sqrt(l(1, 1) * l(1, 1) + l(2, 2) * l(2, 2) + 2 * l(1, 2) * l(1, 2));
  return beam::PointState{l(0, 0), l(0, 1), l(0, 2), v[6]};
}

double tensor_size(const std::array<double, 7>& v) {
  double sum = 0;
  for (size_t k = 0; k < 6; ++k) sum += (k < 3 ? 1 : 2) * v[k] * v[k];
  return std::sqrt(sum);
}

}  // namespace

std::vector<Diagnostic> initial_beam_stress_refusals(const Deck& deck, const ResolvedModel& model) {
  return Reader(deck, model).read().refused;
}

void apply_initial_beam_stresses(const Deck& deck, Model& model, std::vector<std::string>& approximations) {
  Reading reading = Reader(deck, model.resolved).read();
  if (!reading.refused.empty()) throw DeckError(std::move(reading.refused));
  if (reading.elements.empty()) return;
  tsl::robin_map<int, tsl::robin_map<int64_t, size_t>> index_of;  // block -> element ID -> index
  double across = 0, across_of = 0;  // largest stress across the section (ignored), and its tensor's size
  double truss_shear = 0;            // largest shear stress a truss dropped
  bool uneven = false, kinematic_with_strain = false;
  for (const BeamStress& e : reading.elements) {
    const int part = model.part_index(e.part_id);
    const int b = part >= 0 ? model.parts[size_t(part)].block : -1;
    if (b < 0) continue;  // a part the model did not run (the support check refused it)
    auto* receiver = dynamic_cast<beam::InitialStateReceiver*>(model.blocks[size_t(b)].get());
    if (!receiver) throw std::logic_error(fmt::format("part {}: the block of a beam part takes no initial state", e.part_id));
    auto& index = index_of[b];
    if (index.empty())
      for (size_t i = 0; i < model.blocks[size_t(b)]->size(); ++i) index.emplace(model.blocks[size_t(b)]->element_id(i), i);
    const size_t i = index.at(e.element_id);
    if (e.form == Form::Resultant) {
      receiver->set_initial_resultants(i, e.cards[0][0], e.cards[0][1]);
      continue;
    }
    double columns[9];
    receiver->initial_axes(model.nodes.x0.data(), i, columns);
    const beam::Mat3 axes = Eigen::Map<const beam::Mat3>(columns);
    const int points = receiver->section_points();
    for (size_t c = 0; c < e.cards.size(); ++c) {
      double lost = 0;
      const beam::PointState p = point_state(e.cards[c], e.local, axes, lost);
      if (lost > across) {
        across = lost;
        across_of = tensor_size(e.cards[c]);
      }
      const int first = e.cards.size() == 1 ? 0 : int(c), last = e.cards.size() == 1 ? points : int(c) + 1;
      for (int k = first; k < last; ++k) truss_shear = std::max(truss_shear, receiver->set_initial_point(i, k, p));
      if (c > 0 && e.cards[c] != e.cards[0]) uneven = true;
      if (p.plastic_strain > 0 &&
          model.resolved.material(model.resolved.part(e.part_id)->material_id)->keyword == "MAT_PLASTIC_KINEMATIC")
        kinematic_with_strain = true;
    }
  }
  if (across > 1e-6 * across_of)
    approximations.push_back(fmt::format(
        "*INITIAL_STRESS_BEAM: the stresses across the section (sigma_ss, sigma_tt, sigma_st in the beam's axes, up to "
        "{:.6g}) are ignored: a beam's stress state is the axial and the two transverse shear stresses", across));
  if (truss_shear > 0)
    approximations.push_back(fmt::format(
        "*INITIAL_STRESS_BEAM on trusses: the transverse shear stresses (up to {:.6g}) are ignored: a truss carries "
        "the axial stress only", truss_shear));
  if (uneven)
    approximations.push_back(
        "*INITIAL_STRESS_BEAM: the cards of an integrated beam go to its section points in rigkit's order (s outer, "
        "t inner: (-s, -t), (-s, +t), ...); LS-DYNA's order is not established, so a state that varies over the "
        "section may sit at other points than in LS-DYNA");
  if (kinematic_with_strain)
    approximations.push_back(
        "*INITIAL_STRESS_BEAM with EPS on *MAT_PLASTIC_KINEMATIC: the effective plastic strain is set, the back stress "
        "starts at 0 (the layout read carries no history variables)");
}

}  // namespace rigkit::solver
