#pragma once
// Part -> element block: the one place that chooses a maker by section kind
// and ELFORM, and that knows which makers (and which materials, rigid
// bodies, joints) exist in this build.
#include <memory>
#include <string>

#include "rigkit/core/deck.hpp"
#include "rigkit/core/resolve.hpp"
#include "rigkit/solver/element_block.hpp"
#include "rigkit/solver/material.hpp"

namespace rigkit::solver {

class CurveTable;

// Empty when the part can run; otherwise why it cannot (no maker for its
// section kind and ELFORM, its material unsupported, ...).
std::string part_unsupported_reason(const Deck& deck, const ResolvedModel& model, const ResolvedPart& part);

bool is_rigid_material(const ResolvedMaterial& m);
// *MAT_ELASTIC_PLASTIC_THERMAL (MAT_004): its stresses follow the nodal temperatures.
bool is_elastic_plastic_thermal(const ResolvedMaterial& m);

// ELFORM as LS-DYNA reads a blank or zero: the family's default.
int effective_elform(const ResolvedSection& s);

std::shared_ptr<const Material> make_part_material(const Deck& deck, const ResolvedMaterial& m, const CurveTable& curves);

// The block of a deformable part. `in` is filled by the model builder
// (elements, thickness, hourglass, bulk viscosity, material). Throws
// DeckError naming the part when the maker refuses the input.
std::unique_ptr<ElementBlock> make_part_block(const Deck& deck, const ResolvedPart& part, const ResolvedSection& section,
                                              const BlockInput& in, const CurveTable& curves);

}  // namespace rigkit::solver
