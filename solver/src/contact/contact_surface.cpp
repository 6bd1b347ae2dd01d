#include "contact/contact_surface.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

#include "model/deck_records.hpp"
#include "rigkit/core/affine.hpp"
#include "rigkit/core/records.hpp"

namespace rigkit::solver {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 at(const double* x, uint32_t r) { return {x[3 * size_t(r)], x[3 * size_t(r) + 1], x[3 * size_t(r) + 2]}; }
V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }

struct Builder {
  const Deck& deck;
  const Model& model;
  const SetIndex& sets;
  const ContactDefinition& c;
  const ContactControls& controls;
  std::vector<Diagnostic> problems;

  const ResolvedModel& rm() const { return model.resolved; }
  const double* x0() const { return rm().nodes.xyz.data(); }

  void problem(const Location& where, std::string message) {
    problems.push_back(Diagnostic{Severity::Error, "bad-input", where, fmt::format("contact {} ({}): {}", c.id, c.title, message)});
  }

  bool part_rigid(int64_t pid) const {
    const int i = model.part_index(pid);
    return i >= 0 && model.parts[size_t(i)].rigid;
  }
  double bulk(int64_t pid, const Location& where) {
    const int i = model.part_index(pid);
    const double k = i >= 0 ? model.parts[size_t(i)].bulk_modulus : 0;
    if (!(k > 0)) problem(where, fmt::format("part {} has no material with a bulk modulus, so its contact stiffness is undefined", pid));
    return k;
  }
  bool thickness_counts(int64_t pid) const {
    if (c.automatic || c.tied() || controls.shlthk == 2) return true;  // a tie's tolerance needs the real thickness
    return controls.shlthk == 1 && !part_rigid(pid);
  }
  double shell_thickness(uint32_t e, int64_t pid) const {
    const ResolvedElements& shells = rm().elements(TableKind::Shell);
    if (!shells.thickness.empty() && shells.thickness[4 * size_t(e)] > 0) {
      double t = 0;
      for (int k = 0; k < 4; ++k) t += shells.thickness[4 * size_t(e) + size_t(k)] / 4;
      return t;
    }
    const ResolvedPart* p = rm().part(pid);
    const ResolvedSection* s = p ? rm().section(p->section_id) : nullptr;
    if (!s) return 0;
    return (s->thickness[0] + s->thickness[1] + s->thickness[2] + s->thickness[3]) / 4;
  }
  // Volume of a solid from its outer faces (divergence theorem).
  double solid_volume(uint32_t e) const {
    static constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    const ResolvedElements& solids = rm().elements(TableKind::Solid);
    const uint32_t* n = solids.nodes(e);
    double v = 0;
    for (const auto& f : kFaces) {
      const V3 a = at(x0(), n[f[0]]), b = at(x0(), n[f[1]]), cc = at(x0(), n[f[2]]), d = at(x0(), n[f[3]]);
      const V3 area = cross(sub(cc, a), sub(d, b));
      const V3 mid{(a.x + b.x + cc.x + d.x) / 4, (a.y + b.y + cc.y + d.y) / 4, (a.z + b.z + cc.z + d.z) / 4};
      v += dot(mid, area) / 2;
    }
    return std::abs(v) / 3;
  }

  std::vector<int64_t> parts_of(const ContactSide& s) {
    std::vector<int64_t> parts;
    if (s.kind == SideKind::Part) {
      parts.push_back(s.id);
      if (!rm().part(s.id)) problem(s.where, fmt::format("part {} is not defined", s.id));
    } else if (s.kind == SideKind::All) {
      for (const ResolvedPart& p : rm().parts) parts.push_back(p.id);
    } else {
      const auto* members = sets.part_set(s.id);
      if (!members) {
        problem(s.where, fmt::format("part set {} is not defined", s.id));
        return parts;
      }
      if (s.kind == SideKind::ExemptPartSet) {
        for (const ResolvedPart& p : rm().parts)
          if (!std::binary_search(members->begin(), members->end(), p.id)) parts.push_back(p.id);
      } else {
        parts = *members;
      }
    }
    std::sort(parts.begin(), parts.end());
    return parts;
  }

  std::vector<uint32_t> shell_set(const ContactSide& s) {
    std::vector<int64_t> ids;
    bool found = false;
    const SpaceId space = deck.schema().space("shell");
    for (const Record& r : records_with_base(deck, "SET_SHELL")) {
      if (effective_id(deck, r, "sid", "set_shell") != s.id) continue;
      found = true;
      const Keyword& kw = r.keyword();
      for (const std::string& o : kw.layout->options)
        if (o != "TITLE" && o != "LIST") {
          problem(r.where("sid"), fmt::format("*SET_SHELL_{} is not read by the contact code (plain lists are)", o));
          return {};
        }
      const int64_t offset = deck.id_offset(r.ref().file, space);
      for (const Card& cd : r.cards()) {
        const CardDef& def = r.definition(cd);
        if (def.name != "list") continue;
        for (const char* f : {"id1", "id2", "id3", "id4", "id5", "id6", "id7", "id8"})
          if (const Value* v = card_value(def, cd, f); v && v->as_int(0) != 0) ids.push_back(v->as_int(0) + offset);
      }
    }
    if (!found) problem(s.where, fmt::format("shell set {} is not defined", s.id));
    const ResolvedElements& shells = rm().elements(TableKind::Shell);
    tsl::robin_map<int64_t, uint32_t> row;
    for (size_t e = 0; e < shells.size(); ++e) row.emplace(shells.id[e], uint32_t(e));
    std::vector<uint32_t> rows;
    for (int64_t id : ids) {
      auto it = row.find(id);
      if (it == row.end()) problem(s.where, fmt::format("shell set {}: shell {} is not defined", s.id, id));
      else rows.push_back(it->second);
    }
    return rows;
  }

  // *PART_CONTACT's values of a part, *CONTROL_CONTACT card 3's defaults
  // where it has none (a zero OPTT, SFT or SSF is not given).
  struct PartContact {
    double fs = 0, fd = 0, dc = 0, vc = 0, optt = 0, sft = 0, ssf = 1;
  };
  tsl::robin_map<int64_t, PartContact> part_contacts;  // as resolved, defaults applied
  PartContact default_part_contact;
  bool part_contacts_read = false;
  PartContact with_defaults(PartContact p) const {
    if (!(p.optt > 0)) p.optt = controls.th;
    if (!(p.sft > 0)) p.sft = controls.th_sf;
    if (!(p.ssf > 0)) p.ssf = controls.pen_sf > 0 ? controls.pen_sf : 1;
    return p;
  }
  const PartContact& part_contact(int64_t pid) {
    if (!part_contacts_read) {
      part_contacts_read = true;
      default_part_contact = with_defaults(PartContact{controls.sfric, controls.dfric, controls.edc, controls.vfc, 0, 0, 0});
      for (const Record& r : records_with_base(deck, "PART"))
        if (has_option(r.keyword(), "CONTACT") && r.value("pid"))
          part_contacts[effective_id(deck, r, "pid", "part")] =
              with_defaults(PartContact{r.real("fs", 0), r.real("fd", 0), r.real("dc", 0), r.real("vc", 0),
                                        r.real("optt", 0), r.real("sft", 0), r.real("ssf", 0)});
    }
    auto it = part_contacts.find(pid);
    return it != part_contacts.end() ? it->second : default_part_contact;
  }

  // What the contact card says of one side: SST/MST, SLSFAC x SFS/SFM, SFST/SFMT.
  struct SideFactors {
    double own_thickness = 0, penalty_scale = 1, thickness_scale = 1;
  };

  // A shell's contact thickness (see the header for the order of the rules).
  double contact_thickness(const uint32_t* n, const SegmentSource& src, int64_t pid, const SideFactors& f) {
    const PartContact& pc = part_contact(pid);
    double t = shell_thickness(src.element, src.part) * (pc.sft > 0 ? pc.sft : f.thickness_scale);
    if (c.single_surface() && controls.ssthk == 0) {
      double shortest = kInf;
      for (int a = 0; a < 4; ++a) {
        const uint32_t p = n[a], q = n[(a + 1) % 4];
        if (p != q) shortest = std::min(shortest, norm(sub(at(x0(), p), at(x0(), q))));
      }
      t = std::min(t, 0.4 * shortest);
    }
    if (f.own_thickness > 0) t = f.own_thickness;
    if (pc.optt > 0) t = pc.optt;
    return t;
  }

  // Adds one segment with its thickness and stiffness.
  void add(MasterSegments& out, const uint32_t* n, const SegmentSource& src, const SideFactors& f, const Location& where) {
    const V3 a = at(x0(), n[0]), b = at(x0(), n[1]), cc = at(x0(), n[2]), d = at(x0(), n[3]);
    const double area = 0.5 * norm(cross(sub(cc, a), sub(d, b)));
    const double d13 = norm(sub(cc, a)), d24 = n[3] == n[2] ? norm(sub(cc, b)) : norm(sub(d, b));
    const double diag = std::max(d13, d24);
    double k = 0, half = 0;
    bool solid = false;
    int64_t pid = src.part;
    if (pid == 0 && !model.node_parts[n[0]].empty()) pid = model.node_parts[n[0]].front();  // *SET_SEGMENT: the part at its first node
    const double scale = f.penalty_scale * (pid != 0 ? part_contact(pid).ssf : 1.0);
    if (src.table == TableKind::Solid) {
      solid = true;
      const double v = solid_volume(src.element);
      k = v > 0 ? scale * bulk(src.part, where) * area * area / v : 0;
    } else {
      k = diag > 0 && pid != 0 ? scale * bulk(pid, where) * area / diag : 0;
      if (src.table == TableKind::Shell && thickness_counts(src.part)) half = 0.5 * contact_thickness(n, src, src.part, f);
      else if (f.own_thickness > 0) half = 0.5 * f.own_thickness;
    }
    if (!(area > 0)) return;  // a collapsed segment cannot be touched
    out.nodes.insert(out.nodes.end(), n, n + 4);
    out.half_thickness.push_back(half);
    out.stiffness.push_back(k);
    out.size.push_back(std::min(d13, d24));
    out.solid.push_back(solid ? 1 : 0);
    out.part.push_back(pid);
    if (c.part_friction) {
      const PartContact pc = pid != 0 ? part_contact(pid) : PartContact{};
      out.friction.insert(out.friction.end(), {pc.fs, pc.fd, pc.dc, pc.vc});
    }
  }

  // A *DEFINE_BOX is written in its file's frame: the point is taken there.
  struct Box {
    double lo[3], hi[3];
    Affine from_root;
  };
  tsl::robin_map<int64_t, Box> boxes;
  bool boxes_read = false;
  bool in_box(int64_t box, V3 p, const Location& where) {
    if (box == 0) return true;
    if (!boxes_read) read_boxes();
    auto it = boxes.find(box);
    if (it == boxes.end()) {
      problem(where, fmt::format("box {} is not defined", box));
      boxes[box] = Box{{-kInf, -kInf, -kInf}, {kInf, kInf, kInf}, Affine::identity()};
      return true;
    }
    const Box& b = it->second;
    const Vec3 q = b.from_root.point(Vec3{p.x, p.y, p.z});
    for (size_t d = 0; d < 3; ++d)
      if (q[d] < b.lo[d] || q[d] > b.hi[d]) return false;
    return true;
  }
  void read_boxes() {
    boxes_read = true;
    for (const Record& r : records_with_base(deck, "DEFINE_BOX")) {
      if (has_option(r.keyword(), "LOCAL")) {
        problem(r.where("boxid"), "*DEFINE_BOX_LOCAL is not read by the contact code");
        continue;
      }
      const FileFrame& frame = rm().frames.at(size_t(r.ref().file));
      Box b{{r.real("xmn"), r.real("ymn"), r.real("zmn")}, {r.real("xmx"), r.real("ymx"), r.real("zmx")},
            frame.to_root.inverse()};
      boxes[effective_id(deck, r, "boxid", "box")] = b;
    }
  }

  MasterSegments segments_of(const ContactSide& s, const SideFactors& f) {
    MasterSegments out;
    SegmentSurface surf;
    std::vector<SegmentSource> src;
    if (s.kind == SideKind::NodeSet) return out;
    if (s.kind == SideKind::SegmentSet) {
      SegmentSets all = segment_sets(deck, rm(), problems);
      if (all.unreadable.count(s.id)) {
        problem(s.where, fmt::format("segment set {} is not a plain list (only *SET_SEGMENT and _TITLE are read)", s.id));
        return out;
      }
      auto it = all.sets.find(s.id);
      if (it == all.sets.end()) {
        problem(s.where, fmt::format("segment set {} is not defined", s.id));
        return out;
      }
      surf = it->second;
      src.assign(surf.size(), SegmentSource{});
    } else if (s.kind == SideKind::ShellSet) {
      const ResolvedElements& shells = rm().elements(TableKind::Shell);
      for (uint32_t e : shell_set(s)) {
        append_shell_segment(shells, e, surf);
        src.push_back({TableKind::Shell, e, shells.pid[e]});
      }
    } else {
      const std::vector<int64_t> parts = parts_of(s);
      surf = shell_segments(rm(), parts, &src);
      std::vector<SegmentSource> solid_src;
      SegmentSurface faces = solid_faces(rm(), parts, &solid_src);
      surf.nodes.insert(surf.nodes.end(), faces.nodes.begin(), faces.nodes.end());
      src.insert(src.end(), solid_src.begin(), solid_src.end());
    }
    for (size_t k = 0; k < surf.size(); ++k) {
      const uint32_t* n = &surf.nodes[4 * k];
      if (s.box != 0) {
        V3 mid;
        for (int i = 0; i < 4; ++i) {
          const V3 p = at(x0(), n[i]);
          mid = {mid.x + p.x / 4, mid.y + p.y / 4, mid.z + p.z / 4};
        }
        if (!in_box(s.box, mid, s.where)) continue;
      }
      add(out, n, src[k], f, s.where);
    }
    return out;
  }

  // The nodes of a side: a node set's members, or the nodes of its segments
  // (each with the largest half-thickness and the smallest stiffness around it).
  SlaveNodes nodes_of(const ContactSide& s, const MasterSegments& segs, const SideFactors& f) {
    SlaveNodes out;
    if (s.kind == SideKind::NodeSet) {
      const auto* members = sets.node_set(s.id);
      if (!members) {
        problem(s.where, fmt::format("node set {} is not defined", s.id));
        return out;
      }
      for (int64_t id : *members) {
        auto row = rm().nodes.find(id);
        if (!row) {
          problem(s.where, fmt::format("node set {}: node {} is not defined", s.id, id));
          continue;
        }
        if (!in_box(s.box, at(x0(), *row), s.where)) continue;
        out.rows.push_back(*row);
        out.half_thickness.push_back(0.5 * f.own_thickness);
        out.stiffness.push_back(kInf);
        out.area_share.push_back(1.0);
      }
      return out;
    }
    tsl::robin_map<uint32_t, uint32_t> slot;
    for (double size : segs.size) out.typical_size += size / double(segs.size_count());
    for (size_t k = 0; k < segs.size_count(); ++k) {
      const bool triangle = segs.nodes[4 * k + 3] == segs.nodes[4 * k + 2];
      for (int i = 0; i < 4; ++i) {
        const uint32_t r = segs.nodes[4 * k + size_t(i)];
        if (i == 3 && triangle) continue;
        auto [it, fresh] = slot.try_emplace(r, uint32_t(out.rows.size()));
        if (fresh) {
          out.rows.push_back(r);
          out.half_thickness.push_back(segs.half_thickness[k]);
          out.stiffness.push_back(segs.stiffness[k]);
          out.area_share.push_back(0);
        } else {
          out.half_thickness[it->second] = std::max(out.half_thickness[it->second], segs.half_thickness[k]);
          out.stiffness[it->second] = std::min(out.stiffness[it->second], segs.stiffness[k]);
        }
        out.area_share[it->second] += triangle ? 1.0 / 3.0 : 0.25;
      }
    }
    return out;
  }

  // _GENERAL: the side's beams (as capsules, and their nodes as slave
  // nodes) and its shells' free edges, with the node pairs one segment edge
  // or beam apart.
  void add_beams_and_edges(const ContactSide& s, const SideFactors& f, const MasterSegments& segs, SlaveNodes& slave,
                           ContactEdges& edges, int64_t& beam_count) {
    auto key = [](uint32_t p, uint32_t q) { return (uint64_t(std::min(p, q)) << 32) | std::max(p, q); };
    tsl::robin_map<uint64_t, uint32_t> shell_uses;
    std::vector<std::pair<uint64_t, uint32_t>> order;  // edge, its first segment (in segment order: deterministic)
    for (size_t k = 0; k < segs.size_count(); ++k) {
      const uint32_t* n = &segs.nodes[4 * k];
      for (int a = 0; a < 4; ++a) {
        const uint32_t p = n[a], q = n[(a + 1) % 4];
        if (p == q) continue;
        auto [it, fresh] = shell_uses.try_emplace(key(p, q), 0u);
        if (fresh) {
          order.emplace_back(key(p, q), uint32_t(k));
          edges.mesh_links.insert(edges.mesh_links.end(), {p, q});
        }
        if (!segs.solid[k]) ++it.value();
      }
    }
    for (const auto& [e, k] : order) {
      if (shell_uses.at(e) != 1 || segs.solid[k]) continue;
      edges.nodes.insert(edges.nodes.end(), {uint32_t(e >> 32), uint32_t(e & 0xffffffffu)});
      edges.radius.push_back(segs.half_thickness[k]);
      edges.stiffness.push_back(segs.stiffness[k]);
      edges.part.push_back(segs.part[k]);
      edges.beam.push_back(0);
    }
    if (s.kind != SideKind::Part && s.kind != SideKind::PartSet && s.kind != SideKind::All && s.kind != SideKind::ExemptPartSet)
      return;
    const std::vector<int64_t> parts = parts_of(s);
    const ResolvedElements& beams = rm().elements(TableKind::Beam);
    tsl::robin_map<uint32_t, uint32_t> slot;
    for (size_t i = 0; i < slave.rows.size(); ++i) slot.emplace(slave.rows[i], uint32_t(i));
    for (size_t e = 0; e < beams.size(); ++e) {
      const int64_t pid = beams.pid[e];
      if (!std::binary_search(parts.begin(), parts.end(), pid)) continue;
      const ResolvedPart* part = rm().part(pid);
      const ResolvedSection* sec = part ? rm().section(part->section_id) : nullptr;
      if (!sec || sec->elform == 6) continue;              // discrete beams are springs, not bodies
      if (sec->elform == 9 && !c.spotweld_beams) continue;  // spot-weld beams only with CPARM8 = 2 (as LS-DYNA)
      const double area = 0.5 * (sec->area[0] + sec->area[1]);
      if (!(area > 0)) {
        problem(s.where, fmt::format("beam part {} has no cross-section area ({}), so its contact radius is undefined", pid,
                                     sec->area_missing));
        continue;
      }
      const uint32_t p = beams.nodes(e)[0], q = beams.nodes(e)[1];
      const double length = norm(sub(at(x0(), p), at(x0(), q)));
      if (!(length > 0)) continue;
      const PartContact& pc = part_contact(pid);
      // The radius of a circle of the section's area (OPTT: the contact diameter).
      const double radius = pc.optt > 0 ? 0.5 * pc.optt : std::sqrt(area / std::numbers::pi) * (pc.sft > 0 ? pc.sft : f.thickness_scale);
      const double k = f.penalty_scale * pc.ssf * bulk(pid, s.where) * area / length;
      ++beam_count;
      edges.nodes.insert(edges.nodes.end(), {p, q});
      edges.radius.push_back(radius);
      edges.stiffness.push_back(k);
      edges.part.push_back(pid);
      edges.beam.push_back(1);
      edges.mesh_links.insert(edges.mesh_links.end(), {p, q});
      slave.links.insert(slave.links.end(), {p, q});
      for (uint32_t r : {p, q}) {
        auto [it, fresh] = slot.try_emplace(r, uint32_t(slave.rows.size()));
        if (fresh) {
          slave.rows.push_back(r);
          slave.half_thickness.push_back(radius);
          slave.stiffness.push_back(k);
          slave.area_share.push_back(1.0);
        } else {
          slave.half_thickness[it->second] = std::max(slave.half_thickness[it->second], radius);
          slave.stiffness[it->second] = std::min(slave.stiffness[it->second], k);
        }
      }
    }
  }
};

}  // namespace

std::vector<uint32_t> side_node_rows(const Deck& deck, const Model& model, const SetIndex& sets, const ContactDefinition& c,
                                     const ContactControls& controls, const ContactSide& side) {
  Builder b{deck, model, sets, c, controls, {}, {}};
  const MasterSegments segs = b.segments_of(side, {});
  std::vector<uint32_t> rows = b.nodes_of(side, segs, {}).rows;
  if (b.problems.empty() && rows.empty()) b.problem(side.where, "the side has no nodes");
  if (!b.problems.empty()) throw DeckError(std::move(b.problems));
  std::sort(rows.begin(), rows.end());
  return rows;
}

ContactSides build_sides(const Deck& deck, const Model& model, const SetIndex& sets, const ContactDefinition& c,
                         const ContactControls& controls) {
  Builder b{deck, model, sets, c, controls, {}, {}};
  ContactSides out;
  const Builder::SideFactors fs{c.sst, controls.slsfac * c.sfs, c.sfst}, fm{c.mst, controls.slsfac * c.sfm, c.sfmt};
  out.master = b.segments_of(c.master, fm);
  MasterSegments slave_side = b.segments_of(c.slave, fs);
  out.slave = b.nodes_of(c.slave, slave_side, fs);
  if (c.kind == ContactKind::General) b.add_beams_and_edges(c.slave, fs, out.master, out.slave, out.edges, out.beams);
  if (c.two_way()) out.master_nodes = b.nodes_of(c.master, out.master, fm);
  if (c.two_way() || c.tied()) out.slave_segments = std::move(slave_side);
  if (b.problems.empty()) {
    // _GENERAL may be beams only: they meet edge to edge.
    if (out.master.size_count() == 0 && out.edges.size() == 0) b.problem(c.master.where, "the master side has no segments");
    if (out.slave.rows.empty()) b.problem(c.slave.where, "the slave side has no nodes");
  }
  if (!b.problems.empty()) throw DeckError(std::move(b.problems));
  return out;
}

}  // namespace rigkit::solver
