// unsupported_keywords() and run()'s refusal: every keyword block the
// solver cannot honour is named with its file and line, all at once.
#include <catch2/catch.hpp>
#include <algorithm>
#include <string>

#include "rigkit/core/deck.hpp"
#include "rigkit/solver/run.hpp"

using namespace rigkit;
using namespace rigkit::solver;

namespace {

// Line numbers (1-based) are those of the keyword lines below.
const char* kDeck =
    "*KEYWORD\n"                                   // 1
    "*TITLE\n"                                     // 2
    "refused keywords\n"                           // 3
    "*NODE\n"                                      // 4
    "1, 0.0, 0.0, 0.0\n"                           // 5
    "*ELEMENT_MASS\n"                              // 6
    "1, 1, 1.0\n"                                  // 7
    "*CONTACT_ERODING_SINGLE_SURFACE\n"            // 8
    "0, 0, 0, 0\n"                                 // 9
    "0.1\n"                                        // 10
    "0\n"                                          // 11
    "*LOAD_BODY_RX\n"                              // 12
    "1, 1.0\n"                                     // 13
    "*BOUNDARY_PRESCRIBED_MOTION_NODE\n"           // 14
    "1, 1, 3, 1, 1.0\n"                            // 15
    "*SOMETHING_NOBODY_KNOWS\n"                    // 16
    "1, 2, 3\n"                                    // 17
    "*DATABASE_GLSTAT\n"                           // 18
    "0.001\n"                                      // 19
    "*DEFINE_CURVE\n"                              // 20
    "1\n"                                          // 21
    "0.0, 1.0\n"                                   // 22
    "1.0, 1.0\n"                                   // 23
    "*CONTROL_TERMINATION\n"                       // 24
    "0.01\n"                                       // 25
    "*CONTROL_TIMESTEP\n"                          // 26
    "1e-4\n"                                       // 27
    "*END\n";

bool names(const std::vector<Diagnostic>& d, const std::string& keyword_part, uint32_t line) {
  return std::any_of(d.begin(), d.end(), [&](const Diagnostic& x) {
    return x.where.line == line && x.where.file == "<memory>" &&
           (x.where.keyword.find(keyword_part) != std::string::npos || x.message.find(keyword_part) != std::string::npos);
  });
}

}  // namespace

TEST_CASE("unsupported keywords are all listed with file and line", "[run]") {
  const Deck deck = Deck::parse(kDeck);
  const auto list = unsupported_keywords(deck, {});
  CHECK(names(list, "CONTACT_ERODING_SINGLE_SURFACE", 8));  // a contact type the solver does not have
  CHECK(names(list, "LOAD_BODY_RX", 12));
  CHECK(names(list, "VAD 3", 15));  // the record's line, with the value that is refused
  CHECK(names(list, "SOMETHING_NOBODY_KNOWS", 16));
  CHECK(list.size() == 4);  // titles, output requests, curves and the rest are honoured or harmless

  // run() refuses with one DeckError carrying them all.
  try {
    (void)run(deck, {});
    FAIL("run() accepted a deck with unsupported keywords");
  } catch (const DeckError& e) {
    CHECK(e.diagnostics().size() == 4);
  }

  // With skip_contact the sliding contact is not refused but reported as skipped.
  RunOptions skip;
  skip.skip_contact = true;
  const auto rest = unsupported_keywords(deck, skip);
  CHECK(rest.size() == 3);
  CHECK_FALSE(names(rest, "CONTACT_ERODING_SINGLE_SURFACE", 8));
}

TEST_CASE("a skipped contact is listed in skipped and approximations", "[run]") {
  const char* text =
      "*KEYWORD\n"
      "*NODE\n"
      "1, 0.0, 0.0, 0.0\n"
      "*ELEMENT_MASS\n"
      "1, 1, 1.0\n"
      "*CONTACT_AUTOMATIC_SINGLE_SURFACE\n"
      "0, 0, 0, 0\n"
      "0.1\n"
      "0\n"
      "*CONTROL_TERMINATION\n"
      "0.01\n"
      "*CONTROL_TIMESTEP\n"
      "1e-3\n"
      "*END\n";
  RunOptions opt;
  opt.skip_contact = true;
  const RunResult r = run(Deck::parse(text), opt);
  CHECK(r.status == RunResult::Status::Completed);
  REQUIRE(r.skipped.size() == 1);
  CHECK(r.skipped[0].find("CONTACT_AUTOMATIC_SINGLE_SURFACE") != std::string::npos);
  CHECK(r.skipped[0].find(":6") != std::string::npos);
  CHECK(std::any_of(r.approximations.begin(), r.approximations.end(),
                    [](const std::string& a) { return a.find("skip_contact") != std::string::npos; }));
}

TEST_CASE("a part whose element formulation has no block is refused at its *PART", "[run]") {
  const char* text =
      "*KEYWORD\n"                                  // 1
      "*NODE\n"                                     // 2
      "1, 0.0, 0.0, 0.0\n"                          // 3
      "2, 1.0, 0.0, 0.0\n"                          // 4
      "3, 1.0, 1.0, 0.0\n"                          // 5
      "4, 0.0, 1.0, 0.0\n"                          // 6
      "*ELEMENT_SHELL\n"                            // 7
      "1, 1, 1, 2, 3, 4\n"                          // 8
      "*PART\n"                                     // 9
      "plate\n"                                     // 10
      "1, 1, 1\n"                                   // 11
      "*SECTION_SHELL\n"                            // 12
      "1, 7\n"                                      // 13
      "1.0\n"                                       // 14
      "*MAT_ELASTIC\n"                              // 15
      "1, 7.85e-9, 210000.0, 0.3\n"                 // 16
      "*CONTROL_TERMINATION\n"                      // 17
      "0.001\n"                                     // 18
      "*END\n";
  const auto list = unsupported_keywords(Deck::parse(text), {});
  REQUIRE(list.size() == 1);
  CHECK(list[0].where.keyword.find("PART") != std::string::npos);
  CHECK(list[0].where.line >= 9);
  CHECK(list[0].where.line <= 11);
  CHECK(list[0].message.find("part 1") != std::string::npos);
  CHECK(list[0].message.find("ELFORM 7") != std::string::npos);
}
