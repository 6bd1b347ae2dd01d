// *INITIAL_STRESS_SOLID / _SHELL / _BEAM follow a map: every stress card of
// a selected element turns as σ' = Q σ Qᵀ, Q the rotation in the map (the
// rules are in transform_selection.hpp).
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "rigkit/core/record_edit.hpp"
#include "geometry_followers.hpp"
#include "rigkit/core/records.hpp"
#include "rigkit/core/resolve.hpp"

namespace rigkit::morph::detail {

namespace {

// One initial-stress keyword: the element table its EID names, the stress
// card's six components (in the order xx yy zz xy yz zx), and the header
// fields that, when not 0, add cards the schema does not describe (history
// variables, tensor data, thermal points, beam axes).
struct StressKeyword {
  std::string_view base;
  TableKind table;
  std::string_view space;
  std::array<const char*, 6> components;
  std::array<const char*, 3> extra_cards;  // nullptr: unused slot
};

constexpr std::array<StressKeyword, 3> kStressKeywords{{
    {"INITIAL_STRESS_SOLID", TableKind::Solid, "solid", {"sigxx", "sigyy", "sigzz", "sigxy", "sigyz", "sigzx"},
     {"nhisv", "nthint", nullptr}},
    {"INITIAL_STRESS_SHELL", TableKind::Shell, "shell", {"sigxx", "sigyy", "sigzz", "sigxy", "sigyz", "sigzx"},
     {"nhisv", "ntensr", "nthint"}},
    {"INITIAL_STRESS_BEAM", TableKind::Beam, "beam", {"sig11", "sig22", "sig33", "sig12", "sig23", "sig31"},
     {"nhisv", "naxes", nullptr}},
}};

double max_abs_diff(const Mat3& x, const Mat3& y) {
  double m = 0;
  for (size_t i = 0; i < 9; ++i) m = std::max(m, std::abs(x.a[i] - y.a[i]));
  return m;
}

// What a map does to stresses in one file's frame.
enum class StressMotion {
  Keeps,  // no rotation in it: translations, scales along the axes
  Turns,  // a rotation times a uniform factor: σ' = Q σ Qᵀ
  Stale,  // an uneven stretch combined with a turn: not handled, the values keep their old state
};

class StressFollower {
 public:
  StressFollower(FollowContext& ctx, const std::vector<MapTraits>* per_file, const std::vector<std::string>* refused)
      : ctx_(ctx), per_file_(per_file), refused_(refused) {}

  void run() {
    for (KeywordRef ref : ctx_.deck.keywords_in_order()) {
      const Keyword& kw = ctx_.deck.keyword(ref);
      if (kw.kind != SegmentKind::Keyword || kw.name.rfind("INITIAL_STRESS_", 0) != 0) continue;
      const StressMotion motion = motion_in(ref.file);
      if (motion == StressMotion::Keeps) continue;
      if (kw.verbatim()) {
        // Forms the schema does not read (_SET, _TSHELL, ...): their tensors may need turning.
        keyword_kept(ref, kw, keyword_spelling(kw) + " is not read by this version: check its stresses");
        continue;
      }
      for (const StressKeyword& sk : kStressKeywords)
        if (kw.layout->base == sk.base) {
          if (motion == StressMotion::Stale)
            keyword_kept(ref, kw, "the map stretches unevenly and turns: the stresses of selected elements keep their values");
          else
            follow(ref, sk);
        }
    }
  }

 private:
  // The map as the records of `file` see it, and what it does to stresses.
  StressMotion motion_in(uint32_t file) {
    file_ = file;
    const MapTraits& t = per_file_ && file < per_file_->size() ? (*per_file_)[file] : ctx_.traits;
    const Mat3& l = t.map.linear;
    if (t.uniform) {
      turn_ = (1.0 / *t.uniform) * l;
      return max_abs_diff(turn_, Mat3::identity()) > 1e-12 ? StressMotion::Turns : StressMotion::Keeps;
    }
    // A symmetric linear part is a pure stretch (a scale along some axes):
    // it does not change a stress state. Anything else (a shear) also turns
    // the material by an amount this version does not work out.
    double big = 0;
    for (double x : l.a) big = std::max(big, std::abs(x));
    return max_abs_diff(l, l.transposed()) > 1e-12 * big ? StressMotion::Stale : StressMotion::Keeps;
  }

  void keyword_kept(KeywordRef ref, const Keyword& kw, const std::string& why) {
    // Only when the selection has elements of the kind the keyword names.
    for (const StressKeyword& sk : kStressKeywords)
      if (kw.name.rfind(sk.base, 0) == 0 && ctx_.selection.elements(sk.table).empty()) return;
    ctx_.report.not_followed.push_back({Severity::Warning, "not-followed", ctx_.deck.where(ref), why});
  }

  void cannot(const Record& rec, std::string_view field, const std::string& why) {
    ctx_.report.not_followed.push_back({Severity::Warning, "not-followed", rec.where(field), why});
  }

  // The header field that makes the record's cards other than the ones the
  // schema reads, or nullptr.
  static const char* undescribed(const Record& rec, const StressKeyword& sk) {
    if (rec.integer("large") != 0) return "large";
    for (const char* f : sk.extra_cards)
      if (f && rec.integer(f) != 0) return f;
    return nullptr;
  }

  void follow(KeywordRef ref, const StressKeyword& sk) {
    Deck& deck = ctx_.deck;
    const SpaceId space = deck.schema().space(sk.space);
    const int64_t offset = space == kNoSpace ? 0 : deck.id_offset(file_, space);
    const ElementTable& table = deck.elements(sk.table);
    const std::vector<uint32_t>& chosen = ctx_.selection.elements(sk.table);
    if (chosen.empty()) return;
    for (const Record& rec : records_of(deck, ref)) {
      if (const char* field = undescribed(rec, sk)) {
        // The reader took the unread cards for more records: none after this one can be trusted.
        std::string upper(field);
        std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char ch) { return char(std::toupper(ch)); });
        cannot(rec, field, "keeps its old stresses, and so does every record after it in this keyword: " + upper + "=" +
                               std::to_string(rec.integer(field)) + " gives a layout this version does not read");
        return;
      }
      const int64_t eid = rec.integer("eid");
      const auto row = table.find(eid == 0 ? 0 : eid + offset);
      if (!row || !std::binary_search(chosen.begin(), chosen.end(), *row)) continue;
      if (sk.table == TableKind::Beam && !beam_components_global(rec, *row)) continue;
      RecordEdit edit(deck, rec);
      const auto cards = rec.cards();
      for (size_t c = 0; c < cards.size(); ++c) {
        const CardDef& def = rec.definition(cards[c]);
        if (def.name != "stress") continue;
        std::array<double, 6> s{};
        for (size_t k = 0; k < 6; ++k) {
          const Value* v = card_value(def, cards[c], sk.components[k]);
          s[k] = v ? v->as_real(0) : 0;
        }
        const Mat3 turned = turn_ * Mat3::symmetric(s[0], s[3], s[5], s[1], s[4], s[2]) * turn_.transposed();
        const std::array<double, 6> out{turned(0, 0), turned(1, 1), turned(2, 2), turned(0, 1), turned(1, 2), turned(2, 0)};
        for (size_t k = 0; k < 6; ++k) edit.set_in_card(c, sk.components[k], out[k]);
      }
      commit(edit);
    }
  }

  // LOCAL=1 beam stresses are in the beam's own axes, which the nodes carry
  // along; LOCAL=0 ones are global for integrated sections, while resultant
  // beams (ELFORM 2, 12) give forces and moments in the local axes anyway.
  bool beam_components_global(const Record& rec, uint32_t row) {
    if (rec.integer("local") != 0) return false;
    const std::optional<int> elform = beam_elform(row);
    if (elform && (*elform == 1 || *elform == 4 || *elform == 5 || *elform == 11)) return true;
    if (elform && (*elform == 2 || *elform == 12)) return false;
    cannot(rec, "eid", "keeps its old stresses: " +
                           (elform ? "its beam section has ELFORM " + std::to_string(*elform) +
                                         ", for which this version does not know whether the cards are a global tensor"
                                   : std::string("its beam's section cannot be found")));
    return false;
  }

  std::optional<int> beam_elform(uint32_t row) {
    if (!model_) {
      ResolveOptions lenient;
      lenient.strict = false;
      model_ = resolve(ctx_.deck, lenient);
    }
    const ResolvedElements& beams = model_->elements(TableKind::Beam);
    if (row >= beams.size()) return std::nullopt;
    const ResolvedPart* part = model_->part(beams.pid[row]);
    const ResolvedSection* section = part ? model_->section(part->section_id) : nullptr;
    if (!section) return std::nullopt;
    return section->elform;
  }

  void commit(RecordEdit& e) {
    if (refused_ && file_ < refused_->size() && !(*refused_)[file_].empty()) {
      cannot(e.record(), "", "keeps its old values: " + (*refused_)[file_]);
      return;
    }
    std::string why;
    if (e.commit(why)) ++ctx_.report.initial_stresses;
    else cannot(e.record(), "", "keeps its old values: " + why);
  }

  FollowContext& ctx_;
  const std::vector<MapTraits>* per_file_;
  const std::vector<std::string>* refused_;
  uint32_t file_ = 0;
  Mat3 turn_ = Mat3::identity();
  std::optional<ResolvedModel> model_;  // for beam sections, built when first needed
};

}  // namespace

void follow_initial_stresses(FollowContext& ctx, const std::vector<MapTraits>* per_file,
                             const std::vector<std::string>* refused) {
  StressFollower(ctx, per_file, refused).run();
}

}  // namespace rigkit::morph::detail
