#include "fact_text.h"

namespace fas::cli {

std::string tuple_text(const SymbolTable& symbols, std::span<const Value> t) {
  std::string out = "(";
  for (std::size_t i = 0; i < t.size(); ++i) out += (i ? " " : "") + t[i].to_string(symbols);
  return out + ")";
}

std::string actions_text(const SymbolTable& symbols, const std::vector<std::vector<Value>>& actions) {
  std::string out;
  for (const auto& a : actions) out += (out.empty() ? "" : " ") + tuple_text(symbols, a);
  return out.empty() ? "-" : out;
}

}  // namespace fas::cli
