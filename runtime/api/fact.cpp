#include "fas/fact.h"

#include "api/convert.h"

namespace fas {

std::string Field::to_string() const {
  SymbolTable t;  // one formatting, the runtime's
  return api::to_value(*this, t).to_string(t);
}

std::string to_string(const Fact& fact) {
  std::string s = "(";
  for (std::size_t i = 0; i < fact.size(); ++i) s += (i ? " " : "") + fact[i].to_string();
  return s + ")";
}

namespace api {

Value to_value(const Field& f, SymbolTable& symbols) {
  switch (f.kind()) {
    case Field::Kind::Symbol: return Value::symbol(symbols.intern(f.text()));
    case Field::Kind::String: return Value::string(symbols.intern(f.text()));
    case Field::Kind::Int: return Value::integer(f.as_int());
    case Field::Kind::Decimal: return Value::decimal(f.as_decimal());
  }
  return Value::integer(0);
}

std::vector<Value> to_values(const Fact& fact, SymbolTable& symbols) {
  std::vector<Value> out;
  out.reserve(fact.size());
  for (const Field& f : fact) out.push_back(to_value(f, symbols));
  return out;
}

std::vector<Value> peek_values(const Fact& fact, const SymbolTable& symbols) {
  std::vector<Value> out;
  out.reserve(fact.size());
  for (const Field& f : fact) {
    if (f.kind() == Field::Kind::Symbol) out.push_back(Value::symbol(symbols.find(f.text())));
    else if (f.kind() == Field::Kind::String) out.push_back(Value::string(symbols.find(f.text())));
    else {
      SymbolTable none;
      out.push_back(to_value(f, none));
    }
  }
  return out;
}

Field to_field(const Value& v, const SymbolTable& symbols) {
  switch (v.kind()) {
    case ValueKind::Symbol: return Field::symbol(std::string(symbols.text(v.as_symbol())));
    case ValueKind::String: return Field::string(std::string(symbols.text(v.as_symbol())));
    case ValueKind::Int: return Field::integer(v.as_int());
    case ValueKind::Decimal: return Field::decimal(v.as_decimal());
  }
  return Field::integer(0);
}

Fact to_fact(std::span<const Value> fields, const SymbolTable& symbols) {
  Fact out;
  out.reserve(fields.size());
  for (const Value& v : fields) out.push_back(to_field(v, symbols));
  return out;
}

std::vector<Fact> to_facts(const std::vector<std::vector<Value>>& facts, const SymbolTable& symbols) {
  std::vector<Fact> out;
  out.reserve(facts.size());
  for (const auto& f : facts) out.push_back(to_fact(f, symbols));
  return out;
}

}  // namespace api
}  // namespace fas
