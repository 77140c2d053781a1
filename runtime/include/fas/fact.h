// Facts as a host writes and reads them: a list of fields, the first naming the state
// ("Arrival", 3, "u1", "bulb"). A field is a symbol, an integer, a decimal or a string, as in a
// .fas file; symbols and strings carry their text, so a Field means the same in every session.
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <vector>

namespace fas {

class Field {
 public:
  enum class Kind : std::uint8_t { Symbol, Int, Decimal, String };

  static Field symbol(std::string name) { return Field(Kind::Symbol, std::move(name)); }
  static Field string(std::string text) { return Field(Kind::String, std::move(text)); }
  static Field integer(std::int64_t i) {
    Field f(Kind::Int, {});
    f.int_ = i;
    return f;
  }
  static Field decimal(double d) {
    Field f(Kind::Decimal, {});
    f.decimal_ = d;
    return f;
  }
  // For brace lists: {"Arrival", 3, "u1", "bulb"}. Text is a symbol; use Field::string for a
  // string.
  Field(const char* name) : Field(Kind::Symbol, name) {}  // NOLINT: implicit on purpose
  Field(std::string name) : Field(Kind::Symbol, std::move(name)) {}  // NOLINT
  template <std::integral I>
    requires(!std::same_as<I, bool> && !std::same_as<I, char>)
  Field(I i) : kind_(Kind::Int), int_(static_cast<std::int64_t>(i)) {}  // NOLINT
  template <std::floating_point D>
  Field(D d) : kind_(Kind::Decimal), decimal_(static_cast<double>(d)) {}  // NOLINT

  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] std::int64_t as_int() const { return int_; }
  [[nodiscard]] double as_decimal() const { return decimal_; }
  // A symbol's name or a string's text (empty for numbers).
  [[nodiscard]] const std::string& text() const { return text_; }
  // As it is written in a .fas file: bulb, 3, 2.5, "a string".
  [[nodiscard]] std::string to_string() const;

  // As facts compare: 1 and 1.0 differ, a symbol and a string of the same text differ.
  friend bool operator==(const Field& a, const Field& b) {
    return a.kind_ == b.kind_ && a.int_ == b.int_ && a.text_ == b.text_ &&
           (a.kind_ != Kind::Decimal || a.decimal_ == b.decimal_);
  }

 private:
  Field(Kind k, std::string text) : kind_(k), text_(std::move(text)) {}
  Kind kind_ = Kind::Int;
  std::int64_t int_ = 0;
  double decimal_ = 0;
  std::string text_;
};

// A fact or an action: its fields, the first naming it.
using Fact = std::vector<Field>;

// "(Arrival 3 u1 bulb)"
[[nodiscard]] std::string to_string(const Fact& fact);

}  // namespace fas
