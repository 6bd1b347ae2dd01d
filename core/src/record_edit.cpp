#include "rigkit/core/record_edit.hpp"

#include <fmt/format.h>

#include <optional>

namespace rigkit {

namespace {
// The card and field index of the first field called `name` in the record,
// or in its `only`-th card when `only` is not SIZE_MAX.
bool find_field(Keyword& kw, const Record& rec, std::string_view name, size_t only, Card*& card, size_t& field) {
  const auto cards = rec.cards();
  for (size_t i = 0; i < cards.size(); ++i) {
    if (only != SIZE_MAX && i != only) continue;
    const Card& c = cards[i];
    const CardDef& def = kw.layout->cards[c.def];
    for (size_t f = 0; f < def.fields.size() && f < c.values.size(); ++f)
      if (def.fields[f].name == name) {
        card = &kw.cards[size_t(&c - kw.cards.data())];
        field = f;
        return true;
      }
  }
  return false;
}
}  // namespace

RecordEdit::RecordEdit(Deck& deck, const Record& record) : deck_(deck), record_(record) {}

bool RecordEdit::commit(std::string& why) {
  Keyword& kw = deck_.keyword(record_.ref());
  struct Target {
    Card* card;
    size_t field;
    double value;
  };
  std::vector<Target> targets;
  for (const auto& [name, only, v] : writes_) {
    Card* card = nullptr;
    size_t field = 0;
    if (!find_field(kw, record_, name, only, card, field)) {
      if (v == 0) continue;  // an absent card reads as 0 and stays right
      why = "field " + name + " has no card in this record";
      return false;
    }
    const Value& old = card->values[field];
    if (old.param) {
      why = "field " + name + " is given by the parameter " + old.text;
      return false;
    }
    if (old.kind != Value::Kind::Text && old.as_real(0) == v) continue;  // unchanged: the card keeps its text
    targets.push_back({card, field, v});
  }
  for (const Target& t : targets) {
    t.card->values[t.field] = Value::of_real(t.value);
    t.card->dirty = true;
  }
  writes_.clear();
  return true;
}

std::vector<std::string> write_fields(Deck& deck, const std::vector<FieldWrite>& writes) {
  std::vector<std::string> failures;
  for (const FieldWrite& w : writes) {
    const auto& files = deck.files();
    if (w.keyword.file >= files.size() || w.keyword.keyword >= files[w.keyword.file].keywords.size()) {
      failures.push_back(fmt::format("no keyword {} in file {}", w.keyword.keyword, w.keyword.file));
      continue;
    }
    const Keyword& kw = deck.keyword(w.keyword);
    std::optional<Record> found;
    for (const Record& r : records_of(deck, w.keyword))
      if (r.first_card() == w.first_card) found.emplace(r);
    if (!found) {
      failures.push_back(fmt::format("{}:{}: *{} has no record starting at card {}", files[w.keyword.file].name, kw.line,
                                     kw.name, w.first_card));
      continue;
    }
    RecordEdit edit(deck, *found);
    edit.set(w.field, w.value);
    std::string why;
    if (!edit.commit(why))
      failures.push_back(fmt::format("{}:{}: *{}: {}", files[w.keyword.file].name, found->line(), kw.name, why));
  }
  return failures;
}

}  // namespace rigkit
