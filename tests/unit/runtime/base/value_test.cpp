#include <doctest/doctest.h>

#include "detail/value.h"

using namespace fas;

TEST_CASE("symbols are interned once") {
  SymbolTable t;
  SymbolId a = t.intern("Robot");
  CHECK(t.intern("Robot") == a);
  CHECK(t.intern("Site") != a);
  CHECK(t.text(a) == "Robot");
  CHECK(t.find("Robot") == a);
  CHECK_FALSE(t.find("Buffer").valid());
}

TEST_CASE("values compare by kind and content: 1 and 1.0 are different fields") {
  SymbolTable t;
  CHECK(Value::integer(1) == Value::integer(1));
  CHECK_FALSE(Value::integer(1) == Value::decimal(1.0));
  CHECK_FALSE(Value::symbol(t.intern("a")) == Value::string(t.intern("a")));
  CHECK(Value::decimal(2.5).as_number() == 2.5);
  CHECK(Value::integer(-3).as_number() == -3.0);
}

TEST_CASE("values print as they are written") {
  SymbolTable t;
  CHECK(Value::symbol(t.intern("Base")).to_string(t) == "Base");
  CHECK(Value::string(t.intern("a \"b\"")).to_string(t) == "\"a \\\"b\\\"\"");
  CHECK(Value::integer(-7).to_string(t) == "-7");
  CHECK(Value::decimal(4.0).to_string(t) == "4.0");
  CHECK(Value::decimal(0.1).to_string(t) == "0.1");
}
