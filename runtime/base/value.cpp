#include "detail/value.h"

#include <charconv>

namespace fas {

std::string format_decimal(double d) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);
  std::string s(buf, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

namespace {
std::string quote(std::string_view raw) {
  std::string out = "\"";
  for (char c : raw) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  return out + "\"";
}
}  // namespace

std::string Value::to_string(const SymbolTable& symbols) const {
  switch (kind_) {
    case ValueKind::Symbol: return std::string(symbols.text(as_symbol()));
    case ValueKind::String: return quote(symbols.text(as_symbol()));
    case ValueKind::Int: return std::to_string(bits_);
    case ValueKind::Decimal: return format_decimal(as_decimal());
  }
  return {};
}

}  // namespace fas
