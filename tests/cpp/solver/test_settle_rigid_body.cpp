// Settling rigid bodies: a rigid block (a *MAT_RIGID cube, or an elastic
// cube made one by *CONSTRAINED_NODAL_RIGID_BODY) on four springs comes to
// rest at m g / (4 k) by dynamic relaxation and by the damped settle.
// Before the bodies were damped and counted in the relaxation measure, it
// ran 2,000,000 relaxation cycles without converging and ended 4 mm off.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <string>

#include "rigkit/core/deck.hpp"
#include "rigkit/solver/run.hpp"

using namespace rigkit;
using namespace rigkit::solver;

namespace {

constexpr double kSpring = 1.0e6, kG = 9.81, kMass = 1000.0;  // N/m, m/s^2, kg (a 1 m cube at 1000 kg/m^3)

// The cube (nodes 1-8, bottom at z = 0.5) on springs from fixed, massless
// foot nodes 11-14 at z = 0. `nodal_rigid`: an elastic cube held rigid by a
// CNRB, else a *MAT_RIGID cube. Sway is held: the block moves along z only
// (MAT_RIGID CON1 = 4, CON2 = 7; the CNRB's nodes by SPC in x and y).
std::string block_on_springs(bool nodal_rigid, const std::string& settle_cards) {
  std::string deck = "*KEYWORD\n*NODE\n";
  const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) deck += fmt::format("{}, {}, {}, 0.5\n", i + 1, xy[i][0], xy[i][1]);
  for (int i = 0; i < 4; ++i) deck += fmt::format("{}, {}, {}, 1.5\n", i + 5, xy[i][0], xy[i][1]);
  for (int i = 0; i < 4; ++i) deck += fmt::format("{}, {}, {}, 0.0\n", i + 11, xy[i][0], xy[i][1]);
  deck += "*ELEMENT_SOLID\n1, 1, 1, 2, 3, 4, 5, 6, 7, 8\n*PART\ncube\n1, 1, 1\n*SECTION_SOLID\n1, 1\n";
  if (nodal_rigid)
    deck += "*MAT_ELASTIC\n1, 1000.0, 1.0e9, 0.0\n*SET_NODE_LIST\n30\n1, 2, 3, 4, 5, 6, 7, 8\n"
            "*CONSTRAINED_NODAL_RIGID_BODY\n1, , 30\n*BOUNDARY_SPC_SET\n30, 0, 1, 1, 0, 1, 1, 1\n";
  else
    deck += "*MAT_RIGID\n1, 1000.0, 1.0e9, 0.0\n1.0, 4, 7\n";
  deck += "*ELEMENT_DISCRETE\n";
  for (int i = 0; i < 4; ++i) deck += fmt::format("{}, 2, {}, {}, 0, 1.0\n", i + 1, i + 11, i + 1);
  deck += fmt::format("*PART\nsprings\n2, 2, 2\n*SECTION_DISCRETE\n2, 0\n0.0, 0.0\n*MAT_SPRING_ELASTIC\n2, {}\n", kSpring);
  deck += "*SET_NODE_LIST\n20\n11, 12, 13, 14\n*BOUNDARY_SPC_SET\n20, 0, 1, 1, 1, 1, 1, 1\n"
          "*LOAD_BODY_Z\n1, 1.0\n*DEFINE_CURVE\n1, 2\n0.0, 9.81\n100.0, 9.81\n" +
          settle_cards + "*CONTROL_TERMINATION\n0.05\n*END\n";
  return deck;
}

double sag(const RunResult& r) {
  double z = 0;
  for (const NodeHistory& h : r.nodes) z += h.z.back() / 4;
  return 0.5 - z;
}

}  // namespace

TEST_CASE("a rigid block on four springs relaxes to m g / 4k and stays there", "[run][settle]") {
  // Statics: each spring carries m g / 4, so the block sags m g / (4 k).
  // Tolerance 0.5 % (the issue's). DRTOL 1e-8 of the peak kinetic energy
  // (the velocity down to 1e-4 of its peak, so the swing about the sag to
  // about that of the sag); the transient that follows keeps the relaxed
  // shape (gravity still on, the springs loaded): it moves less than 0.1 %
  // of the sag in 0.05 s (the issue's; this fails if the springs start unloaded).
  for (bool nodal_rigid : {false, true}) {
    INFO((nodal_rigid ? "CNRB" : "MAT_RIGID"));
    RunOptions opt;
    opt.history_nodes = {1, 2, 3, 4};
    opt.history_interval = 0.01;
    const RunResult r =
        run(Deck::parse(block_on_springs(nodal_rigid, "*CONTROL_DYNAMIC_RELAXATION\n100, 1.0e-8, 0.995\n")), opt);
    INFO(r.stop_reason);
    REQUIRE(r.status == RunResult::Status::Completed);
    CHECK(r.relaxation_converged);
    const double expected = kMass * kG / (4 * kSpring);
    CHECK(sag(r) == Approx(expected).epsilon(0.005));
    double lo = 1e9, hi = -1e9;
    for (const NodeHistory& h : r.nodes)
      for (double z : h.z) {
        lo = std::min(lo, z);
        hi = std::max(hi, z);
      }
    CHECK(hi - lo < 1e-3 * expected);
  }
}

TEST_CASE("the damped settle brings a rigid block on springs to rest too", "[run][settle]") {
  RunOptions opt;
  opt.settle = Settle::Damped;
  opt.history_nodes = {1, 2, 3, 4};
  opt.history_interval = 0.01;
  const RunResult r = run(Deck::parse(block_on_springs(false, "*CONTROL_DYNAMIC_RELAXATION\n100, 1.0e-8\n")), opt);
  INFO(r.stop_reason << "; settled in " << r.relaxation_cycles << " cycles");
  REQUIRE(r.status == RunResult::Status::Completed);
  CHECK(r.relaxation_converged);
  CHECK(r.relaxation_cycles > 0);
  CHECK(sag(r) == Approx(kMass * kG / (4 * kSpring)).epsilon(0.005));
}
