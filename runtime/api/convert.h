// Between the host's Fields (text) and the runtime's Values (interned ids).
#pragma once

#include <span>
#include <vector>

#include "detail/value.h"
#include "fas/fact.h"

namespace fas::api {

Value to_value(const Field& f, SymbolTable& symbols);
std::vector<Value> to_values(const Fact& fact, SymbolTable& symbols);
// The same without interning: a symbol or string the table lacks becomes an invalid id, which
// equals no value there (a lookup or a check that must not grow the table).
std::vector<Value> peek_values(const Fact& fact, const SymbolTable& symbols);
Field to_field(const Value& v, const SymbolTable& symbols);
Fact to_fact(std::span<const Value> fields, const SymbolTable& symbols);
std::vector<Fact> to_facts(const std::vector<std::vector<Value>>& facts, const SymbolTable& symbols);

}  // namespace fas::api
