#pragma once
// Editing one record of a generic keyword by field name. New values are
// collected first and written together, so that an item either follows a
// transformation completely or keeps all its old values. Only the cards
// whose values change are re-formatted (in their own format); every other
// byte of the file is written as it was read.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rigkit/core/affine.hpp"
#include "rigkit/core/deck.hpp"
#include "rigkit/core/records.hpp"

namespace rigkit {

class RecordEdit {
 public:
  RecordEdit(Deck& deck, const Record& record);

  const Record& record() const { return record_; }
  double real(std::string_view name) const { return record_.real(name); }
  int64_t integer(std::string_view name) const { return record_.integer(name); }
  Vec3 vec(std::string_view x, std::string_view y, std::string_view z) const { return {real(x), real(y), real(z)}; }
  bool present(std::string_view name) const { return record_.value(name) != nullptr; }

  void set(std::string_view name, double v) { writes_.push_back({std::string(name), kFirstCard, v}); }
  // The field `name` of the record's `card`-th card (index into
  // record().cards()), for records that repeat a card (stress cards).
  void set_in_card(size_t card, std::string_view name, double v) { writes_.push_back({std::string(name), card, v}); }
  void set(std::string_view x, std::string_view y, std::string_view z, const Vec3& v) {
    set(x, v[0]);
    set(y, v[1]);
    set(z, v[2]);
  }
  // Writes the collected values, marking only cards whose values change.
  // Returns false, writing nothing, when a field holds a &parameter or a
  // changed value has no card to go to; `why` then says which.
  bool commit(std::string& why);

 private:
  static constexpr size_t kFirstCard = SIZE_MAX;  // the first card of the record with the field
  struct Write {
    std::string name;
    size_t card;
    double value;
  };
  Deck& deck_;
  Record record_;
  std::vector<Write> writes_;
};

}  // namespace rigkit

namespace rigkit {

// One field of the record whose first card is `first_card` of `keyword`.
struct FieldWrite {
  KeywordRef keyword;
  uint32_t first_card = 0;
  std::string field;
  double value = 0;
};

// Writes each value into its record (RecordEdit per record). Returns one
// sentence per write that could not be made (no such record, a field held
// by a &parameter, no card for it); the others are made.
std::vector<std::string> write_fields(Deck& deck, const std::vector<FieldWrite>& writes);

}  // namespace rigkit
