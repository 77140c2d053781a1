#include <doctest/doctest.h>

#include <vector>

#include "detail/hash.h"

using namespace fas;

TEST_CASE("fact_hash is hash_fields and hash_fields_alt in one pass") {
  const std::vector<std::vector<Value>> facts = {
      {Value::integer(0)},
      {Value::symbol(SymbolId(3)), Value::integer(-7), Value::decimal(2.5), Value::string(SymbolId(9))},
      {Value::decimal(-0.0), Value::decimal(1e300), Value::integer(INT64_MIN), Value::integer(INT64_MAX)},
      {Value::symbol(SymbolId(1)), Value::symbol(SymbolId(1)), Value::symbol(SymbolId(2)), Value::integer(1), Value::integer(2),
       Value::integer(3), Value::integer(4), Value::integer(5), Value::integer(6)},
  };
  for (const auto& f : facts) {
    FactHash h = fact_hash(f);
    CHECK(h.main == hash_fields(f));
    CHECK(h.alt == hash_fields_alt(f));
  }
  // The values themselves: a search's node counts with the transposition table on, and its
  // goldens, depend on them.
  FactHash h = fact_hash(facts[1]);
  CHECK(h.main == 0x7573C83E0EFEF08Aull);
  CHECK(h.alt == 0x95A5D1B179C1D46Eull);
  // A field's kind counts: the integer 1 and the symbol of id 1 hash apart.
  CHECK(fact_hash(std::vector<Value>{Value::integer(1)}).main != fact_hash(std::vector<Value>{Value::symbol(SymbolId(1))}).main);
}
