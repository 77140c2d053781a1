#include <doctest/doctest.h>

#include "sema/shape_index.h"

using namespace fas;
using namespace fas::sema;

namespace {
struct Fixture {
  SymbolTable symbols;
  std::vector<Shape> shapes;
  Diagnostics diags;
  Value sym(const char* s) { return Value::symbol(symbols.intern(s)); }
  sema::Slot c(const char* s) { return sema::Slot{true, sym(s), Type::Any, ""}; }
  static sema::Slot v(const char* name, Type t = Type::Any) { return sema::Slot{false, Value::integer(0), t, name}; }
  FieldInfo fc(Value x) { return FieldInfo{true, x, type_of(x), {}}; }
  static FieldInfo fv(Type t = Type::Any) { return FieldInfo{false, Value::integer(0), t, {}}; }

  Fixture() {
    shapes.push_back({{}, {c("Robot"), v("r"), c("Ready")}, false});
    shapes.push_back({{}, {c("Robot"), v("r"), c("Site"), v("s", Type::Int), v("k", Type::Sym), v("p")}, false});
    shapes.push_back({{}, {v("x"), c("colour"), v("c")}, false});
  }
};
}  // namespace

TEST_CASE("a shape admits tuples whose constants agree and whose values fit the slot types") {
  Fixture f;
  ShapeIndex idx(f.shapes, f.symbols);
  std::vector<FieldInfo> ready{f.fc(f.sym("Robot")), f.fv(), f.fc(f.sym("Ready"))};
  // (Robot ?r Ready) is admitted, and so is (?x colour ?c): ?r might hold `colour`.
  CHECK(idx.admit(ready, {}, [] { return std::string("t"); }, f.diags).size() == 2);
  std::vector<FieldInfo> site{f.fc(f.sym("Robot")), f.fv(), f.fc(f.sym("Site")), f.fc(Value::integer(3)),
                              f.fc(f.sym("Base")), f.fv()};
  CHECK(idx.admit(site, {}, [] { return std::string("t"); }, f.diags).size() == 1);
  // A shape whose head is a variable admits any head.
  std::vector<FieldInfo> colour{f.fc(f.sym("Cap")), f.fc(f.sym("colour")), f.fc(f.sym("red"))};
  CHECK(idx.admit(colour, {}, [] { return std::string("t"); }, f.diags).size() == 1);
  CHECK_FALSE(f.diags.has_errors());
  CHECK(idx.used(ShapeId(0)));
}

TEST_CASE("refusals say why: a type, an arity, or no shape at all") {
  Fixture f;
  ShapeIndex idx(f.shapes, f.symbols);
  std::vector<FieldInfo> bad_type{f.fc(f.sym("Robot")), f.fv(), f.fc(f.sym("Site")), f.fc(f.sym("one")),
                                  f.fc(f.sym("Base")), f.fv()};
  CHECK(idx.admit(bad_type, {}, [] { return std::string("t"); }, f.diags).empty());
  std::vector<FieldInfo> var_type{f.fc(f.sym("Robot")), f.fv(), f.fc(f.sym("Site")), f.fv(Type::Str),
                                  f.fv(), f.fv()};
  CHECK(idx.admit(var_type, {}, [] { return std::string("t"); }, f.diags).empty());
  std::vector<FieldInfo> short_one{f.fc(f.sym("Robot")), f.fv()};
  CHECK(idx.admit(short_one, {}, [] { return std::string("t"); }, f.diags).empty());
  std::vector<FieldInfo> typo{f.fc(f.sym("Robt")), f.fv(), f.fc(f.sym("Ready")), f.fv()};
  CHECK(idx.admit(typo, {}, [] { return std::string("t"); }, f.diags).empty());
  auto d = f.diags.all();
  REQUIRE(d.size() == 4);
  CHECK(d[0].kind == DiagKind::TypeMismatch);
  CHECK(d[1].kind == DiagKind::TypeMismatch);
  CHECK(d[2].kind == DiagKind::ArityMismatch);
  CHECK(d[3].kind == DiagKind::NoMatchingState);
  REQUIRE(d[3].notes.size() == 1);
  CHECK(d[3].notes[0].message.find("did you mean (Robot") == 0);
}

TEST_CASE("types join: an int slot narrows a num variable, symbols and numbers never meet") {
  CHECK(join(Type::Any, Type::Int) == Type::Int);
  CHECK(join(Type::Num, Type::Int) == Type::Int);
  CHECK_FALSE(join(Type::Sym, Type::Int));
  CHECK(fits(Type::Int, Type::Num));
  CHECK_FALSE(fits(Type::Num, Type::Int));
}
