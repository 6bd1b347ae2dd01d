#include "model/segments.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>

#include "model/deck_records.hpp"

namespace rigkit::solver {

namespace {

Diagnostic dangling(Location where, std::string message) {
  return Diagnostic{Severity::Error, "dangling-reference", std::move(where), std::move(message)};
}

struct FaceKeyHash {
  size_t operator()(const std::array<uint32_t, 4>& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t v : k) h = (h ^ v) * 1099511628211ull;
    return size_t(h ^ (h >> 29));
  }
};

}  // namespace

SegmentSets segment_sets(const Deck& deck, const ResolvedModel& rm, std::vector<Diagnostic>& problems) {
  SegmentSets out;
  const SpaceId node_space = deck.schema().space("node");
  for (const Record& r : records_with_base(deck, "SET_SEGMENT")) {
    const int64_t sid = effective_id(deck, r, "sid", "set_segment");
    const Keyword& kw = r.keyword();
    if (!std::all_of(kw.layout->options.begin(), kw.layout->options.end(), [](const std::string& o) { return o == "TITLE"; })) {
      out.unreadable[sid] = r.where("sid");
      continue;
    }
    const int64_t offset = deck.id_offset(r.ref().file, node_space);
    SegmentSurface& s = out.sets[sid];
    for (const Card& c : r.cards()) {
      const CardDef& def = r.definition(c);
      if (def.name != "list") continue;
      uint32_t rows[4];
      int given = 0;
      bool ok = true;
      for (const char* f : {"n1", "n2", "n3", "n4"}) {
        const Value* v = card_value(def, c, f);
        const int64_t written = v ? v->as_int(0) : 0;
        if (written == 0) {
          // A blank N4 makes a triangle (N4 = N3); a blank N1..N3 is not a segment.
          if (given == 3) rows[given++] = rows[2];
          else ok = false;
          break;
        }
        const auto row = rm.nodes.find(written + offset);
        if (!row) {
          problems.push_back(dangling(r.where("sid"), fmt::format("segment set {}: node {} is not defined", sid, written + offset)));
          ok = false;
          break;
        }
        rows[given++] = *row;
      }
      if (ok && given == 4) s.nodes.insert(s.nodes.end(), rows, rows + 4);
    }
  }
  return out;
}

void append_shell_segment(const ResolvedElements& shells, size_t e, SegmentSurface& out) {
  const uint32_t* c = shells.nodes(e);
  uint32_t last = c[0];
  for (int k = 0; k < 4; ++k) {
    const uint32_t n = k < shells.stride && c[k] != kNoNode ? c[k] : last;
    out.nodes.push_back(n);
    last = n;
  }
}

SegmentSurface shell_segments(const ResolvedModel& rm, const std::vector<int64_t>& parts,
                              std::vector<SegmentSource>* sources) {
  SegmentSurface s;
  const ResolvedElements& shells = rm.elements(TableKind::Shell);
  for (size_t e = 0; e < shells.size(); ++e) {
    if (!std::binary_search(parts.begin(), parts.end(), shells.pid[e])) continue;
    append_shell_segment(shells, e, s);
    if (sources) sources->push_back({TableKind::Shell, uint32_t(e), shells.pid[e]});
  }
  return s;
}

SegmentSurface solid_faces(const ResolvedModel& rm, const std::vector<int64_t>& parts,
                           std::vector<SegmentSource>* sources) {
  // LS-DYNA's hexahedron: 1-2-3-4 one end, 5-6-7-8 the other; these six
  // faces have outward normals for a positive volume (checked below against
  // the centroid anyway, so an inverted element still faces out).
  static constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  const ResolvedElements& solids = rm.elements(TableKind::Solid);
  struct Face {
    std::array<uint32_t, 4> nodes;
    uint32_t element;
    int count;
  };
  std::vector<Face> faces;
  tsl::robin_map<std::array<uint32_t, 4>, uint32_t, FaceKeyHash> index;
  const double* x = rm.nodes.xyz.data();
  for (size_t e = 0; e < solids.size(); ++e) {
    if (!std::binary_search(parts.begin(), parts.end(), solids.pid[e])) continue;
    const uint32_t* c = solids.nodes(e);
    const int corners = std::min(solids.stride, 8);
    double centroid[3] = {0, 0, 0};
    for (int k = 0; k < corners; ++k)
      for (int d = 0; d < 3; ++d) centroid[d] += x[3 * size_t(c[k]) + size_t(d)] / corners;
    for (const auto& f : kFaces) {
      // Distinct corners in order: a collapsed corner (wedge, tetrahedron) drops out.
      std::array<uint32_t, 4> n{};
      int m = 0;
      for (int k : f) {
        const uint32_t r = c[k];
        if (r == kNoNode) continue;
        if (m > 0 && (n[size_t(m - 1)] == r || n[0] == r)) continue;
        n[size_t(m++)] = r;
      }
      if (m < 3) continue;
      if (m == 3) n[3] = n[2];
      // Outward: the area vector (x3 - x1) x (x4 - x2) points away from the centroid.
      double d1[3], d2[3], mid[3];
      for (int d = 0; d < 3; ++d) {
        d1[d] = x[3 * size_t(n[2]) + size_t(d)] - x[3 * size_t(n[0]) + size_t(d)];
        d2[d] = x[3 * size_t(n[3]) + size_t(d)] - x[3 * size_t(n[1]) + size_t(d)];
        mid[d] = 0.25 * (x[3 * size_t(n[0]) + size_t(d)] + x[3 * size_t(n[1]) + size_t(d)] +
                         x[3 * size_t(n[2]) + size_t(d)] + x[3 * size_t(n[3]) + size_t(d)]) - centroid[d];
      }
      const double a[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
      if (a[0] * mid[0] + a[1] * mid[1] + a[2] * mid[2] < 0) {
        if (m == 3) n = {n[0], n[2], n[1], n[1]};
        else n = {n[0], n[3], n[2], n[1]};
      }
      std::array<uint32_t, 4> key = n;
      std::sort(key.begin(), key.end());
      auto [it, fresh] = index.try_emplace(key, uint32_t(faces.size()));
      if (fresh) faces.push_back({n, uint32_t(e), 1});
      else ++faces[it->second].count;
    }
  }
  SegmentSurface s;
  for (const Face& f : faces) {
    if (f.count != 1) continue;  // shared by two solids: inside the body
    s.nodes.insert(s.nodes.end(), f.nodes.begin(), f.nodes.end());
    if (sources) sources->push_back({TableKind::Solid, f.element, solids.pid[f.element]});
  }
  return s;
}

}  // namespace rigkit::solver
