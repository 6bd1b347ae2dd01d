// *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK, OPTION 1: what touches sticks.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>

#include "rigkit/core/deck.hpp"
#include "rigkit/solver/run.hpp"
#include "contact_decks.hpp"

using namespace rigkit;
using namespace rigkit::solver;

namespace {

// A 1-mm steel plate (3 x 3 shells, 30 mm square) `z` above the mid-surface
// of a fixed rigid 1-mm plane, moving at `vz`, with `contact` between them.
RunResult plate_on_plane(const std::string& contact, double z, double vz) {
  std::string s = "*KEYWORD\n*NODE\n";
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) s += fmt::format("{}, {}, {}, {}\n", 1 + i + 4 * j, 10.0 * i, 10.0 * j, z);
  s += "101, -20.0, -20.0, 0.0\n102, 50.0, -20.0, 0.0\n103, 50.0, 50.0, 0.0\n104, -20.0, 50.0, 0.0\n";
  s += "*ELEMENT_SHELL\n";
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) s += fmt::format("{}, 1, {}, {}, {}, {}\n", 1 + i + 3 * j, 1 + i + 4 * j, 2 + i + 4 * j, 6 + i + 4 * j, 5 + i + 4 * j);
  s += "101, 2, 101, 102, 103, 104\n";
  s += "*PART\nplate\n1, 1, 1\n*PART\nplane\n2, 1, 2\n*SECTION_SHELL\n1, 2\n1.0, 1.0, 1.0, 1.0\n"
       "*MAT_ELASTIC\n1, 7.85e-9, 2.0e5, 0.3\n*MAT_RIGID\n2, 7.85e-9, 2.0e5, 0.3\n1.0, 7, 7\n";
  s += fmt::format("*INITIAL_VELOCITY_GENERATION\n1, 2, 0.0, 0.0, 0.0, {}\n0.0, 0.0, 0.0, 0.0, 0.0, 0.0\n", vz);
  s += "*CONTACT_" + contact + "_ID\n1, plate on plane\n1, 2, 3, 3\n\n\n";
  if (contact.find("TIEBREAK") != std::string::npos) s += "1\n";
  s += "*CONTROL_TERMINATION\n1.0e-3\n*END\n";
  RunOptions opt;
  opt.history_interval = 1e-5;
  opt.history_nodes = {6};
  return run(Deck::parse(s), opt);
}

double highest(const RunResult& r) { return *std::max_element(r.nodes.front().z.begin(), r.nodes.front().z.end()); }

}  // namespace

TEST_CASE("tiebreak OPTION 1: a plate in contact at the start stays, one that comes into contact sticks", "[contact]") {
  // Touching at the start (mid-surfaces 1 mm apart: the two half-thicknesses)
  // and pulled away at 1 m/s: an ordinary contact lets it go (1 mm in the
  // 1 ms run); the tiebreak holds it, so it only vibrates on its springs
  // (v / omega, below 0.05 mm here).
  const RunResult free = plate_on_plane("AUTOMATIC_SURFACE_TO_SURFACE", 1.0, 1000.0);
  const RunResult held = plate_on_plane("AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK", 1.0, 1000.0);
  INFO(free.stop_reason << held.stop_reason);
  REQUIRE(free.status == RunResult::Status::Completed);
  REQUIRE(held.status == RunResult::Status::Completed);
  CHECK(free.nodes.front().z.back() == Approx(2.0).epsilon(0.01));
  CHECK(highest(held) - 1.0 < 0.05);
  REQUIRE(held.contacts.size() == 1);
  CHECK(held.contacts[0].stuck == 16);

  // 0.2 mm apart, falling at 1 m/s: the ordinary contact bounces it back up
  // (above its start by the end); the tiebreak catches it at the contact
  // distance and keeps it there.
  const RunResult bounce = plate_on_plane("AUTOMATIC_SURFACE_TO_SURFACE", 1.2, -1000.0);
  const RunResult caught = plate_on_plane("AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK", 1.2, -1000.0);
  REQUIRE(bounce.status == RunResult::Status::Completed);
  REQUIRE(caught.status == RunResult::Status::Completed);
  CHECK(bounce.nodes.front().z.back() > 1.2);
  CHECK(std::abs(caught.nodes.front().z.back() - 1.0) < 0.05);
  CHECK(caught.contacts[0].stuck == 16);
}

TEST_CASE("two plates stuck by a tiebreak spin together and the interface stores what it takes", "[contact]") {
  // Plate 1 (part 1) and plate 2 (part 2), 1 mm apart (their contact
  // distance), stuck at the start, spun about y at 100 rad/s through 115
  // degrees. The stuck springs' offset turns with the segments; with forces
  // that are the gradient of their energy the total is conserved (1 %), and
  // the interface energy never goes below -1e-6 of the kinetic energy.
  std::string s = "*KEYWORD\n*NODE\n";
  for (int p = 0; p < 2; ++p)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 3; ++i) s += fmt::format("{}, {}, {}, {}\n", 1 + 100 * p + i + 4 * j, 10.0 * i - 15.0, 10.0 * j - 15.0, 1.0 * p);
  s += "*ELEMENT_SHELL\n";
  for (int p = 0; p < 2; ++p)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const int b = 1 + 100 * p + i + 4 * j;
        s += fmt::format("{}, {}, {}, {}, {}, {}\n", 1 + 100 * p + i + 3 * j, p + 1, b, b + 1, b + 5, b + 4);
      }
  s += "*PART\nplate 1\n1, 1, 1\n*PART\nplate 2\n2, 1, 1\n*SECTION_SHELL\n1, 2\n1.0, 1.0, 1.0, 1.0\n"
       "*MAT_ELASTIC\n1, 7.85e-9, 2.0e5, 0.3\n*SET_PART_LIST\n5\n1, 2\n"
       "*INITIAL_VELOCITY_GENERATION\n5, 1, 100.0, 0.0, 0.0, 0.0\n0.0, 0.0, 0.5, 0.0, 1.0, 0.0\n"
       "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK_ID\n1, glued\n2, 1, 3, 3\n\n\n1\n"
       "*CONTROL_TERMINATION\n0.02\n*END\n";
  const RunResult r = rigkit::solver::test::run_to_completion(s, 5e-4);
  REQUIRE(r.contacts.size() == 1);
  CHECK(r.contacts[0].stuck > 0);
  const double e0 = r.energies.front().total();
  double drift = 0, lowest = 0;
  for (const EnergySample& e : r.energies) {
    drift = std::max(drift, std::abs(e.total() / e0 - 1));
    lowest = std::min(lowest, e.sliding);
  }
  INFO("energy drift " << drift << ", lowest interface energy " << lowest << " of " << e0);
  CHECK(drift < 0.01);
  CHECK(lowest > -1e-6 * e0);
}

TEST_CASE("tiebreak options other than 1, and failure stresses with OPTION 1, are refused by name", "[contact]") {
  const std::string deck =
      "*KEYWORD\n*NODE\n1, 0.0, 0.0, 1.0\n2, 1.0, 0.0, 1.0\n3, 1.0, 1.0, 1.0\n4, 0.0, 1.0, 1.0\n"
      "5, 0.0, 0.0, 0.0\n6, 1.0, 0.0, 0.0\n7, 1.0, 1.0, 0.0\n8, 0.0, 1.0, 0.0\n"
      "*ELEMENT_SHELL\n1, 1, 1, 2, 3, 4\n2, 2, 5, 6, 7, 8\n*PART\na\n1, 1, 1\n*PART\nb\n2, 1, 1\n"
      "*SECTION_SHELL\n1, 2\n1.0, 1.0, 1.0, 1.0\n*MAT_ELASTIC\n1, 7.85e-9, 2.0e5, 0.3\n"
      "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK\n1, 2, 3, 3\n\n\n2, 10.0, 5.0\n"
      "*CONTROL_TERMINATION\n1.0e-6\n*END\n";
  try {
    (void)run(Deck::parse(deck), RunOptions{});
    FAIL("a tiebreak OPTION 2 was run");
  } catch (const DeckError& e) {
    bool option = false;
    for (const Diagnostic& d : e.diagnostics()) option |= d.message.find("tiebreak OPTION 2") != std::string::npos;
    CHECK(option);
  }
}
