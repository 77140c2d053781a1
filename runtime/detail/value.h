// A field of a fact: a symbol, an integer, a decimal or a string. Symbols and strings are ids
// into the rule set's SymbolTable, so a Value is 16 bytes and compares without the table.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "detail/symbol_table.h"

namespace fas {

enum class ValueKind : std::uint8_t { Symbol, Int, Decimal, String };

class Value {
 public:
  static Value symbol(SymbolId s) { return Value(ValueKind::Symbol, s.value); }
  static Value string(SymbolId s) { return Value(ValueKind::String, s.value); }
  static Value integer(std::int64_t i) { return Value(ValueKind::Int, i); }
  static Value decimal(double d) {
    Value v(ValueKind::Decimal, 0);
    std::memcpy(&v.bits_, &d, sizeof d);
    return v;
  }

  [[nodiscard]] ValueKind kind() const { return kind_; }
  [[nodiscard]] bool is_int() const { return kind_ == ValueKind::Int; }
  [[nodiscard]] bool is_number() const { return kind_ == ValueKind::Int || kind_ == ValueKind::Decimal; }
  [[nodiscard]] SymbolId as_symbol() const { return SymbolId(static_cast<std::uint32_t>(bits_)); }
  [[nodiscard]] std::int64_t as_int() const { return bits_; }
  [[nodiscard]] double as_decimal() const {
    double d;
    std::memcpy(&d, &bits_, sizeof d);
    return d;
  }
  // Integers and decimals as a double, for arithmetic and comparisons across the two.
  [[nodiscard]] double as_number() const {
    return kind_ == ValueKind::Int ? static_cast<double>(bits_) : as_decimal();
  }

  // Identity, as facts are compared: 1 and 1.0 are different fields (as in CLIPS).
  friend bool operator==(const Value& a, const Value& b) {
    return a.kind_ == b.kind_ && a.bits_ == b.bits_;
  }

  // The text of the value as it is written in a .fas file.
  [[nodiscard]] std::string to_string(const SymbolTable& symbols) const;

 private:
  Value(ValueKind k, std::int64_t bits) : bits_(bits), kind_(k) {}
  std::int64_t bits_;
  ValueKind kind_;
};

// The shortest text that reads back as the same double (and always shows it is a decimal).
std::string format_decimal(double d);

}  // namespace fas
