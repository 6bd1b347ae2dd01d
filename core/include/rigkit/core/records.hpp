#pragma once
// Reading generic keywords by field name, and saying where a value or a
// table row stands in its file. Field names are the schema's (the LS-DYNA
// manual's, in lower case), so code that interprets a keyword does not
// depend on card positions or on which optional cards a deck has.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rigkit/core/deck.hpp"

namespace rigkit {

// One record of a generic keyword: its consecutive cards with the same
// Card::record (one part of a *PART block, one *ELEMENT_MASS line, ...).
class Record {
 public:
  Record(const Deck& deck, KeywordRef kw, uint32_t first_card, uint32_t end_card);

  KeywordRef ref() const { return kw_; }
  uint32_t first_card() const { return first_; }  // index into keyword().cards
  const Keyword& keyword() const { return deck_->keyword(kw_); }
  std::span<const Card> cards() const;
  const CardDef& definition(const Card& card) const { return keyword().layout->cards[card.def]; }

  // The first field called `name` among the cards present, or nullptr.
  const Value* value(std::string_view name) const;
  // Numbers; `fallback` when the field is blank or its card is absent.
  double real(std::string_view name, double fallback = 0) const;
  int64_t integer(std::string_view name, int64_t fallback = 0) const;
  bool is_blank(std::string_view name) const;
  std::string text(std::string_view name) const;

  // Line of the record's first card, and the location of a field for
  // messages (the keyword line if no card of the record has the field).
  uint32_t line() const;
  Location where(std::string_view field) const;

 private:
  const Card* card_with(std::string_view name, size_t& field) const;
  const Deck* deck_;
  KeywordRef kw_;
  uint32_t first_, end_;
};

// The records of a generic keyword (none for verbatim and table keywords).
std::vector<Record> records_of(const Deck& deck, KeywordRef kw);

// A field of one card by name, or nullptr.
const Value* card_value(const CardDef& def, const Card& card, std::string_view name);

// Where a node or element row was read: its file, the line of its first
// card, its keyword. Rows are not stored with line numbers, so this reads
// the keyword's lines again; it is meant for messages.
Location row_location(const Deck& deck, TableKind kind, uint32_t row, std::string field = {});

}  // namespace rigkit
