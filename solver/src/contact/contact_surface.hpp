#pragma once
// The two sides of a contact as the search and the force loops see them:
// master segments with their contact half-thickness and penalty stiffness,
// and slave nodes with theirs.
//
// Penalty stiffness, SOFT = 0 (LS-DYNA Theory Manual, contact chapter;
// Hallquist, Goudreau & Benson 1985): a shell segment of area A and largest
// diagonal d in a material of bulk modulus K gets k = f K A / d, a solid's
// outer face k = f K A^2 / V with V the solid's volume, f = SLSFAC times
// SFS or SFM. A node's stiffness is the smallest of the segments around it
// (PENOPT = 1 takes the smaller of node and segment in each pair).
//
// Contact thickness: a shell's thickness counts for the automatic types
// always and for the others when *CONTROL_CONTACT SHLTHK asks (1: not on
// rigid parts; 2: on all); a solid face and a *SET_SEGMENT entry have none.
// The shell's true thickness is scaled by its *PART_CONTACT SFT (else by
// SFST/SFMT); single-surface contacts limit it to 0.4 x the shell's shortest
// edge unless *CONTROL_CONTACT SSTHK = 1; SST/MST replace it, and the part's
// OPTT replaces that (dynasupport.com, "Contact thickness"). *CONTROL_CONTACT
// card 3 gives the parts' defaults (TH, TH_SF, PEN_SF, SFRIC...). Each side
// keeps half of it, so a node touches a segment at the sum of both halves.
// A part's SSF (else PEN_SF) scales its penalty stiffness on either side.
#include <cstdint>
#include <string>
#include <vector>

#include "contact/contact_definition.hpp"
#include "model/model.hpp"
#include "model/segments.hpp"
#include "model/sets.hpp"

namespace rigkit::solver {

struct MasterSegments {
  std::vector<uint32_t> nodes;       // 4 node rows per segment (a triangle repeats its third)
  std::vector<double> half_thickness;
  std::vector<double> stiffness;     // SOFT = 0 penalty stiffness
  std::vector<double> size;          // characteristic length (shortest diagonal): depth limits
  std::vector<uint8_t> solid;        // 1: the face of a solid (one-sided), 0: a shell (two-sided)
  std::vector<int64_t> part;         // the part it belongs to (0: a *SET_SEGMENT entry on no part)
  // FS = -1: FS, FD, DC, VC of the segment's part (*PART_CONTACT), 4 a segment; empty otherwise.
  std::vector<double> friction;
  size_t size_count() const { return nodes.size() / 4; }
};

struct SlaveNodes {
  std::vector<uint32_t> rows;
  std::vector<double> half_thickness;
  std::vector<double> stiffness;     // SOFT = 0; +inf where the side has no segments (node sets)
  // The node's share of its segments' area, in segments (an interior node
  // of a quad mesh 1, an edge node 1/2, a corner 1/4; 1 for node sets):
  // a tie's springs scale with it, so a uniform traction stretches them uniformly.
  std::vector<double> area_share;
  double typical_size = 0;  // mean size of the side's segments (0: a node set): the search margin takes the finer side
  // _GENERAL: node pairs joined by a beam (a node's own beam is its neighbourhood, not something it hits).
  std::vector<uint32_t> links;
};

// _GENERAL's edges: beams and the shells' free edges, each a capsule of its
// radius about the line between its two nodes (a free shell edge's radius is
// the shell's contact half-thickness: the rounded edge).
struct ContactEdges {
  std::vector<uint32_t> nodes;  // 2 node rows an edge
  std::vector<double> radius;
  std::vector<double> stiffness;  // SOFT = 0: a beam's SLSFAC K A / L, a shell edge its shell's segment stiffness
  std::vector<int64_t> part;
  std::vector<uint8_t> beam;      // 1: a beam element, 0: a free shell edge
  // Node pairs one segment edge or one beam apart: two edges that touch or
  // are joined by one of these are neighbours, not something one can hit.
  std::vector<uint32_t> mesh_links;
  size_t size() const { return radius.size(); }
};

struct ContactSides {
  MasterSegments master;   // segments the slave nodes are checked against
  SlaveNodes slave;
  // Two-way contacts: the master side's nodes against the slave side's
  // segments. Ties: the slave side's segments (their areas share the springs).
  MasterSegments slave_segments;
  SlaveNodes master_nodes;
  ContactEdges edges;  // _GENERAL only
  int64_t beams = 0;   // _GENERAL: beam elements taken in
};

// The node rows of one side of contact c (a transducer's sides), sorted.
// Throws DeckError for an undefined or empty side.
std::vector<uint32_t> side_node_rows(const Deck& deck, const Model& model, const SetIndex& sets, const ContactDefinition& c,
                                     const ContactControls& controls, const ContactSide& side);

// Builds the sides of contact c. Throws DeckError for an undefined or empty
// side (with its location). Rigid parts count as any other.
ContactSides build_sides(const Deck& deck, const Model& model, const SetIndex& sets, const ContactDefinition& c,
                         const ContactControls& controls);

}  // namespace rigkit::solver
