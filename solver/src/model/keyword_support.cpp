#include "model/keyword_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <string_view>

#include "contact/contact_definition.hpp"
#include "model/block_factory.hpp"
#include "model/deck_records.hpp"
#include "model/initial_stress.hpp"
#include "model/sets.hpp"
#include "rigkit/core/records.hpp"

namespace rigkit::solver {

namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

bool in(std::string_view s, std::initializer_list<std::string_view> list) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

bool only_options(const Keyword& kw, std::initializer_list<std::string_view> allowed) {
  for (const std::string& o : kw.layout->options)
    if (!in(o, allowed)) return false;
  return true;
}

}  // namespace

Support keyword_support(const Keyword& kw) {
  if (kw.kind != SegmentKind::Keyword) return kw.kind == SegmentKind::Encrypted ? Support::Refused : Support::Harmless;
  const std::string& name = kw.name;
  // Text-only and structural keywords, whether or not the schema has cards for them.
  if (in(name, {"KEYWORD", "TITLE", "COMMENT", "END"})) return Support::Harmless;
  if (!kw.layout) return Support::Refused;  // outside the schema: the solver cannot know what it means
  const std::string& base = kw.layout->base;

  // Deck structure, already applied by the reader and resolve().
  if (starts_with(base, "PARAMETER") || starts_with(base, "INCLUDE") || base == "DEFINE_TRANSFORMATION")
    return Support::Harmless;
  // Output requests: a run computes the same solution without them.
  if (starts_with(base, "DATABASE_") && base != "DATABASE_HISTORY_NODE") return Support::Harmless;
  if (in(base, {"CONTROL_OUTPUT", "CONTROL_CPU", "CONTROL_PARALLEL", "CONTROL_MPP_IO_NODUMP", "CONTROL_ENERGY",
                "CONTROL_UNITS", "INTERFACE_SPRINGBACK_LSDYNA", "INTERFACE_SPRINGBACK_EXCLUDE"}))
    return Support::Harmless;
  // Definitions that matter only through what references them (checked there).
  if (in(base, {"DEFINE_VECTOR", "DEFINE_BOX", "DEFINE_COORDINATE_SYSTEM", "DEFINE_COORDINATE_NODES",
                "DEFINE_COORDINATE_VECTOR", "DEFINE_TABLE", "DEFINE_TABLE_2D", "DEFINE_SD_ORIENTATION",
                "SET_SHELL", "SET_SOLID", "SET_BEAM", "SET_DISCRETE", "SET_TSHELL", "SET_SEGMENT"}))
    return Support::Harmless;
  if (base == "DEFINE_CURVE") return Support::Honoured;
  if (base == "SET_NODE" || base == "SET_PART") return set_options_expandable(*kw.layout) ? Support::Honoured : Support::Refused;
  // Contacts (contact/): sliding ones may be skipped on request, ties never.
  if (base == "CONTACT") {
    std::string why;
    if (holds_parts_together(*kw.layout)) return contact_options_supported(*kw.layout, why) ? Support::Honoured : Support::Refused;
    return Support::Skipped;
  }
  if (base == "CONTROL_CONTACT") return Support::Honoured;  // read with the contacts
  if (starts_with(base, "CONTROL_IMPLICIT")) return Support::Harmless;  // IMFLAG is checked record by record
  if (in(base, {"CONTROL_SHELL", "CONTROL_SOLID", "CONTROL_ACCURACY", "CONTROL_RIGID", "CONTROL_SOLUTION"}))
    return Support::Approximated;
  if (in(base, {"CONTROL_TERMINATION", "CONTROL_TIMESTEP", "CONTROL_HOURGLASS", "CONTROL_BULK_VISCOSITY",
                "CONTROL_DYNAMIC_RELAXATION", "DATABASE_HISTORY_NODE", "HOURGLASS"}))
    return Support::Honoured;

  // Model data: tables and properties (parts are checked one by one afterwards).
  if (in(base, {"NODE", "ELEMENT_SHELL", "ELEMENT_SOLID", "ELEMENT_BEAM", "ELEMENT_DISCRETE",
                "ELEMENT_SEATBELT_ACCELEROMETER", "SECTION_SHELL", "SECTION_SOLID", "SECTION_BEAM",
                "SECTION_DISCRETE"}))
    return Support::Honoured;
  if (base == "ELEMENT_MASS" || base == "ELEMENT_INERTIA") return only_options(kw, {"OFFSET"}) && name == base ? Support::Honoured : Support::Refused;
  if (base == "PART") return only_options(kw, {"INERTIA", "CONTACT", "PRINT"}) ? Support::Honoured : Support::Refused;
  if (starts_with(base, "MAT_") && !starts_with(base, "MAT_ADD") && !starts_with(base, "MAT_THERMAL"))
    return Support::Honoured;  // materials are checked where a part uses them

  // Loads, conditions and initial velocities: the forms this solver implements.
  if (base == "LOAD_BODY") return only_options(kw, {"X", "Y", "Z"}) && kw.layout->options.size() == 1 ? Support::Honoured : Support::Refused;
  if (base == "LOAD_BODY_PARTS") return Support::Honoured;
  if (base == "LOAD_NODE") return only_options(kw, {"POINT", "SET"}) ? Support::Honoured : Support::Refused;
  if (base == "BOUNDARY_SPC") return only_options(kw, {"NODE", "SET", "ID"}) ? Support::Honoured : Support::Refused;
  if (base == "BOUNDARY_PRESCRIBED_MOTION") return only_options(kw, {"NODE", "SET", "RIGID", "ID"}) ? Support::Honoured : Support::Refused;
  if (in(base, {"INITIAL_VELOCITY", "INITIAL_VELOCITY_NODE", "INITIAL_VELOCITY_GENERATION"})) return Support::Honoured;
  // Starting stresses (initial_stress.hpp checks the records).
  if (base == "INITIAL_STRESS_SHELL" || base == "INITIAL_STRESS_SOLID" || base == "INITIAL_STRESS_BEAM")
    return kw.layout->options.empty() ? Support::Honoured : Support::Refused;
  // Tyres (airbag/) and thermal pre-tension (thermal/); card values checked below.
  if (base == "AIRBAG_SIMPLE_PRESSURE_VOLUME") return only_options(kw, {"ID"}) ? Support::Honoured : Support::Refused;
  if (base == "LOAD_THERMAL_VARIABLE") return kw.layout->options.empty() ? Support::Honoured : Support::Refused;
  if (base == "RIGIDWALL_PLANAR") return only_options(kw, {"ID", "FINITE", "FORCES", "DISPLAY"}) ? Support::Honoured : Support::Refused;

  // Rigid bodies and joints (rigid/, joint/).
  if (in(base, {"CONSTRAINED_NODAL_RIGID_BODY", "CONSTRAINED_EXTRA_NODES", "CONSTRAINED_RIGID_BODIES"}))
    return Support::Honoured;
  if (base == "CONSTRAINED_SPOTWELD") return only_options(kw, {"ID"}) ? Support::Honoured : Support::Refused;
  if (base == "CONSTRAINED_JOINT") {
    const bool kind = has_option(kw, "SPHERICAL") || has_option(kw, "REVOLUTE");
    return kind && only_options(kw, {"SPHERICAL", "REVOLUTE", "ID"}) ? Support::Honoured : Support::Refused;
  }
  return Support::Refused;
}

namespace {

struct Checker {
  const Deck& deck;
  const ResolvedModel& model;
  const RunOptions& options;
  SupportReport out;

  void refuse(Location where, std::string message) {
    out.refused.push_back(Diagnostic{Severity::Error, "unsupported", std::move(where), std::move(message)});
  }

  // A contact type or option the contact code does not have: refused with
  // the reason. Returns whether it refused.
  bool refuse_contact_type(const Location& where, const std::string& spelling, const KeywordLayout& layout) {
    std::string why;
    if (contact_options_supported(layout, why)) return false;
    refuse(where, fmt::format("{} is not supported by the solver: {}", spelling, why));
    return true;
  }

  void check_records(KeywordRef ref, const Keyword& kw) {
    const std::string& base = kw.layout->base;
    for (const Record& r : records_of(deck, ref)) {
      if (base == "LOAD_BODY" && r.integer("cid", 0) != 0)
        refuse(r.where("cid"), "body load in a local coordinate system (CID) is not supported");
      if (base == "LOAD_NODE" && r.integer("cid", 0) != 0)
        refuse(r.where("cid"), "nodal load in a local coordinate system (CID) is not supported");
      if (base == "LOAD_NODE") {
        const int64_t dof = r.integer("dof", 0);
        if (dof < 1 || dof > 3) refuse(r.where("dof"), fmt::format("nodal load DOF {} is not supported (1, 2, 3 are)", dof));
      }
      if (base == "BOUNDARY_SPC" && r.integer("cid", 0) != 0)
        refuse(r.where("cid"), "constraints in a local coordinate system (CID) are not supported");
      if (base == "BOUNDARY_PRESCRIBED_MOTION") {
        const int64_t vad = r.integer("vad", 0), dof = r.integer("dof", 0);
        if (vad < 0 || vad > 2)
          refuse(r.where("vad"), fmt::format("prescribed motion VAD {} is not supported (0 velocity, 1 acceleration, 2 displacement are)", vad));
        const bool turn = std::abs(dof) >= 9 && std::abs(dof) <= 11 && !has_option(r.keyword(), "RIGID");
        if (!(std::abs(dof) >= 1 && std::abs(dof) <= 3) && !turn)
          refuse(r.where("dof"), fmt::format("prescribed motion DOF {} is not supported (1, 2, 3, and 9, 10, 11 on nodes, are)", dof));
        if (turn && vad == 1)
          refuse(r.where("vad"), "prescribed angular acceleration (VAD 1 with DOF 9-11) is not supported (VAD 0 and 2 are)");
        if (turn)
          for (const char* f : {"lrb", "node1", "node2"})
            if (r.integer(f, 0) != 0)
              refuse(r.where(f), fmt::format("{} (motion relative to a rigid body or two nodes) is not supported", f));
      }
      if (base == "INITIAL_VELOCITY") {
        if (r.integer("irigid", 0) != 0)
          refuse(r.where("irigid"), "IRIGID (overriding the rigid bodies' *PART_INERTIA velocities) is not supported");
        if (r.integer("boxid", 0) != 0) refuse(r.where("boxid"), "initial velocity inside a box is not supported");
        if (r.integer("icid", 0) != 0) refuse(r.where("icid"), "initial velocity in a local coordinate system is not supported");
      }
      if (base == "INITIAL_VELOCITY_NODE" && r.integer("icid", 0) != 0)
        refuse(r.where("icid"), "initial velocity in a local coordinate system is not supported");
      if (base == "INITIAL_VELOCITY_GENERATION") {
        const int64_t styp = r.integer("styp", 0);
        if (styp < 1 || styp > 3)
          refuse(r.where("styp"), fmt::format("STYP {} is not supported (1 part set, 2 part, 3 node set are)", styp));
        if (r.integer("icid", 0) != 0) refuse(r.where("icid"), "initial velocity in a local coordinate system is not supported");
        if (r.real("phase", 0) != 0) refuse(r.where("phase"), "PHASE (velocity after dynamic relaxation) is not supported");
      }
      if (base == "RIGIDWALL_PLANAR") {
        if (r.integer("nsidex", 0) != 0) refuse(r.where("nsidex"), "exempted node set NSIDEX is not supported");
        if (r.integer("boxid", 0) != 0) refuse(r.where("boxid"), "rigid wall node box is not supported");
        if (r.real("wvel", 0) != 0) refuse(r.where("wvel"), "WVEL (critical velocity for node release) is not supported");
        if (r.real("rwksf", 1) != 1 && r.real("rwksf", 0) != 0) out.approximations.push_back(fmt::format(
            "{}:{}: RWKSF has no effect: the planar wall is a stonewall (velocity reset), not a penalty", r.where("rwksf").file, r.line()));
      }
      if (base == "AIRBAG_SIMPLE_PRESSURE_VOLUME") {
        const int64_t sidtyp = r.integer("sidtyp", 0);
        if (sidtyp != 0 && sidtyp != 1)
          refuse(r.where("sidtyp"), fmt::format("airbag SIDTYP {} is not supported (0 segment set, 1 part set are)", sidtyp));
        if (r.integer("rbid", 0) != 0) refuse(r.where("rbid"), "airbag RBID (user activation subroutine) is not supported");
        for (const char* f : {"vsca", "psca"})
          if (!r.is_blank(f) && r.real(f, 1) != 1) refuse(r.where(f), fmt::format("airbag {} other than 1 is not supported", f));
        for (const char* f : {"vini", "mwd", "spsf"})
          if (r.real(f, 0) != 0) refuse(r.where(f), fmt::format("airbag {} other than 0 is not supported", f));
        if (r.real("cn", 0) < 0) refuse(r.where("cn"), "airbag CN < 0 (coefficient as a function of time) is not supported");
      }
      if (base == "LOAD_THERMAL_VARIABLE") {
        if (r.integer("boxid", 0) != 0) refuse(r.where("boxid"), "thermal load on the nodes of a box (BOXID) is not supported");
        if (r.integer("lcid", 0) == 0 && r.real("ts", 0) != 0)
          refuse(r.where("lcid"), "TS without a curve LCID is not supported (give LCID, or TS = 0 and the temperature in TB)");
        if (r.integer("lcide", 0) == 0 && r.real("tse", 0) != 0)
          refuse(r.where("lcide"), "TSE without a curve LCIDE is not supported (give LCIDE, or TSE = 0 and the temperature in TBE)");
      }
      if (base == "CONTROL_IMPLICIT_GENERAL" && r.integer("imflag", 0) != 0)
        refuse(r.where("imflag"), "implicit analysis (IMFLAG != 0) is not supported: the solver is explicit");
      if (const int64_t f = r.integer("idrflg", 0); base == "CONTROL_DYNAMIC_RELAXATION" && f != 0 && f != 1 && f != -999)
        refuse(r.where("idrflg"), "IDRFLG other than 0, 1 or -999 is not supported");
      if (base == "CONTROL_TIMESTEP" && r.integer("lctm", 0) != 0)
        refuse(r.where("lctm"), "LCTM (time-step limit curve) is not supported");
      if (base == "CONTROL_TIMESTEP" && r.integer("isdo", 0) != 0)
        out.approximations.push_back(fmt::format("{}:{}: ISDO ignored: shell time steps use the block's own length",
                                                 r.where("isdo").file, r.line()));
      if (base == "CONTROL_SHELL" && r.integer("esort", 0) != 0)
        out.approximations.push_back(fmt::format(
            "{}:{}: ESORT {}: triangles (node 3 = node 4) run as degenerate Belytschko-Tsay quads, not as LS-DYNA's "
            "C0 triangle", r.where("esort").file, r.line(), r.integer("esort", 0)));
      if ((base == "SET_NODE" || base == "SET_PART") && has_option(kw, "GENERAL"))
        for (const Card& card : r.cards()) {
          if (r.definition(card).name != "general") continue;
          const std::string rule = set_general_rule(r, card);
          if (set_general_rule_supported(rule, base == "SET_NODE")) continue;
          Location at = r.where("option");
          at.line = card.line;
          refuse(at, fmt::format("*{}_GENERAL rule {} is not supported ({} are)", base, rule.empty() ? "(blank)" : rule,
                                 base == "SET_NODE" ? "ALL, NODE, DNODE, PART, DPART, SET_NODE, SET_PART" : "ALL, PART, DPART, SET_PART"));
        }
      if (base == "PART" && r.integer("eosid", 0) != 0) refuse(r.where("eosid"), "equations of state (EOSID) are not supported");
      if (base == "PART" && r.integer("tmid", 0) != 0) refuse(r.where("tmid"), "thermal materials (TMID) are not supported");
    }
  }

  void check_keywords() {
    for (KeywordRef ref : deck.keywords_in_order()) {
      const Keyword& kw = deck.keyword(ref);
      if (kw.removed) continue;
      const Support s = keyword_support(kw);
      const Location where = deck.where(ref);
      const std::string spelling = keyword_spelling(kw);
      switch (s) {
        case Support::Honoured:
          if (kw.layout && !kw.verbatim()) check_records(ref, kw);
          break;
        case Support::Harmless:
          if (kw.layout && !kw.verbatim() && kw.layout->base == "CONTROL_IMPLICIT_GENERAL") check_records(ref, kw);
          break;
        case Support::Approximated:
          if (kw.layout && !kw.verbatim() && kw.layout->base == "CONTROL_SHELL") {
            // ISTUPD is read (model.cpp); ESORT gets a note of its own.
            check_records(ref, kw);
            out.approximations.push_back(fmt::format("{}:{}: {}: ISTUPD is honoured, the other fields are ignored",
                                                     where.file, where.line, spelling));
            break;
          }
          out.approximations.push_back(fmt::format("{}:{}: {} is ignored; the solver's own settings are used", where.file,
                                                   where.line, spelling));
          break;
        case Support::Skipped:
          // A sliding contact: run, unless the caller asked to skip sliding contacts.
          if (options.skip_contact) {
            out.skipped.push_back(fmt::format("{} at {}:{}", spelling, where.file, where.line));
            out.approximations.push_back(fmt::format(
                "{}:{}: {} not run (skip_contact): its parts pass through each other without a force", where.file,
                where.line, spelling));
          } else {
            refuse_contact_type(where, spelling, *kw.layout);
          }
          break;
        case Support::Refused:
          if (kw.kind == SegmentKind::Encrypted) refuse(where, "encrypted block: the solver cannot read it");
          else if (!kw.layout) refuse(where, fmt::format("{} is not known to rigkit's schema, so the solver cannot honour it", spelling));
          else if (kw.layout->base == "CONTACT") refuse_contact_type(where, spelling, *kw.layout);
          else refuse(where, fmt::format("{} is not supported by the solver", spelling));
          break;
      }
    }
  }

  void check_initial_stresses() {
    for (Diagnostic& d : initial_stress_refusals(deck, model)) out.refused.push_back(std::move(d));
  }

  void check_parts() {
    for (const ResolvedPart& p : model.parts) {
      std::string why = part_unsupported_reason(deck, model, p);
      if (!why.empty()) refuse(p.where, fmt::format("part {}: {}", p.id, why));
    }
  }
};

}  // namespace

SupportReport check_support(const Deck& deck, const ResolvedModel& model, const RunOptions& options) {
  Checker c{deck, model, options, {}};
  c.check_keywords();
  c.check_initial_stresses();
  c.check_parts();
  return std::move(c.out);
}

}  // namespace rigkit::solver
