#include "contact/contact_definition.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string_view>

#include "model/deck_records.hpp"
#include "rigkit/core/records.hpp"

namespace rigkit::solver {

namespace {

bool has(const KeywordLayout& l, std::string_view o) { return std::find(l.options.begin(), l.options.end(), o) != l.options.end(); }

// The contact types this code runs, and what they become.
struct TypeName {
  const char* option;
  ContactKind kind;
  bool automatic;
};
constexpr TypeName kTypes[] = {
    {"AUTOMATIC_SURFACE_TO_SURFACE", ContactKind::SurfaceToSurface, true},
    {"AUTOMATIC_ONE_WAY_SURFACE_TO_SURFACE", ContactKind::OneWaySurfaceToSurface, true},
    {"AUTOMATIC_NODES_TO_SURFACE", ContactKind::NodesToSurface, true},
    {"AUTOMATIC_SINGLE_SURFACE", ContactKind::SingleSurface, true},
    {"AUTOMATIC_GENERAL", ContactKind::General, true},
    {"SURFACE_TO_SURFACE", ContactKind::SurfaceToSurface, false},
    {"ONE_WAY_SURFACE_TO_SURFACE", ContactKind::OneWaySurfaceToSurface, false},
    {"NODES_TO_SURFACE", ContactKind::NodesToSurface, false},
    {"TIED_NODES_TO_SURFACE", ContactKind::TiedNodesToSurface, false},
    {"TIED_SURFACE_TO_SURFACE", ContactKind::TiedSurfaceToSurface, false},
    {"TIED_SHELL_EDGE_TO_SURFACE", ContactKind::TiedShellEdgeToSurface, false},
    {"SPOTWELD_WITH_TORSION", ContactKind::Spotweld, false},
    {"SPOTWELD", ContactKind::Spotweld, false},
    {"FORCE_TRANSDUCER_PENALTY", ContactKind::ForceTransducer, false},
};
// Options that only name the record's extra cards or how it is numbered.
constexpr const char* kNaming[] = {"ID", "TITLE", "MPP", "OFFSET", "BEAM_OFFSET", "CONSTRAINED_OFFSET"};

const TypeName* type_of(const KeywordLayout& l) {
  for (const TypeName& t : kTypes)
    if (has(l, t.option)) return &t;
  return nullptr;
}

// The value of `name` on the card called `card` (cards share field names:
// IGNORE is on the MPP card and on card C, SHLTHK on card B).
const Value* on_card(const Record& r, std::string_view card, std::string_view name) {
  for (const Card& c : r.cards()) {
    const CardDef& def = r.definition(c);
    if (def.name == card) return card_value(def, c, name);
  }
  return nullptr;
}
double real_on(const Record& r, std::string_view card, std::string_view name, double fallback) {
  const Value* v = on_card(r, card, name);
  return v && !v->is_blank() ? v->as_real(fallback) : fallback;
}
int64_t int_on(const Record& r, std::string_view card, std::string_view name, int64_t fallback) {
  const Value* v = on_card(r, card, name);
  return v && !v->is_blank() ? v->as_int(fallback) : fallback;
}

ContactControls read_controls(const Deck& deck) {
  ContactControls c;
  for (const Record& r : records_with_base(deck, "CONTROL_CONTACT")) {
    c.where = r.where("slsfac");
    const double slsfac = real_on(r, "c1", "slsfac", 0);
    if (slsfac > 0) c.slsfac = slsfac;
    c.shlthk = int(int_on(r, "c1", "shlthk", 0));
    c.penopt = int(int_on(r, "c1", "penopt", 1));
    if (c.penopt == 0) c.penopt = 1;
    c.thkchg = int(int_on(r, "c1", "thkchg", 0));
    c.orien = int(int_on(r, "c1", "orien", 1));
    c.enmass = int(int_on(r, "c1", "enmass", 0));
    c.ignore = int(int_on(r, "c4", "ignore", 0));
    c.frceng = int(int_on(r, "c4", "frceng", 0));
    c.ssthk = int(int_on(r, "c2", "ssthk", 0));
    c.tiedprj = int(int_on(r, "c2", "tiedprj", 0));
    c.sfric = real_on(r, "c3", "sfric", 0);
    c.dfric = real_on(r, "c3", "dfric", 0);
    c.edc = real_on(r, "c3", "edc", 0);
    c.vfc = real_on(r, "c3", "vfc", 0);
    c.th = real_on(r, "c3", "th", 0);
    c.th_sf = real_on(r, "c3", "th_sf", 0);
    c.pen_sf = real_on(r, "c3", "pen_sf", 0);
    c.spothin = real_on(r, "c4", "spothin", 0);
    c.swradf = real_on(r, "c5", "swradf", 0);
    c.shledg = int(int_on(r, "c6", "shledg", 0));
  }
  return c;
}

struct Reader {
  const Deck& deck;
  std::vector<Diagnostic> refused;

  void refuse(const Record& r, std::string_view field, std::string message) {
    refused.push_back(Diagnostic{Severity::Error, "unsupported", r.where(field), std::move(message)});
  }
  // A field that must keep its default value because nothing here honours another.
  void require_default(const Record& r, std::string_view card, std::string_view field, double dflt, std::string_view what) {
    const Value* v = on_card(r, card, field);
    if (!v || v->is_blank()) return;
    const double x = v->as_real(dflt);
    if (x != dflt)
      refuse(r, field, fmt::format("{} = {} is not supported ({}); leave it blank or {}", field, x, what, dflt));
  }

  void check_controls(const ContactControls& c, const std::vector<Record>& records) {
    for (const Record& r : records) {
      if (c.shlthk < 0 || c.shlthk > 2) refuse(r, "shlthk", fmt::format("SHLTHK {} is not supported (0, 1, 2 are)", c.shlthk));
      if (c.penopt != 1) refuse(r, "penopt", fmt::format("PENOPT {} is not supported (1, the smaller stiffness, is)", c.penopt));
      if (c.thkchg != 0) refuse(r, "thkchg", "THKCHG != 0 (contact thickness following the shell thickness) is not supported");
      if (c.orien != 0 && c.orien != 1)
        refuse(r, "orien", fmt::format("ORIEN {} is not supported (0 and 1 are: segments of part-based surfaces are oriented by their elements)", c.orien));
      if (c.enmass != 0) refuse(r, "enmass", "ENMASS != 0 (mass of eroded nodes kept in contact) is not supported");
      if (c.ignore < 0 || c.ignore > 2) refuse(r, "ignore", fmt::format("IGNORE {} is not supported (0, 1, 2 are)", c.ignore));
      if (c.ssthk != 0 && c.ssthk != 1) refuse(r, "ssthk", fmt::format("SSTHK {} is not supported (0 and 1 are)", c.ssthk));
      if (c.tiedprj != 0 && c.tiedprj != 1) refuse(r, "tiedprj", fmt::format("TIEDPRJ {} is not supported (0 and 1 are)", c.tiedprj));
      if (c.spothin != 0) refuse(r, "spothin", "SPOTHIN != 0 (contact thickness thinned at spot welds) is not supported");
      if (c.swradf != 0) refuse(r, "swradf", "SWRADF != 0 (spot-weld radius scale for tied contact) is not supported");
      if (c.shledg != 0) refuse(r, "shledg", "SHLEDG != 0 (square shell edges) is not supported; shell edges are round");
      if (c.th < 0 || c.th_sf < 0 || c.pen_sf < 0)
        refuse(r, c.th < 0 ? "th" : c.th_sf < 0 ? "th_sf" : "pen_sf", "negative part contact defaults (TH, TH_SF, PEN_SF) are not supported");
      // FRCENG 0/1 changes only what is reported; the sliding energy is always computed.
    }
  }

  ContactSide side(const Record& r, const char* id_field, const char* type_field, const char* box_field, bool slave) {
    ContactSide s;
    s.where = r.where(id_field);
    const int64_t type = r.integer(type_field, 0);
    if (type < 0 || type > 6 || (type == 4 && !slave)) {
      refuse(r, type_field, fmt::format("{} {} is not supported (0 segment set, 1 shell set, 2 part set, 3 part, {}5 all, 6 exempt part set are)",
                                        slave ? "SSTYP" : "MSTYP", type, slave ? "4 node set, " : ""));
      return s;
    }
    s.kind = SideKind(type);
    const char* space = s.kind == SideKind::SegmentSet ? "set_segment"
                        : s.kind == SideKind::ShellSet ? "set_shell"
                        : s.kind == SideKind::Part     ? "part"
                        : s.kind == SideKind::NodeSet  ? "set_node"
                                                       : "set_part";
    s.id = s.kind == SideKind::All ? 0 : effective_id(deck, r, id_field, space);
    const int64_t box = r.integer(box_field, 0);
    if (box < 0) refuse(r, box_field, fmt::format("{} < 0 (*DEFINE_CONTACT_VOLUME) is not supported", box_field));
    else s.box = box == 0 ? 0 : effective_id(deck, r, box_field, "box");
    return s;
  }

  void read(const Record& r, const TypeName& type, int64_t position, const ContactControls& controls, ContactDefinition& c) {
    const KeywordLayout& l = *r.keyword().layout;
    c.kind = type.kind;
    c.automatic = type.automatic;
    c.keyword = "*" + l.name;
    c.where = r.where("ssid");
    c.id = (has(l, "ID") || has(l, "TITLE")) && r.value("cid") ? effective_id(deck, r, "cid", "contact") : position;
    c.title = (has(l, "ID") || has(l, "TITLE")) ? r.text("heading") : std::string();
    if (c.title.empty()) c.title = c.keyword;
    if (has(l, "CONSTRAINED_OFFSET")) c.tie = TieForm::ConstrainedOffset;
    else if (has(l, "OFFSET") || has(l, "BEAM_OFFSET")) c.tie = TieForm::Offset;
    // *CONTROL_CONTACT TIEDPRJ 1: tied slaves are not projected, so they are held where they are.
    if (c.tied() && c.tie == TieForm::Constraint && controls.tiedprj == 1) c.tie = TieForm::ConstrainedOffset;
    if (c.tie != TieForm::Constraint && !c.tied())
      refuse(r, "ssid", fmt::format("{}: the offset forms exist only for tied contacts", c.keyword));

    c.slave = side(r, "ssid", "sstyp", "sboxid", true);
    if (c.transducer() && r.integer("msid", 0) == 0 && r.integer("mstyp", 0) != 5) {
      c.has_master = false;  // the force on the slave side from every other contact
    } else if (c.single_surface()) {
      if (r.integer("msid", 0) != 0 || r.integer("mstyp", 0) != 0)
        refuse(r, "msid", "single-surface contact has no master side: leave MSID and MSTYP blank");
      c.master = c.slave;
    } else {
      c.master = side(r, "msid", "mstyp", "mboxid", false);
      if (c.master.kind == SideKind::All) refuse(r, "mstyp", "MSTYP 5 (all) is not supported for a master side");
    }
    if (c.slave.kind == SideKind::NodeSet && c.two_way())
      refuse(r, "sstyp", "a node set (SSTYP 4) cannot be the slave side of a two-way surface-to-surface contact");
    // SPR / MPR ask for interface forces of the sides in the binary output;
    // this solver writes every interface's force history anyway.

    // Card 2.
    c.fs = r.real("fs", 0);
    c.fd = r.is_blank("fd") ? c.fs : r.real("fd", 0);
    c.part_friction = c.fs == -1;
    if (c.fs < 0 && c.fs != -1) refuse(r, "fs", fmt::format("FS = {} (friction from *DEFINE_FRICTION) is not supported (FS = -1, from *PART_CONTACT, is)", c.fs));
    if (c.part_friction) c.fs = c.fd = 0;
    if (c.fs == 2) refuse(r, "fs", "FS = 2 (friction tables) is not supported");
    c.dc = r.real("dc", 0);
    c.vc = r.real("vc", 0);
    c.vdc = r.real("vdc", 0);
    if (r.integer("penchk", 0) != 0) refuse(r, "penchk", "PENCHK != 0 (small-penetration search) is not supported");
    const double bt = r.real("bt", 0), dt = r.is_blank("dt") ? 1e20 : r.real("dt", 1e20);
    if (dt == -9999) refuse(r, "dt", "DT = -9999 (activity from a curve given in BT) is not supported");
    c.birth_in_relaxation = bt < 0;
    c.birth = std::abs(bt);
    c.death = dt == 0 ? 1e20 : std::abs(dt);
    c.death_in_relaxation_only = dt < 0;  // negative: inactive during relaxation

    // Card 3.
    c.sfs = r.is_blank("sfs") ? 1 : r.real("sfs", 1);
    c.sfm = r.is_blank("sfm") ? 1 : r.real("sfm", 1);
    if (c.sfs == 0) c.sfs = 1;
    if (c.sfm == 0) c.sfm = 1;
    c.sst = r.real("sst", 0);
    c.mst = r.real("mst", 0);
    if (c.sst < 0 || c.mst < 0) refuse(r, c.sst < 0 ? "sst" : "mst", "a negative contact thickness (SST/MST) is not supported");
    c.sfst = r.is_blank("sfst") || r.real("sfst", 1) == 0 ? 1 : r.real("sfst", 1);
    c.sfmt = r.is_blank("sfmt") || r.real("sfmt", 1) == 0 ? 1 : r.real("sfmt", 1);
    c.fsf = r.is_blank("fsf") || r.real("fsf", 1) == 0 ? 1 : r.real("fsf", 1);
    c.vsf = r.is_blank("vsf") || r.real("vsf", 1) == 0 ? 1 : r.real("vsf", 1);

    // _TIEBREAK's card.
    if (has(l, "TIEBREAK")) {
      c.tiebreak = int(int_on(r, "tiebreak", "option", 1));
      if (c.tiebreak == 0) c.tiebreak = 1;
      if (c.tiebreak != 1)
        refuse(r, "option", fmt::format("tiebreak OPTION {} is not supported (1: nodes in contact stick for good, is)", c.tiebreak));
      for (const char* f : {"nfls", "sfls", "param", "eraten", "erates", "ct2cn", "cn"})
        if (real_on(r, "tiebreak", f, 0) != 0)
          refuse(r, f, fmt::format("{} = {} has no effect with tiebreak OPTION 1 (nothing fails); leave it blank", f,
                                   real_on(r, "tiebreak", f, 0)));
    }

    // _GENERAL's CPARM8 (MPP card): 1 no beam-to-beam pairs of one part, 2 that and spot-weld beams taken in.
    if (const int64_t cparm8 = int_on(r, "mpp1", "cparm8", 0); cparm8 != 0) {
      if (c.kind != ContactKind::General || (cparm8 != 1 && cparm8 != 2))
        refuse(r, "cparm8", fmt::format("CPARM8 = {} is not supported ({})", cparm8,
                                        c.kind == ContactKind::General ? "1 and 2 are; 10-12 shift edge beams" : "it is for _GENERAL"));
      c.skip_same_part_beams = true;
      c.spotweld_beams = cparm8 == 2;
    }

    // Optional card A.
    c.soft = int(int_on(r, "card_a", "soft", 0));
    c.sofscl = real_on(r, "card_a", "sofscl", 0.1);
    if (c.sofscl <= 0) c.sofscl = 0.1;
    if (c.soft != 0 && c.soft != 1)
      refuse(r, "soft", fmt::format("SOFT = {} is not supported (0 penalty from the bulk modulus, 1 from the nodal mass and time step are)", c.soft));
    require_default(r, "card_a", "lcidab", 0, "no airbag contact curves");
    require_default(r, "card_a", "sbopt", 2, "only for SOFT = 2");
    require_default(r, "card_a", "depth", 2, "only for SOFT = 2");
    require_default(r, "card_a", "frcfrq", 1, "contact forces are updated every cycle");
    c.maxpar = real_on(r, "card_a", "maxpar", 1.025);
    if (c.maxpar <= 1) c.maxpar = 1.025;
    // BSORT (sort interval) tunes the search; rigkit's search re-sorts by a
    // motion criterion instead, so it does not change what contact computes.

    // Optional card B.
    c.penmax = real_on(r, "card_b", "penmax", 0);
    require_default(r, "card_b", "thkopt", 0, "contact thickness follows SHLTHK");
    require_default(r, "card_b", "snlog", 0, "shooting-node logic is not implemented");
    require_default(r, "card_b", "isym", 0, "no symmetry planes");
    require_default(r, "card_b", "i2d3d", 0, "segments come from the elements");
    require_default(r, "card_b", "sldthk", 0, "solids have no contact thickness");
    require_default(r, "card_b", "sldstf", 0, "solid stiffness from the bulk modulus");
    const int64_t shlthk = int_on(r, "card_b", "shlthk", 0);
    if (shlthk != 0) refuse(r, "shlthk", "SHLTHK on card B is not supported (set it in *CONTROL_CONTACT)");

    // Optional card C (and the MPP card's IGNORE).
    c.ignore = controls.ignore;
    if (const int64_t ig = int_on(r, "mpp1", "ignore", 0); ig != 0) c.ignore = int(ig);
    if (const int64_t ig = int_on(r, "card_c", "ignore", 0); ig != 0) c.ignore = int(ig);
    if (c.ignore < 0 || c.ignore > 2) refuse(r, "ignore", fmt::format("IGNORE {} is not supported (0, 1, 2 are)", c.ignore));
    require_default(r, "card_c", "igap", 1, "no tensile penalty in the gap");
    require_default(r, "card_c", "dprfac", 0, "no depth-based penalty");
    require_default(r, "card_c", "dtstif", 0, "SOFT = 1 uses the last time step");
    require_default(r, "card_c", "edgek", 0, "no edge stiffness scale");
    require_default(r, "card_c", "flangl", 0, "no flange angle");
    for (const char* card : {"card_d", "card_e", "card_f", "card_g"})
      for (const Card& cd : r.cards()) {
        const CardDef& def = r.definition(cd);
        if (def.name != card) continue;
        for (const FieldDef& f : def.fields) {
          if (f.name == "unused") continue;
          const Value* v = card_value(def, cd, f.name);
          if (!v || v->is_blank()) continue;
          const double dflt = f.has_default ? f.default_value : 0.0;  // the schema's default
          if (v->as_real(dflt) != dflt)
            refuse(r, f.name, fmt::format("{} = {} on optional card {} is not supported", f.name, v->as_real(0), card[5]));
        }
      }
  }
};

}  // namespace

bool holds_parts_together(const KeywordLayout& layout) {
  for (const std::string& o : layout.options)
    if (o.find("TIED") != std::string::npos || o.find("TIEBREAK") != std::string::npos || o.find("SPOTWELD") != std::string::npos)
      return true;
  return false;
}

bool contact_options_supported(const KeywordLayout& layout, std::string& why) {
  const TypeName* type = type_of(layout);
  if (!type) {
    why = "this contact type is not implemented";
    return false;
  }
  for (const std::string& o : layout.options) {
    if (o == type->option) continue;
    if (o == "TIEBREAK" && type->kind == ContactKind::SurfaceToSurface && type->automatic) continue;
    if (std::find_if(std::begin(kNaming), std::end(kNaming), [&](const char* n) { return o == n; }) != std::end(kNaming)) continue;
    why = fmt::format("option _{} is not implemented", o);
    return false;
  }
  return true;
}

ContactDefinitions read_contacts(const Deck& deck, bool skip_sliding) {
  ContactDefinitions out;
  Reader reader{deck, {}};
  out.controls = read_controls(deck);
  reader.check_controls(out.controls, records_with_base(deck, "CONTROL_CONTACT"));
  int64_t position = 0;
  for (const Record& r : records_with_base(deck, "CONTACT")) {
    ++position;
    const KeywordLayout& l = *r.keyword().layout;
    std::string why;
    if (!contact_options_supported(l, why)) continue;  // the keyword support table refused it already
    const TypeName& type = *type_of(l);
    ContactDefinition c;
    reader.read(r, type, position, out.controls, c);
    if (skip_sliding && !c.holds_together()) continue;
    out.contacts.push_back(std::move(c));
  }
  if (!reader.refused.empty()) throw DeckError(std::move(reader.refused));
  return out;
}

}  // namespace rigkit::solver
