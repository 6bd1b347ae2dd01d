// *CONTACT_AUTOMATIC_GENERAL edge to edge: a truss dropped across a fixed
// truss, and a truss thrown at a rigid plate's free edge. Neither has a node
// that reaches a segment, so only the edge-to-edge check can stop them.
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

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 5.0;  // section area pi r^2: the contact radius
const std::string kSteelTruss = fmt::format("*SECTION_BEAM\n1, 3\n{}\n*MAT_ELASTIC\n1, 7.85e-9, 2.0e5, 0.3\n", kPi * kRadius * kRadius);

// The moving truss (nodes 11, 12): its momentum velocity along `axis` (0 x, 2 z).
double truss_velocity(const RunResult& r, size_t k, int axis) {
  double v = 0;
  for (const NodeHistory& h : r.nodes) {
    if (h.node_id != 11 && h.node_id != 12) continue;
    v += 0.5 * (axis == 0 ? h.vx[k] : h.vz[k]);
  }
  return v;
}

// Runs `model` (nodes 11, 12 being the moving truss, part 2; the target part
// 1) with the truss thrown at `velocity`, under _AUTOMATIC_GENERAL over
// both parts, for 2 ms, recording the truss's nodes.
RunResult throw_truss(const std::string& model, const std::string& velocity, double history_interval) {
  const std::string deck = "*KEYWORD\n" + model + kSteelTruss + "*SET_NODE_LIST\n1\n11, 12\n*INITIAL_VELOCITY\n1\n" +
                           velocity + "\n*SET_PART_LIST\n1\n1, 2\n*CONTACT_AUTOMATIC_GENERAL_ID\n5, truss\n1, 0, 2\n\n\n"
                           "*CONTROL_TERMINATION\n2.0e-3\n*END\n";
  RunResult r = rigkit::solver::test::run_to_completion(deck, history_interval, {11, 12});
  REQUIRE(r.contacts.size() == 1);
  return r;
}

double largest_energy_drift(const RunResult& r) {
  const double e0 = r.energies.front().total();
  double drift = 0;
  for (const EnergySample& e : r.energies) drift = std::max(drift, std::abs(e.total() / e0 - 1));
  return drift;
}

}  // namespace

TEST_CASE("a truss dropped across a fixed truss bounces off it edge to edge", "[contact]") {
  // Truss B (100 mm along y, steel, r = 5 mm) falls at 1 m/s onto truss A
  // (along x, its nodes fixed), 0.5 mm above contact. The pair meets at
  // both middles, so each of B's nodes takes half the force: B moves as a
  // rigid mass m on the pair's spring k (the smaller edge stiffness, 0.1 K
  // A / L here for both). An undamped spring contact lasts pi sqrt(m / k)
  // and returns the impact speed; energy (kinetic + internal + interface)
  // stays within the 2 %. Tolerances: the rebound speed 1 %; the
  // duration seen in the force history, sampled at cycles, is the true one
  // less up to a step at each end (~12 cycles a contact here).
  const double v0 = 1000, z0 = 2 * kRadius + 0.5;
  const RunResult r = throw_truss("*NODE\n1, -50.0, 0.0, 0.0\n2, 50.0, 0.0, 0.0\n" +
                                      fmt::format("11, 0.0, -50.0, {}\n12, 0.0, 50.0, {}\n", z0, z0) +
                                      "*ELEMENT_BEAM\n1, 1, 1, 2\n2, 2, 11, 12\n*PART\nA\n1, 1, 1\n*PART\nB\n2, 1, 1\n"
                                      "*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 1, 1, 1, 1\n2, 0, 1, 1, 1, 1, 1, 1\n",
                                  "0.0, 0.0, -1000.0", 1e-6);
  CHECK(r.contacts[0].edges == 2);
  CHECK(r.contacts[0].beams == 2);
  CHECK(r.contacts[0].initial_edge_overlaps == 0);
  const size_t last = r.nodes.front().time.size() - 1;
  CHECK(truss_velocity(r, last, 2) == Approx(v0).epsilon(0.01));
  CHECK(largest_energy_drift(r) < 0.02);
  // Contact duration against pi sqrt(m / k).
  const double area = kPi * kRadius * kRadius, m = 7.85e-9 * area * 100;
  const double k = 0.1 * (2.0e5 / (3 * (1 - 2 * 0.3))) * area / 100;
  const ContactForceHistory& f = r.contact_forces.front();
  double first = -1, last_touch = -1;
  for (size_t q = 0; q < f.time.size(); ++q)
    if (std::abs(f.fz[q]) > 0) {
      if (first < 0) first = f.time[q];
      last_touch = f.time[q];
    }
  REQUIRE(first > 0);
  INFO("duration " << last_touch - first << " expected " << kPi * std::sqrt(m / k) << " dt " << r.initial_dt);
  CHECK(last_touch - first <= kPi * std::sqrt(m / k) * 1.001);
  CHECK(last_touch - first >= kPi * std::sqrt(m / k) - 2.01 * r.initial_dt);
  // It ends apart: the interface keeps only the trapezoid rule's error over
  // ~12 cycles of contact (measured 0.34 % of the energy; 1 % checked).
  CHECK(std::abs(r.energies.back().sliding) < 1e-2 * r.energies.front().total());
  INFO("rebound " << truss_velocity(r, last, 2));
  CHECK(truss_velocity(r, last, 2) > 0.99 * v0);
}

TEST_CASE("a truss thrown at a rigid plate's free edge meets its rounded edge", "[contact]") {
  // A rigid plate (x in [0, 100], shell 2 mm thick, so its free edge is a
  // capsule of radius 1 mm) and a truss along z through the plate's plane,
  // moving in -x at 1 m/s towards the edge x = 100. Its nodes (z = +-50)
  // never come near a segment; the edge-to-edge check turns it back at the
  // impact speed (1 %), energy within 2 %. The plate is fixed (MAT_RIGID,
  // all constrained).
  const double x0 = 100 + kRadius + 1.0 + 0.5;
  const RunResult r = throw_truss("*NODE\n1, 0.0, -50.0, 0.0\n2, 100.0, -50.0, 0.0\n3, 100.0, 50.0, 0.0\n4, 0.0, 50.0, 0.0\n" +
                                      fmt::format("11, {}, 0.0, -50.0\n12, {}, 0.0, 50.0\n", x0, x0) +
                                      "*ELEMENT_SHELL\n1, 1, 1, 2, 3, 4\n*PART\nplate\n1, 2, 2\n*SECTION_SHELL\n2\n2.0\n"
                                      "*MAT_RIGID\n2, 7.85e-9, 2.0e5, 0.3\n1.0, 7, 7\n"
                                      "*ELEMENT_BEAM\n2, 2, 11, 12\n*PART\ntruss\n2, 1, 1\n",
                                  "-1000.0, 0.0, 0.0", 1e-5);
  CHECK(r.contacts[0].edges == 5);  // four free plate edges and the truss
  const size_t last = r.nodes.front().time.size() - 1;
  CHECK(truss_velocity(r, last, 0) == Approx(1000).epsilon(0.01));
  CHECK(largest_energy_drift(r) < 0.02);
}

TEST_CASE("_AUTOMATIC_GENERAL refuses what it does not run, by name", "[contact]") {
  const std::string base = "*KEYWORD\n*NODE\n1, 0.0, 0.0, 0.0\n2, 100.0, 0.0, 0.0\n*ELEMENT_BEAM\n1, 1, 1, 2\n"
                           "*PART\nA\n1, 1, 1\n" + kSteelTruss + "*CONTROL_TERMINATION\n1.0e-4\n";
  auto refusal = [&](const std::string& contact) {
    try {
      run(Deck::parse(base + contact + "*END\n"), RunOptions{});
    } catch (const DeckError& e) {
      std::string all;
      for (const Diagnostic& d : e.diagnostics()) all += d.message + "\n";
      return all;
    }
    return std::string();
  };
  CHECK_THAT(refusal("*CONTACT_AUTOMATIC_GENERAL_INTERIOR\n1, 0, 3\n\n\n"), Catch::Contains("INTERIOR"));
  CHECK_THAT(refusal("*CONTACT_AUTOMATIC_GENERAL_MPP\n0, 200, , 3, 2, 1.0005, , 10\n1, 0, 3\n\n\n"), Catch::Contains("CPARM8"));
  CHECK_THAT(refusal("*CONTACT_AUTOMATIC_GENERAL\n1, 0, 3\n-2.0, 1\n\n"), Catch::Contains("FS = -2"));
}
