#include "json_shape.h"

namespace fas::cli {

nlohmann::json value_json(const SymbolTable& symbols, const Value& v) {
  switch (v.kind()) {
    case ValueKind::Int: return v.as_int();
    case ValueKind::Decimal: return v.as_decimal();
    case ValueKind::String: return nlohmann::json{{"string", std::string(symbols.text(v.as_symbol()))}};
    case ValueKind::Symbol: break;
  }
  return std::string(symbols.text(v.as_symbol()));
}

nlohmann::json tuple_json(const SymbolTable& symbols, std::span<const Value> t) {
  nlohmann::json a = nlohmann::json::array();
  for (const Value& v : t) a.push_back(value_json(symbols, v));
  return a;
}

nlohmann::json tuples_json(const SymbolTable& symbols, const std::vector<std::vector<Value>>& ts) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& t : ts) a.push_back(tuple_json(symbols, t));
  return a;
}

}  // namespace fas::cli
