#pragma once
// Surface segments as the airbags and the contacts need them: quadrilaterals
// of four node rows (a triangle repeats its third node), from *SET_SEGMENT,
// from the shells of a list of parts, or from the outer faces of solids.
#include <cstddef>
#include <cstdint>
#include <tsl/robin_map.h>
#include <vector>

#include "rigkit/core/deck.hpp"
#include "rigkit/core/diagnostics.hpp"
#include "rigkit/core/resolve.hpp"

namespace rigkit::solver {

struct SegmentSurface {
  std::vector<uint32_t> nodes;  // 4 node rows per segment
  size_t size() const { return nodes.size() / 4; }
};

// Where each segment came from (contacts need thickness and stiffness).
struct SegmentSource {
  TableKind table = TableKind::None;  // Shell or Solid; None for a *SET_SEGMENT entry
  uint32_t element = 0;               // row in that table
  int64_t part = 0;                   // part ID, 0 for a *SET_SEGMENT entry
};

// *SET_SEGMENT (and _TITLE) by effective ID. Sets in a form this reader does
// not expand (_ADD, _GENERAL, ...) are listed with their location instead.
struct SegmentSets {
  tsl::robin_map<int64_t, SegmentSurface> sets;
  tsl::robin_map<int64_t, Location> unreadable;
};
SegmentSets segment_sets(const Deck& deck, const ResolvedModel& rm, std::vector<Diagnostic>& problems);

// Appends shell e as a segment (a blank fourth node repeats the third).
void append_shell_segment(const ResolvedElements& shells, size_t e, SegmentSurface& out);

// Segments of the shells whose part is in `parts` (sorted), in table order;
// `sources` (if given) gets one entry per segment.
SegmentSurface shell_segments(const ResolvedModel& rm, const std::vector<int64_t>& parts,
                              std::vector<SegmentSource>* sources = nullptr);
// The faces of the solids of `parts` (sorted) that no other of those solids
// shares, numbered so that their normal points out of the solid.
SegmentSurface solid_faces(const ResolvedModel& rm, const std::vector<int64_t>& parts,
                           std::vector<SegmentSource>* sources = nullptr);

}  // namespace rigkit::solver
