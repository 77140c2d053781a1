#include "fact_text.h"

#include <fmt/format.h>

namespace fas::cli {

// Appended in place: a trace prints a tuple per firing and the final facts one each, so no
// temporary strings (a symbol's text is appended from the table, an integer's digits formatted
// into the line).
void append_tuple(std::string& out, const SymbolTable& symbols, std::span<const Value> t) {
  out += '(';
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i) out += ' ';
    if (t[i].kind() == ValueKind::Symbol) {
      out += symbols.text(t[i].as_symbol());
    } else if (t[i].kind() == ValueKind::Int) {
      fmt::format_int digits(t[i].as_int());
      out.append(digits.data(), digits.size());
    } else {
      out += t[i].to_string(symbols);
    }
  }
  out += ')';
}

std::string tuple_text(const SymbolTable& symbols, std::span<const Value> t) {
  std::string out;
  append_tuple(out, symbols, t);
  return out;
}

std::string actions_text(const SymbolTable& symbols, const std::vector<std::vector<Value>>& actions) {
  std::string out;
  for (const auto& a : actions) {
    if (!out.empty()) out += ' ';
    append_tuple(out, symbols, a);
  }
  return out.empty() ? "-" : out;
}

}  // namespace fas::cli
