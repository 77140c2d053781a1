// The one JSON shape of fasc's outputs (docs/json.md): a field is a JSON string (a symbol), a
// number (an integer, or a decimal), or {"string": text}; a fact or an action is an array of
// fields, its name first; times are numbers of time units. Every top-level output object names
// the shape's version.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "detail/value.h"

namespace fas::cli {

inline constexpr int kJsonVersion = 1;

nlohmann::json value_json(const SymbolTable& symbols, const Value& v);
nlohmann::json tuple_json(const SymbolTable& symbols, std::span<const Value> t);
nlohmann::json tuples_json(const SymbolTable& symbols, const std::vector<std::vector<Value>>& ts);

// The other way: a field of the shape as a Value, its symbol or string interned in `symbols`;
// nothing for JSON that is not a field (`true`, an object other than {"string": text}, ...).
std::optional<Value> json_value(SymbolTable& symbols, const nlohmann::json& j);

}  // namespace fas::cli
