#pragma once
// One *CONTACT_... record as the solver runs it: its type, its two sides,
// friction, penalty and thickness factors, birth and death, and the optional
// cards A-C where they change results. Reading refuses by name every field
// value the contact code does not honour, so a run never computes something
// else than the deck asks for.
//
// Keyword layout: LS-DYNA Keyword User's Manual Vol. I, *CONTACT (cards 1-3,
// optional cards A-G, ID/TITLE and MPP cards), and *CONTROL_CONTACT.
#include <cstdint>
#include <string>
#include <vector>

#include "rigkit/core/deck.hpp"
#include "rigkit/core/diagnostics.hpp"

namespace rigkit::solver {

enum class ContactKind : uint8_t {
  SurfaceToSurface,         // nodes of each side against the other's segments
  OneWaySurfaceToSurface,   // slave nodes against master segments only
  NodesToSurface,           // the same, the slave side given as nodes
  SingleSurface,            // every node against every segment of one surface
  General,                  // AUTOMATIC_GENERAL: single surface, beams' nodes included, plus beams and free shell edges edge to edge
  TiedNodesToSurface,       // slave nodes held at their place on the master segments
  TiedSurfaceToSurface,     // the same for the nodes of a slave surface
  TiedShellEdgeToSurface,   // the same, rotations tied too (where both sides have them)
  Spotweld,                 // *CONTACT_SPOTWELD(_WITH_TORSION): spot-weld beam or solid nodes, translations and rotations tied
  ForceTransducer,          // *CONTACT_FORCE_TRANSDUCER_PENALTY: measures the other contacts' forces on its sides, applies none
};

enum class TieForm : uint8_t {
  Constraint,         // no offset form: slave projected onto the segment, held kinematically
  Offset,             // _OFFSET / _BEAM_OFFSET: penalty springs hold the offset
  ConstrainedOffset,  // _CONSTRAINED_OFFSET: held kinematically at its offset
};

// SSTYP / MSTYP: what SSID / MSID names.
enum class SideKind : uint8_t { SegmentSet = 0, ShellSet = 1, PartSet = 2, Part = 3, NodeSet = 4, All = 5, ExemptPartSet = 6 };

struct ContactSide {
  int64_t id = 0;  // effective ID of the set or part (0 with All)
  SideKind kind = SideKind::PartSet;
  int64_t box = 0;  // SBOXID / MBOXID: only what lies in this *DEFINE_BOX at the start (0: everything)
  Location where;
};

struct ContactControls {  // *CONTROL_CONTACT, what the contacts read of it
  double slsfac = 0.1;
  int shlthk = 0;   // 0: non-automatic contacts ignore shell thickness; 1: honour it except on rigid parts; 2: everywhere
  int penopt = 1;   // 1: the smaller of slave and master stiffness
  int ignore = 0;   // initial penetrations: 0 move the nodes out, 1/2 track them
  int thkchg = 0;
  int orien = 1;
  int enmass = 0;
  int frceng = 0;
  int ssthk = 0;    // single-surface contacts: 0 limits a shell's contact thickness to 0.4 x its shortest edge, 1 takes it whole
  int tiedprj = 0;  // 1: tied slaves are not projected onto their segments (held where they are)
  int shledg = 0;
  double spothin = 0, swradf = 0;
  // Card 3: the defaults of every part's *PART_CONTACT values.
  double sfric = 0, dfric = 0, edc = 0, vfc = 0, th = 0, th_sf = 0, pen_sf = 0;
  Location where;
};

struct ContactDefinition {
  int64_t id = 0;       // CID (effective), or the position in the deck (1-based) without _ID/_TITLE
  std::string title;    // heading, or the keyword's name
  std::string keyword;  // as spelled, for messages
  Location where;
  ContactKind kind = ContactKind::SurfaceToSurface;
  bool automatic = false;  // AUTOMATIC_*: shell thickness always counts, both sides of a shell are in contact
  TieForm tie = TieForm::Constraint;
  ContactSide slave, master;
  bool has_master = true;  // a force transducer may leave MSID blank
  // Card 2: friction, viscous damping, birth and death.
  double fs = 0, fd = 0, dc = 0, vc = 0, vdc = 0;
  bool part_friction = false;  // FS = -1: each pair's FS, FD, DC, VC from its master segment's *PART_CONTACT
  double birth = 0, death = 1e20;
  bool death_in_relaxation_only = false;  // DT < 0: inactive during dynamic relaxation
  bool birth_in_relaxation = false;       // BT < 0: birth time followed in relaxation, ignored after it
  // Card 3: penalty scale factors, contact thicknesses (0: the shells'), their scale factors.
  double sfs = 1, sfm = 1, sst = 0, mst = 0, sfst = 1, sfmt = 1, fsf = 1, vsf = 1;
  // Optional card A.
  int soft = 0;
  double sofscl = 0.1;
  double maxpar = 1.025;  // a node whose foot on the segment's plane is within (MAXPAR - 1) x its size counts as inside
  // Optional cards B and C.
  double penmax = 0;  // 0: the default (0.4 of the contact thickness, or of a solid segment's size)
  int ignore = 0;     // effective IGNORE (card C, MPP card, or *CONTROL_CONTACT)
  // _TIEBREAK OPTION (0: not a tiebreak). 1: a slave node that is in contact
  // at the start, or comes into contact, sticks to its segment for good.
  int tiebreak = 0;
  // _GENERAL (MPP card CPARM8): exclude beam-to-beam pairs of one part; consider spot-weld beams (ELFORM 9).
  bool skip_same_part_beams = false, spotweld_beams = false;
  bool single_surface() const { return kind == ContactKind::SingleSurface || kind == ContactKind::General; }
  bool tied() const {
    return kind == ContactKind::TiedNodesToSurface || kind == ContactKind::TiedSurfaceToSurface ||
           kind == ContactKind::TiedShellEdgeToSurface || kind == ContactKind::Spotweld;
  }
  bool two_way() const { return kind == ContactKind::SurfaceToSurface; }
  bool transducer() const { return kind == ContactKind::ForceTransducer; }
  // Never skipped (ties, spot welds, tiebreaks hold parts together).
  bool holds_together() const { return tied() || tiebreak != 0; }
};

struct ContactDefinitions {
  ContactControls controls;
  std::vector<ContactDefinition> contacts;
};

// Every *CONTACT_ record of the deck that the contact code runs. Throws
// DeckError listing every refused field value at once (file, line, keyword,
// field). `skip_sliding` leaves the sliding contacts out (ties stay).
ContactDefinitions read_contacts(const Deck& deck, bool skip_sliding);

// The contact options the solver runs (for the keyword support table).
bool contact_options_supported(const KeywordLayout& layout, std::string& why);
// Ties, tiebreaks and spot welds hold a model together: never skipped.
bool holds_parts_together(const KeywordLayout& layout);

}  // namespace rigkit::solver
