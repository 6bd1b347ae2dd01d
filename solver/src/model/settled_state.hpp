#pragma once
// What a deck needs to start where a run ended (rigkit gravity-init): the
// integration-point states of shells and solids (*INITIAL_STRESS_*), the
// offsets that start springs at their settled force, the CN that starts
// each airbag at its settled pressure, and a sentence for every piece of
// state none of these can carry.
#include "rigkit/solver/run.hpp"

namespace rigkit::solver {

struct Model;
class Airbags;

SettledState capture_settled_state(const Model& model, const Airbags& airbags, bool has_contacts);

}  // namespace rigkit::solver
