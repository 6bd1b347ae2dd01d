// Contact through a settle: a mass relaxed onto a rigid plate under gravity
// presses on it with its weight from the first cycle of the transient, and
// the interface's impulse starts again with the transient.
#include <catch2/catch.hpp>
#include <string>

#include "rigkit/core/deck.hpp"
#include "rigkit/solver/run.hpp"
#include "contact_decks.hpp"

using namespace rigkit;
using namespace rigkit::solver;

TEST_CASE("after a settle a mass rests on its support with its weight and the impulse restarts", "[contact][settle]") {
  // A 1 kg point mass 0.2 mm above a fixed rigid plate (1 mm thick: contact
  // at 0.5 mm), gravity in relaxation and after it (SIDR 2), relaxed to
  // DRTOL 1e-8. Statics: the support force is the weight m g; the transient
  // holds it, so over 1 ms the impulse is m g T and not the relaxation's
  // too. Tolerance 1 % (the for the tractor's ground force).
  const std::string deck =
      "*KEYWORD\n*NODE\n1, -1000.0, -1000.0, 0.0\n2, 1000.0, -1000.0, 0.0\n3, 1000.0, 1000.0, 0.0\n4, -1000.0, 1000.0, 0.0\n"
      "10, 250.0, -100.0, 0.7\n*ELEMENT_SHELL\n1, 1, 1, 2, 3, 4\n*PART\nplate\n1, 1, 1\n*SECTION_SHELL\n1\n1.0\n"
      "*MAT_RIGID\n1, 7.85e-9, 2.0e5, 0.3\n1.0, 7, 7\n*ELEMENT_MASS\n1, 10, 1.0e-3\n*SET_NODE_LIST\n5\n10\n"
      "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n7, mass on plate\n5, 1, 4, 3\n\n\n"
      "*LOAD_BODY_Z\n1, 1.0\n*DEFINE_CURVE\n1, 2\n0.0, 9810.0\n10.0, 9810.0\n"
      "*CONTROL_DYNAMIC_RELAXATION\n100, 1.0e-8, 0.995, 10.0\n*CONTROL_TIMESTEP\n1.0e-6\n"
      "*CONTROL_TERMINATION\n1.0e-3\n*END\n";
  const RunResult r = rigkit::solver::test::run_to_completion(deck, 1e-4);
  CHECK(r.relaxation_converged);
  CHECK(r.relaxation_cycles > 0);
  const double weight = 1e-3 * 9810;
  REQUIRE(r.contact_forces.size() == 1);
  const ContactForceHistory& f = r.contact_forces[0];
  for (size_t k = 0; k < f.time.size(); ++k) {
    INFO("t = " << f.time[k]);
    CHECK(f.fz[k] == Approx(weight).epsilon(0.01));
  }
  CHECK(f.impulse_z.back() == Approx(weight * f.time.back()).epsilon(0.01));
  // The force acts at the mass: one touching node, so exactly its position
  // (x, y as placed; z at the contact distance, 0.5 mm less its penetration).
  CHECK(f.cx.back() == Approx(250.0).margin(1e-9));
  CHECK(f.cy.back() == Approx(-100.0).margin(1e-9));
  CHECK(f.cz.back() == Approx(0.5).margin(0.01));
}
