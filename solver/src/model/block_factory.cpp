#include "model/block_factory.hpp"

#include <fmt/format.h>
#include <stdexcept>

#include "beam/beam.hpp"
#include "beam/beam_section.hpp"
#include "curve/curve_table.hpp"
#include "discrete/discrete.hpp"
#include "material/material_factory.hpp"
#include "model/deck_records.hpp"
#include "shell/shell_bt.hpp"
#include "solid/solid_hex.hpp"

namespace rigkit::solver {

bool is_rigid_material(const ResolvedMaterial& m) { return m.keyword == "MAT_RIGID"; }
bool is_elastic_plastic_thermal(const ResolvedMaterial& m) {
  return m.keyword.find("ELASTIC_PLASTIC_THERMAL") != std::string::npos || m.keyword == "MAT_004";
}

int effective_elform(const ResolvedSection& s) {
  if (s.elform != 0) return s.elform;
  switch (s.kind) {
    case SectionKind::Shell: return 2;
    case SectionKind::Solid: return 1;
    case SectionKind::Beam: return 1;
    default: return 0;
  }
}

namespace {

const char* kind_name(SectionKind k) {
  switch (k) {
    case SectionKind::Shell: return "shell";
    case SectionKind::Solid: return "solid";
    case SectionKind::Beam: return "beam";
    case SectionKind::Tshell: return "thick shell";
    case SectionKind::Discrete: return "discrete";
    case SectionKind::Other: break;
  }
  return "other";
}

// Why no maker exists for this section; empty when one does.
std::string maker_missing(const ResolvedSection& s) {
  const int elform = effective_elform(s);
  switch (s.kind) {
    case SectionKind::Shell:
      if (elform == 2 || elform == 16) return {};
      return fmt::format("shell ELFORM {} is not implemented (ELFORM 2 and 16 are)", elform);
    case SectionKind::Solid:
      if (elform == 1 || elform == 2) return {};
      return fmt::format("solid ELFORM {} is not implemented (ELFORM 1 and 2 are)", elform);
    case SectionKind::Beam:
      if (elform == 1 || elform == 2 || elform == 3) return {};
      return fmt::format("beam ELFORM {} is not implemented", elform);
    case SectionKind::Discrete:
      return {};
    default:
      return fmt::format("{} sections are not implemented", kind_name(s.kind));
  }
}

}  // namespace

std::string part_unsupported_reason(const Deck& /*deck*/, const ResolvedModel& model, const ResolvedPart& part) {
  const ResolvedSection* s = model.section(part.section_id);
  const ResolvedMaterial* m = model.material(part.material_id);
  if (!s) return fmt::format("section {} is not defined", part.section_id);
  if (!m) return fmt::format("material {} is not defined", part.material_id);
  if (is_rigid_material(*m)) return {};
  // Springs and dampers are force laws the discrete maker reads itself.
  if (s->kind == SectionKind::Discrete) return maker_missing(*s);
  if (!material_supported(m->keyword)) return fmt::format("material *{} (ID {}) is not implemented", m->keyword, m->id);
  return maker_missing(*s);
}

std::shared_ptr<const Material> make_part_material(const Deck& deck, const ResolvedMaterial& m, const CurveTable& curves) {
  return make_material(deck, m, curves);
}

// *HOURGLASS QB (bending) and QW (warping) of the part's HGID; BlockInput
// carries QM only. Blank or 0 stays "unset" (-1), which the shell block
// reads as QM, LS-DYNA's default for both.
static ShellHourglassCoefficients shell_hourglass_coefficients(const Deck& deck, int64_t part_id) {
  ShellHourglassCoefficients c;
  int64_t hgid = 0;
  for (const Record& r : records_with_base(deck, "PART"))
    if (r.value("pid") && effective_id(deck, r, "pid", "part") == part_id) {
      hgid = r.integer("hgid", 0) != 0 ? effective_id(deck, r, "hgid", "hourglass") : 0;
      break;
    }
  if (hgid == 0) return c;
  for (const Record& r : records_with_base(deck, "HOURGLASS"))
    if (effective_id(deck, r, "hgid", "hourglass") == hgid) {
      if (r.real("qb", 0) > 0) c.bending = r.real("qb", 0);
      if (r.real("qw", 0) > 0) c.warping = r.real("qw", 0);
      break;
    }
  return c;
}

std::unique_ptr<ElementBlock> make_part_block(const Deck& deck, const ResolvedPart& part, const ResolvedSection& section,
                                              const BlockInput& in, const CurveTable& curves) {
  (void)deck;
  (void)curves;
  const int elform = effective_elform(section);
  try {
    switch (section.kind) {
      case SectionKind::Shell:
        if (elform == 2 || elform == 16) return make_shell_bt_block(in, shell_hourglass_coefficients(deck, part.id));
        break;
      case SectionKind::Solid:
        if (elform == 1 || elform == 2) return make_solid_block(in);
        break;
      case SectionKind::Beam:
        return make_beam_block(in, beam_section_from_deck(deck, section.id));
      case SectionKind::Discrete:
        return make_discrete_block(in, deck, section.id, curves);
      default:
        break;
    }
  } catch (const std::invalid_argument& e) {
    throw DeckError({Diagnostic{Severity::Error, "unsupported", part.where, fmt::format("part {}: {}", part.id, e.what())}});
  }
  throw DeckError({Diagnostic{Severity::Error, "unsupported", part.where,
                              fmt::format("part {}: {}", part.id, maker_missing(section))}});
}

}  // namespace rigkit::solver
