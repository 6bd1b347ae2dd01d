// *PART_CONTACT and *CONTROL_CONTACT's part defaults: friction (FS = -1),
// contact thickness (OPTT, SFT, against MST) and penalty scale (SSF), and
// the single-surface thickness limit (SSTHK).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>

#include "rigkit/core/deck.hpp"
#include "rigkit/solver/run.hpp"

using namespace rigkit;
using namespace rigkit::solver;

namespace {

// A 1 kg point mass (node 10) at height z over a fixed rigid level plate
// (2 m square, 1 mm thick), moving at (vx, vz). `plate` is the plate's *PART
// (plain or _CONTACT), `contact` the contact's cards 2 and 3, `extra` more keywords.
RunResult on_plate(const std::string& plate, double z, double vx, double vz, const std::string& contact,
                   const std::string& extra, double end, double gravity) {
  const std::string deck =
      "*KEYWORD\n*NODE\n1, -1000.0, -1000.0, 0.0\n2, 1000.0, -1000.0, 0.0\n3, 1000.0, 1000.0, 0.0\n4, -1000.0, 1000.0, 0.0\n" +
      fmt::format("10, 0.0, 0.0, {}\n", z) + "*ELEMENT_SHELL\n1, 1, 1, 2, 3, 4\n" + plate +
      "*SECTION_SHELL\n1\n1.0\n*MAT_RIGID\n1, 7.85e-9, 2.0e5, 0.3\n1.0, 7, 7\n"
      "*ELEMENT_MASS\n1, 10, 1.0e-3\n*SET_NODE_LIST\n5\n10\n" +
      (gravity > 0 ? fmt::format("*LOAD_BODY_Z\n1, 1.0\n*DEFINE_CURVE\n1\n0.0, {0}\n10.0, {0}\n", gravity) : std::string()) +
      fmt::format("*INITIAL_VELOCITY_NODE\n10, {}, 0.0, {}\n", vx, vz) +
      "*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n5, 1, 4, 3\n" + contact + extra + "*CONTROL_TIMESTEP\n1.0e-6\n" +
      fmt::format("*CONTROL_TERMINATION\n{}\n*END\n", end);
  RunOptions opt;
  opt.history_nodes = {10};
  opt.history_interval = end / 200;
  return run(Deck::parse(deck), opt);
}

const std::string kPlainPlate = "*PART\nplate\n1, 1, 1\n";
std::string part_contact(const std::string& card) { return "*PART_CONTACT\nplate\n1, 1, 1\n" + card + "\n"; }

}  // namespace

TEST_CASE("FS = -1 takes friction from the master part's *PART_CONTACT, else *CONTROL_CONTACT's SFRIC", "[contact]") {
  // A mass launched at 1 m/s along a level plate under g decelerates at mu g
  // (Coulomb): v(0.1 s) = 1000 - mu 9810 0.1 mm/s, checked to 1 %.
  const double g = 9810, T = 0.1;
  auto speed_at_end = [&](const std::string& plate, const std::string& extra) {
    const RunResult r = on_plate(plate, 0.5, 1000, 0, "-1.0\n\n", extra, T, g);
    INFO(r.stop_reason);
    REQUIRE(r.status == RunResult::Status::Completed);
    return r.nodes.front().vx.back();
  };
  CHECK(speed_at_end(part_contact("0.25, 0.25"), "") == Approx(1000 - 0.25 * g * T).epsilon(0.01));
  // No *PART_CONTACT: card 3's default friction (SFRIC 0.1), none without it.
  CHECK(speed_at_end(kPlainPlate, "*CONTROL_CONTACT\n0.1\n\n0.1, 0.1\n") == Approx(1000 - 0.1 * g * T).epsilon(0.01));
  CHECK(speed_at_end(kPlainPlate, "") == Approx(1000).epsilon(1e-6));
}

TEST_CASE("OPTT replaces MST and SFT scales the true thickness", "[contact]") {
  // The mass rests 1 mm above the plate's mid-surface (a node set has no
  // thickness): it touches when the plate's contact half-thickness passes
  // 1 mm, and IGNORE 0 moves it out by the penetration. Thickness 1 mm; MST
  // 3 -> 0.5 mm in; OPTT 4 over MST 3 -> 1 mm; SFT 3 (x the true 1 mm) -> 0.5 mm.
  auto initial = [&](const std::string& plate, const std::string& contact) {
    const RunResult r = on_plate(plate, 1.0, 0, 0, contact, "", 1e-5, 0);
    INFO(r.stop_reason);
    REQUIRE(r.status == RunResult::Status::Completed);
    REQUIRE(r.contacts.size() == 1);
    return r.contacts[0];
  };
  CHECK(initial(kPlainPlate, "\n\n").initial_penetrations == 0);
  const ContactSummary mst = initial(kPlainPlate, "\n0.0, 0.0, 0.0, 3.0\n");
  CHECK(mst.initial_penetrations == 1);
  CHECK(mst.largest_initial_penetration == Approx(0.5).epsilon(1e-9));
  CHECK(initial(part_contact("0.0, 0.0, 0.0, 0.0, 4.0"), "\n0.0, 0.0, 0.0, 3.0\n").largest_initial_penetration ==
        Approx(1.0).epsilon(1e-9));
  CHECK(initial(part_contact("0.0, 0.0, 0.0, 0.0, 0.0, 3.0"), "\n\n").largest_initial_penetration == Approx(0.5).epsilon(1e-9));
}

TEST_CASE("SSF scales a part's penalty stiffness", "[contact]") {
  // The mass falls at 1 m/s onto the plate (no gravity): an undamped penalty
  // spring k stops it at p = v0 sqrt(m / k), with k = SLSFAC K A / d for the
  // plate's one segment (K = E / (3 (1 - 2 nu)), A its area, d its
  // diagonal). SSF = 4 makes k four times stiffer: the depth halves. 2 % (the peak is seen
  // at cycles, ~20 a contact: cos(pi / 40) = 0.997).
  auto depth = [&](const std::string& plate) {
    const RunResult r = on_plate(plate, 0.51, 0, -1000, "\n\n", "", 6e-5, 0);
    INFO(r.stop_reason);
    REQUIRE(r.status == RunResult::Status::Completed);
    const auto& z = r.nodes.front().z;
    return 0.5 - *std::min_element(z.begin(), z.end());
  };
  const double K = 2.0e5 / (3 * (1 - 2 * 0.3)), k = 0.1 * K * 4.0e6 / std::sqrt(8.0e6);
  const double expected = 1000 * std::sqrt(1e-3 / k);
  CHECK(depth(kPlainPlate) == Approx(expected).epsilon(0.02));
  CHECK(depth(part_contact("0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.0")) == Approx(expected / 2).epsilon(0.02));
}

TEST_CASE("single-surface contact limits a shell's contact thickness to 0.4 x its shortest edge unless SSTHK = 1", "[contact]") {
  // Two 4 x 4 plates of 1 mm shells, 2 mm thick, 1 mm apart: with the limit
  // each side counts 0.2 mm and nothing touches; with SSTHK = 1 each counts
  // 1 mm, and every node is 1 mm into the other plate.
  std::string mesh = "*NODE\n";
  for (int p = 0; p < 2; ++p)
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i) mesh += fmt::format("{}, {}, {}, {}\n", 1 + 100 * p + i + 5 * j, double(i), double(j), double(p));
  mesh += "*ELEMENT_SHELL\n";
  for (int p = 0; p < 2; ++p)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const int n = 1 + 100 * p + i + 5 * j;
        mesh += fmt::format("{}, {}, {}, {}, {}, {}\n", 1 + 100 * p + i + 4 * j, 1 + p, n, n + 1, n + 6, n + 5);
      }
  auto initial = [&](const std::string& control) {
    const std::string deck = "*KEYWORD\n" + mesh +
                             "*PART\na\n1, 1, 1\n*PART\nb\n2, 1, 1\n*SECTION_SHELL\n1\n2.0\n"
                             "*MAT_ELASTIC\n1, 7.85e-9, 2.0e5, 0.3\n*SET_PART_LIST\n1\n1, 2\n"
                             "*CONTACT_AUTOMATIC_SINGLE_SURFACE\n1, 0, 2\n\n\n" + control +
                             "*CONTROL_TERMINATION\n1.0e-7\n*END\n";
    const RunResult r = run(Deck::parse(deck), RunOptions{});
    INFO(r.stop_reason);
    REQUIRE(r.status == RunResult::Status::Completed);
    return r.contacts.at(0);
  };
  CHECK(initial("").initial_penetrations == 0);
  const ContactSummary whole = initial("*CONTROL_CONTACT\n0.1\n0, 0, 0, 0, 4.0, 1\n");
  CHECK(whole.initial_penetrations > 0);
  CHECK(whole.largest_initial_penetration == Approx(1.0).epsilon(1e-6));
}
