#include "thermal/thermal_loads.hpp"

#include <algorithm>
#include <cstring>
#include <fmt/format.h>

#include "curve/curve_table.hpp"
#include "model/block_factory.hpp"
#include "model/deck_records.hpp"
#include "thermal/temperature_receiver.hpp"

namespace rigkit::solver {

namespace {

Diagnostic dangling(Location where, std::string message) {
  return Diagnostic{Severity::Error, "dangling-reference", std::move(where), std::move(message)};
}

}  // namespace

ThermalLoads ThermalLoads::build(const Deck& deck, const Model& model, const SetIndex& sets, const CurveTable& curves) {
  ThermalLoads out;
  std::vector<Diagnostic> problems;
  const ResolvedModel& rm = model.resolved;
  const size_t n = rm.nodes.size();
  auto rows_of = [&](const Record& r, const char* field, std::vector<uint32_t>& rows) -> bool {
    const int64_t sid = effective_id(deck, r, field, "set_node");
    const auto* members = sets.node_set(sid);
    if (!members) {
      problems.push_back(dangling(r.where(field), fmt::format("node set {} is not defined", sid)));
      return false;
    }
    for (int64_t id : *members)
      if (auto row = rm.nodes.find(id)) rows.push_back(*row);  // IDs without a node: gaps of a _GENERATE range
    return true;
  };
  auto curve_of = [&](const Record& r, const char* field, CurveRef& c) {
    const int64_t lcid = effective_id(deck, r, field, "curve");
    if (lcid == 0) return;
    try {
      c = curve_ref(deck, curves, lcid, r.where(field), 0, 0, 0);  // a temperature: no unit factor applied
    } catch (const DeckError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  };
  for (const Record& r : records_with_base(deck, "LOAD_THERMAL_VARIABLE")) {
    Load l;
    std::vector<uint32_t> exempt;
    if (r.integer("nsidex", 0) != 0 && !rows_of(r, "nsidex", exempt)) continue;
    std::sort(exempt.begin(), exempt.end());
    if (r.integer("nsid", 0) != 0) {
      if (!rows_of(r, "nsid", l.main.rows)) continue;
    } else {
      for (uint32_t i = 0; i < n; ++i) l.main.rows.push_back(i);
    }
    // Exempted nodes take the exempt temperature even when NSID lists them.
    l.main.rows.erase(std::remove_if(l.main.rows.begin(), l.main.rows.end(),
                                     [&](uint32_t row) { return std::binary_search(exempt.begin(), exempt.end(), row); }),
                      l.main.rows.end());
    l.exempt.rows = std::move(exempt);
    l.main.scale = r.real("ts", 0);
    l.main.base = r.real("tb", 0);
    l.exempt.scale = r.real("tse", 0);
    l.exempt.base = r.real("tbe", 0);
    curve_of(r, "lcid", l.main.curve);
    curve_of(r, "lcidr", l.main.relaxation);
    curve_of(r, "lcide", l.exempt.curve);
    curve_of(r, "lcidedr", l.exempt.relaxation);
    l.keyword = r.ref();
    l.first_card = r.first_card();
    out.loads_.push_back(std::move(l));
  }
  if (!problems.empty()) throw DeckError(std::move(problems));
  out.temperature_.assign(n, 0.0);
  out.update(Phase::Transient, 0);
  return out;
}

double ThermalLoads::value(const Group& g, Phase phase, double t) const {
  if (phase == Phase::Relaxation && !(follow_transient_ && !g.relaxation.curve)) {
    if (g.relaxation.curve) return g.base + g.scale * g.relaxation.at(t);
    return g.base + g.scale * (g.curve.curve ? g.curve.at(0) : 0.0);
  }
  return g.base + g.scale * (g.curve.curve ? g.curve.at(t) : 0.0);
}

void ThermalLoads::update(Phase phase, double t) {
  for (const Load& l : loads_) {
    for (const Group* g : {&l.main, &l.exempt}) {
      if (g->rows.empty()) continue;
      const double temperature = value(*g, phase, t);
      for (uint32_t row : g->rows) temperature_[row] = temperature;
    }
  }
}

std::vector<FieldEdit> ThermalLoads::restart_edits(Phase phase, double t) const {
  std::vector<FieldEdit> out;
  for (const Load& l : loads_) {
    auto hold = [&](const Group& g, const char* scale, const char* base, const char* who) {
      const double temperature = value(g, phase, t);
      const std::string why = fmt::format("*LOAD_THERMAL_VARIABLE {}: held at its settled temperature {:.6g}", who, temperature);
      out.push_back({l.keyword.file, l.keyword.keyword, l.first_card, scale, 0.0, why});
      out.push_back({l.keyword.file, l.keyword.keyword, l.first_card, base, temperature, why});
    };
    hold(l.main, "ts", "tb", "NSID nodes");
    if (!l.exempt.rows.empty()) hold(l.exempt, "tse", "tbe", "NSIDEX nodes");
  }
  return out;
}

void ThermalLoads::attach(Model& model) const {
  if (loads_.empty()) return;
  std::vector<Diagnostic> problems;
  for (size_t b = 0; b < model.blocks.size(); ++b) {
    ElementBlock& block = *model.blocks[b];
    if (auto* r = dynamic_cast<TemperatureReceiver*>(&block)) {
      r->use_nodal_temperatures(temperature_.data());
      continue;
    }
    // A block that cannot receive temperatures must not carry a material that needs them.
    const ModelPart& p = model.parts[size_t(model.block_part[b])];
    for (const ResolvedPart& rp : model.resolved.parts) {
      if (rp.id != p.id) continue;
      const ResolvedMaterial* m = model.resolved.material(rp.material_id);
      if (m && is_elastic_plastic_thermal(*m))
        problems.push_back({Severity::Error, "unsupported", rp.where,
                            fmt::format("part {}: its {} elements do not receive temperatures, so *MAT_ELASTIC_PLASTIC_THERMAL "
                                        "cannot follow *LOAD_THERMAL_VARIABLE",
                                        p.id, block.formulation())});
    }
  }
  if (!problems.empty()) throw DeckError(std::move(problems));
}

}  // namespace rigkit::solver
