// Which declared states admit a fact, pattern or added tuple, and the diagnostic when none does
// (with a "did you mean" for a misspelt head, since this is where typos are caught).
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "diag/diagnostic.h"
#include "sema/checked.h"

namespace fas::sema {

// What the checker knows of one field before matching it against the states.
struct FieldInfo {
  bool is_const = false;
  Value value = Value::integer(0);
  Type type = Type::Any;  // of a variable or an expression; Any when unknown
  Loc loc;

  static FieldInfo constant(Value v, Loc loc);
  static FieldInfo typed(Type t, Loc loc) { return FieldInfo{false, Value::integer(0), t, loc}; }
};

Type type_of(const Value& v);
inline FieldInfo FieldInfo::constant(Value v, Loc l) { return FieldInfo{true, v, type_of(v), l}; }
bool fits(Type t, Type slot);
// The type both a and b allow, or nothing if none does.
std::optional<Type> join(Type a, Type b);

class ShapeIndex {
 public:
  ShapeIndex(const std::vector<Shape>& shapes, const SymbolTable& symbols);

  // The states that admit `fields`, in declaration order, each marked used. When none does,
  // one diagnostic explains why (no shape, wrong arity, or wrong type) and the list is empty;
  // `describe` gives the tuple's text for it (called only then: data files admit millions).
  std::vector<ShapeId> admit(std::span<const FieldInfo> fields, Loc loc,
                             const std::function<std::string()>& describe, Diagnostics& diags);

  // The first state that admits `fields`, every admitting one marked used, as admit() does;
  // nothing, and no diagnostic, when none does (admit() then explains). Allocates nothing:
  // a data file's every fact.
  std::optional<ShapeId> first(std::span<const FieldInfo> fields);

  [[nodiscard]] bool used(ShapeId id) const { return used_[id.index()]; }
  [[nodiscard]] std::string text(ShapeId id) const;

 private:
  enum class Fit { Yes, Type, No };
  Fit fit(const Shape& s, std::span<const FieldInfo> fields, std::size_t* bad_field) const;
  [[nodiscard]] std::optional<SymbolId> head(const Shape& s) const;

  const std::vector<Shape>& shapes_;
  const SymbolTable& symbols_;
  std::vector<bool> used_;
  std::vector<std::vector<ShapeId>> by_arity_;  // in declaration order
};

}  // namespace fas::sema
