#pragma once
// The model a run integrates: nodal arrays, one element block per part, the
// lumped masses, and the node -> element-force incidence that gathers the
// blocks' per-element forces node by node (deterministic, no atomics).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/controls.hpp"
#include "model/force_gather.hpp"
#include "rigkit/core/deck.hpp"
#include "rigkit/core/resolve.hpp"
#include "rigkit/solver/element_block.hpp"
#include "rigkit/solver/nodal_arrays.hpp"

namespace rigkit::solver {

class CurveTable;

struct ModelPart {
  int64_t id = 0;
  std::string title, formulation;
  double mass = 0, added_mass = 0;
  int64_t elements = 0;
  bool rigid = false;            // *MAT_RIGID: moved by the rigid bodies, no element forces
  double wave_speed = 0;         // largest material wave speed (shooting-node criterion)
  double bulk_modulus = 0;       // of its material (contact penalty stiffness); 0 when it has none
  int block = -1;                // index into Model::blocks, -1 when the part has no elements
  bool viscous_hourglass = false;  // its block's hourglass control is a viscous form (IHQ 1-3)
};

struct Model {
  ResolvedModel resolved;
  NodalArrays nodes;
  std::vector<uint8_t> rotational;  // 1 per node: some block gives it moments (or a point inertia)
  std::vector<ModelPart> parts;     // in deck order
  std::vector<std::unique_ptr<ElementBlock>> blocks;
  std::vector<int> block_part;      // part index of each block
  std::vector<std::vector<int64_t>> node_parts;  // parts each node belongs to (rigid bodies need it)
  ForceGather gather;
  std::vector<std::string> approximations;
  double point_mass = 0;            // *ELEMENT_MASS / *ELEMENT_INERTIA total

  int part_index(int64_t id) const;
};

// Builds nodes, blocks, masses and the incidence. Throws DeckError for
// what the support check let through but the makers refused.
Model build_model(const Deck& deck, ResolvedModel resolved, const Controls& controls, const CurveTable& curves);

}  // namespace rigkit::solver
