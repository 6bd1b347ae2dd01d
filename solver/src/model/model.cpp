#include "model/model.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <tsl/robin_map.h>

#include "curve/curve_table.hpp"
#include "model/block_factory.hpp"
#include "model/deck_records.hpp"
#include "model/rigid_part_mass.hpp"

#include "discrete/discrete.hpp"

namespace rigkit::solver {

int Model::part_index(int64_t id) const {
  for (size_t i = 0; i < parts.size(); ++i)
    if (parts[i].id == id) return int(i);
  return -1;
}

namespace {

struct DiscreteElements {
  std::vector<int64_t> id;
  std::vector<uint32_t> conn;  // 2 node rows per element
};

// *ELEMENT_DISCRETE is a generic keyword (no table): read its records by part.
tsl::robin_map<int64_t, DiscreteElements> discrete_by_part(const Deck& deck, const ResolvedModel& model) {
  tsl::robin_map<int64_t, DiscreteElements> out;
  std::vector<Diagnostic> problems;
  for (const Record& r : records_with_base(deck, "ELEMENT_DISCRETE")) {
    const int64_t pid = effective_id(deck, r, "pid", "part");
    const int64_t eid = effective_id(deck, r, "eid", "discrete");
    const auto n1 = model.nodes.find(effective_id(deck, r, "n1", "node"));
    const auto n2 = model.nodes.find(effective_id(deck, r, "n2", "node"));
    if (!n1 || !n2) {
      problems.push_back({Severity::Error, "dangling-reference", r.where(n1 ? "n2" : "n1"),
                          fmt::format("discrete element {} uses a node that is not defined", eid)});
      continue;
    }
    auto& d = out[pid];
    d.id.push_back(eid);
    d.conn.push_back(*n1);
    d.conn.push_back(*n2);
  }
  if (!problems.empty()) throw DeckError(std::move(problems));
  return out;
}

struct Hourglass {
  int ihq = 1;
  double qm = 0.1, q1 = 0, q2 = 0;
};

tsl::robin_map<int64_t, Hourglass> hourglass_cards(const Deck& deck) {
  tsl::robin_map<int64_t, Hourglass> out;
  for (const Record& r : records_with_base(deck, "HOURGLASS")) {
    Hourglass h;
    h.ihq = int(r.integer("ihq", 0));
    h.qm = r.real("qm", 0);
    h.q1 = r.real("q1", 0);
    h.q2 = r.real("q2", 0);
    out[effective_id(deck, r, "hgid", "hourglass")] = h;
  }
  return out;
}

// Per-part *PART fields the resolved part does not carry (HGID) and the
// section fields the resolved section does not carry (SHRF).
tsl::robin_map<int64_t, int64_t> part_hourglass_ids(const Deck& deck) {
  tsl::robin_map<int64_t, int64_t> out;
  for (const Record& r : records_with_base(deck, "PART"))
    if (r.value("pid")) out[effective_id(deck, r, "pid", "part")] = effective_id(deck, r, "hgid", "hourglass");
  return out;
}

tsl::robin_map<int64_t, double> shell_shear_factors(const Deck& deck) {
  tsl::robin_map<int64_t, double> out;
  for (const Record& r : records_with_base(deck, "SECTION_SHELL"))
    out[effective_id(deck, r, "secid", "section")] = r.real("shrf", 1.0);
  return out;
}

// *CONTROL_SHELL ISTUPD: any non-zero value updates shell thickness
// (LS-DYNA's 1 and its variants; rigkit does not tell them apart).
bool shell_thickness_update(const Deck& deck) {
  bool update = false;
  for (const Record& r : records_with_base(deck, "CONTROL_SHELL")) update = r.integer("istupd", 0) != 0;
  return update;
}

int nodes_per_element(SectionKind k) {
  switch (k) {
    case SectionKind::Shell: return 4;
    case SectionKind::Solid: return 8;
    case SectionKind::Beam: return 2;
    case SectionKind::Discrete: return 2;
    default: return 0;
  }
}

TableKind table_of(SectionKind k) {
  switch (k) {
    case SectionKind::Shell: return TableKind::Shell;
    case SectionKind::Solid: return TableKind::Solid;
    case SectionKind::Beam: return TableKind::Beam;
    case SectionKind::Tshell: return TableKind::Tshell;
    default: return TableKind::None;
  }
}

}  // namespace

Model build_model(const Deck& deck, ResolvedModel resolved, const Controls& controls, const CurveTable& curves) {
  Model m;
  m.resolved = std::move(resolved);
  const ResolvedModel& rm = m.resolved;
  const size_t n = rm.nodes.size();
  NodalArrays& na = m.nodes;
  na.x0 = rm.nodes.xyz;
  na.x = rm.nodes.xyz;
  for (auto* v : {&na.v, &na.a, &na.omega, &na.alpha, &na.f, &na.moment}) v->assign(3 * n, 0.0);
  na.mass.assign(n, 0.0);
  na.rotary.assign(n, 0.0);
  na.added_mass.assign(n, 0.0);
  m.rotational.assign(n, 0);
  m.node_parts.assign(n, {});

  // Elements of every part, by table.
  tsl::robin_map<int64_t, std::vector<ElementRef>> elements_of;
  for (TableKind k : {TableKind::Shell, TableKind::Solid, TableKind::Beam, TableKind::Tshell}) {
    const ResolvedElements& t = rm.elements(k);
    for (uint32_t row = 0; row < t.size(); ++row) elements_of[t.pid[row]].push_back({k, row});
  }
  auto discrete = discrete_by_part(deck, rm);
  const auto hourglass = hourglass_cards(deck);
  const auto part_hgid = part_hourglass_ids(deck);
  const auto shrf = shell_shear_factors(deck);
  const bool thickness_update = shell_thickness_update(deck);
  std::vector<Diagnostic> problems;

  for (const ResolvedPart& p : rm.parts) {
    ModelPart mp;
    mp.id = p.id;
    mp.title = p.title;
    const int part_row = int(m.parts.size());
    const ResolvedSection* sec = rm.section(p.section_id);
    const ResolvedMaterial* mat = rm.material(p.material_id);
    const auto& refs = elements_of.contains(p.id) ? elements_of.at(p.id) : std::vector<ElementRef>{};
    const DiscreteElements* disc = discrete.contains(p.id) ? &discrete.at(p.id) : nullptr;
    auto note_nodes = [&](const uint32_t* c, size_t count) {
      for (size_t k = 0; k < count; ++k) {
        if (c[k] == kNoNode) continue;
        auto& parts = m.node_parts[c[k]];
        if (parts.empty() || parts.back() != p.id) parts.push_back(p.id);
      }
    };
    for (const ElementRef& e : refs) note_nodes(rm.elements(e.kind).nodes(e.row), size_t(rm.elements(e.kind).stride));
    if (disc) note_nodes(disc->conn.data(), disc->conn.size());
    mp.elements = int64_t(refs.size() + (disc ? disc->id.size() : 0));
    if (!sec || !mat || mp.elements == 0) {
      mp.formulation = mp.elements == 0 ? "no elements" : "not run";
      m.parts.push_back(mp);
      continue;
    }
    if (is_rigid_material(*mat)) {
      mp.rigid = true;
      mp.formulation = "rigid (*MAT_RIGID)";
      mp.mass = lump_rigid_part_mass(rm, p, refs, na.mass.data());
      mp.bulk_modulus = make_part_material(deck, *mat, curves)->elastic().bulk();
      m.parts.push_back(mp);
      continue;
    }
    BlockInput in;
    in.part_id = p.id;
    in.elform = sec->elform;
    if (sec->kind != SectionKind::Discrete) in.material = make_part_material(deck, *mat, curves);
    const int npe = nodes_per_element(sec->kind);
    in.nodes_per_element = npe;
    const TableKind want = table_of(sec->kind);
    for (const ElementRef& e : refs) {
      const ResolvedElements& t = rm.elements(e.kind);
      if (e.kind != want) {
        problems.push_back({Severity::Error, "bad-reference", p.where,
                            fmt::format("part {} has a {} section but element {} is in another element table", p.id,
                                        sec->kind == SectionKind::Discrete ? "discrete" : "different", t.id[e.row])});
        break;
      }
      in.element_id.push_back(t.id[e.row]);
      const uint32_t* c = t.nodes(e.row);
      uint32_t last = c[0];
      for (int k = 0; k < npe; ++k) {
        // A blank column repeats the last node given (LS-DYNA's degenerate shapes: triangles, tetrahedra).
        const uint32_t node = k < t.stride && c[k] != kNoNode ? c[k] : last;
        in.conn.push_back(node);
        last = node;
      }
      if (sec->kind == SectionKind::Shell) {
        const bool own = !t.thickness.empty() && t.thickness[4 * e.row] > 0;
        for (int k = 0; k < 4; ++k) in.thickness.push_back(own ? t.thickness[4 * e.row + k] : sec->thickness[size_t(k)]);
      }
      if (sec->kind == SectionKind::Beam) in.orientation_node.push_back(t.stride > 2 ? c[2] : UINT32_MAX);
    }
    if (disc) {
      if (sec->kind != SectionKind::Discrete) {
        problems.push_back({Severity::Error, "bad-reference", p.where,
                            fmt::format("part {} has discrete elements but not a *SECTION_DISCRETE", p.id)});
        m.parts.push_back(mp);
        continue;
      }
      in.element_id = disc->id;
      in.conn = disc->conn;
    }
    in.nip = sec->nip > 0 ? sec->nip : 2;
    if (sec->kind == SectionKind::Shell && shrf.contains(sec->id)) in.shear_factor = shrf.at(sec->id) > 0 ? shrf.at(sec->id) : 1.0;
    in.marea = sec->marea;
    in.thickness_update = thickness_update;
    in.area = sec->area[0];
    in.hourglass_type = controls.ihq;
    in.hourglass_coefficient = controls.qh;
    in.q1 = controls.q1;
    in.q2 = controls.q2;
    if (auto h = part_hgid.find(p.id); h != part_hgid.end() && h->second != 0) {
      auto card = hourglass.find(h->second);
      if (card == hourglass.end()) {
        problems.push_back({Severity::Error, "dangling-reference", p.where,
                            fmt::format("part {}: *HOURGLASS {} is not defined", p.id, h->second)});
      } else {
        if (card->second.ihq > 0) in.hourglass_type = card->second.ihq;
        if (card->second.qm > 0) in.hourglass_coefficient = card->second.qm;
        if (card->second.q1 > 0) in.q1 = card->second.q1;
        if (card->second.q2 > 0) in.q2 = card->second.q2;
      }
    }
    auto block = make_part_block(deck, p, *sec, in, curves);
    mp.formulation = block->formulation();
    mp.viscous_hourglass = block->viscous_hourglass();
    const ElasticConstants ec = in.material ? in.material->elastic() : ElasticConstants{};
    if (ec.density > 0 && ec.youngs > 0) mp.wave_speed = std::max(ec.solid_wave_speed(), ec.bar_wave_speed());
    if (ec.youngs > 0 && ec.poisson < 0.5) mp.bulk_modulus = ec.bulk();
    // Mass of this block alone: the nodes' masses before and after it adds its share.
    std::vector<uint32_t> block_nodes(block->connectivity(), block->connectivity() + block->size() * size_t(block->nodes_per_element()));
    std::sort(block_nodes.begin(), block_nodes.end());
    block_nodes.erase(std::unique(block_nodes.begin(), block_nodes.end()), block_nodes.end());
    double before = 0, after = 0;
    for (uint32_t r : block_nodes) before += na.mass[r];
    block->add_lumped_mass(na.x0.data(), na.mass.data(), na.rotary.data());
    for (uint32_t r : block_nodes) after += na.mass[r];
    mp.mass = after - before;
    if (block->has_rotations())
      for (uint32_t r : block_nodes) m.rotational[r] = 1;
    mp.block = int(m.blocks.size());
    m.block_part.push_back(part_row);
    m.blocks.push_back(std::move(block));
    m.parts.push_back(mp);
  }
  if (!problems.empty()) throw DeckError(std::move(problems));

  // Lumped masses: *ELEMENT_MASS to its part (if any), *ELEMENT_INERTIA with
  // its tensor reduced to one isotropic rotary inertia (trace / 3).
  const PointMasses& pm = rm.point_masses;
  for (size_t i = 0; i < pm.size(); ++i) {
    na.mass[pm.node[i]] += pm.mass[i];
    m.point_mass += pm.mass[i];
    if (const int pi = m.part_index(pm.pid[i]); pi >= 0) m.parts[size_t(pi)].mass += pm.mass[i];
  }
  const PointInertias& pin = rm.point_inertias;
  for (size_t i = 0; i < pin.size(); ++i) {
    na.mass[pin.node[i]] += pin.mass[i];
    na.rotary[pin.node[i]] += pin.inertia[i].trace() / 3.0;
    m.rotational[pin.node[i]] = 1;
    m.point_mass += pin.mass[i];
  }
  if (pin.size() > 0)
    m.approximations.push_back(
        "*ELEMENT_INERTIA: the nodal rotary inertia is isotropic (the tensor's trace / 3); the off-diagonal terms and "
        "the anisotropy are not used by the nodal integration");
  // Springs are massless: their time step needs the nodal masses lumped by everything else.
  for (auto& b : m.blocks)
    if (auto* d = dynamic_cast<DiscreteBlock*>(b.get())) d->use_nodal_masses(na.mass.data(), na.rotary.data());
  m.gather.build(m.blocks, n);
  return m;
}

}  // namespace rigkit::solver
