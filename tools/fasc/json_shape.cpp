#include "json_shape.h"

#include <cstdint>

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

std::optional<Value> json_value(SymbolTable& symbols, const nlohmann::json& j) {
  if (j.is_string()) return Value::symbol(symbols.intern(j.get<std::string>()));
  if (j.is_number_integer()) {
    if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) return std::nullopt;
    return Value::integer(j.get<std::int64_t>());
  }
  if (j.is_number_float()) return Value::decimal(j.get<double>());
  if (j.is_object() && j.size() == 1 && j.contains("string") && j["string"].is_string())
    return Value::string(symbols.intern(j["string"].get<std::string>()));
  return std::nullopt;
}

}  // namespace fas::cli
