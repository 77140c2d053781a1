#include "sema/shape_index.h"

#include <algorithm>

#include <fmt/format.h>

namespace fas::sema {

std::string_view type_name(Type t) {
  switch (t) {
    case Type::Any: return "any";
    case Type::Sym: return "sym";
    case Type::Int: return "int";
    case Type::Num: return "num";
    case Type::Str: return "str";
  }
  return "any";
}

Type type_of(const Value& v) {
  switch (v.kind()) {
    case ValueKind::Symbol: return Type::Sym;
    case ValueKind::Int: return Type::Int;
    case ValueKind::Decimal: return Type::Num;
    case ValueKind::String: return Type::Str;
  }
  return Type::Any;
}

bool fits(Type t, Type slot) {
  return slot == Type::Any || t == Type::Any || t == slot || (t == Type::Int && slot == Type::Num);
}

std::optional<Type> join(Type a, Type b) {
  if (a == Type::Any) return b;
  if (b == Type::Any || a == b) return a;
  if ((a == Type::Int && b == Type::Num) || (a == Type::Num && b == Type::Int)) return Type::Int;
  return std::nullopt;
}

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string kind_word(const Value& v) {
  switch (v.kind()) {
    case ValueKind::Symbol: return "the symbol";
    case ValueKind::Int: return "the integer";
    case ValueKind::Decimal: return "the decimal";
    case ValueKind::String: return "the string";
  }
  return "";
}

}  // namespace

ShapeIndex::ShapeIndex(const std::vector<Shape>& shapes, const SymbolTable& symbols)
    : shapes_(shapes), symbols_(symbols), used_(shapes.size(), false) {
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    std::size_t arity = shapes[i].slots.size();
    if (arity >= by_arity_.size()) by_arity_.resize(arity + 1);
    by_arity_[arity].push_back(ShapeId::from_index(i));
  }
}

std::optional<ShapeId> ShapeIndex::first(std::span<const FieldInfo> fields) {
  if (fields.size() >= by_arity_.size()) return std::nullopt;
  std::optional<ShapeId> found;
  for (ShapeId id : by_arity_[fields.size()]) {
    std::size_t bad = 0;
    if (fit(shapes_[id.index()], fields, &bad) != Fit::Yes) continue;
    used_[id.index()] = true;
    if (!found) found = id;
  }
  return found;
}

std::optional<SymbolId> ShapeIndex::head(const Shape& s) const {
  if (s.slots.empty() || !s.slots[0].is_const || s.slots[0].constant.kind() != ValueKind::Symbol)
    return std::nullopt;
  return s.slots[0].constant.as_symbol();
}

std::string ShapeIndex::text(ShapeId id) const {
  const Shape& s = shapes_[id.index()];
  std::string out = "(";
  for (std::size_t i = 0; i < s.slots.size(); ++i) {
    const Slot& sl = s.slots[i];
    if (i) out += ' ';
    out += sl.is_const ? sl.constant.to_string(symbols_)
                       : "?" + sl.name + (sl.type == Type::Any ? "" : ":" + std::string(type_name(sl.type)));
  }
  return out + ")";
}

ShapeIndex::Fit ShapeIndex::fit(const Shape& s, std::span<const FieldInfo> fields,
                                std::size_t* bad_field) const {
  if (s.slots.size() != fields.size()) return Fit::No;
  Fit result = Fit::Yes;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Slot& sl = s.slots[i];
    const FieldInfo& f = fields[i];
    if (sl.is_const) {
      if (f.is_const ? !(f.value == sl.constant) : !fits(f.type, type_of(sl.constant))) return Fit::No;
    } else if (!fits(f.is_const ? type_of(f.value) : f.type, sl.type)) {
      if (result == Fit::Yes) *bad_field = i;
      result = Fit::Type;
    }
  }
  return result;
}

std::vector<ShapeId> ShapeIndex::admit(std::span<const FieldInfo> fields, Loc loc,
                                       const std::function<std::string()>& describe,
                                       Diagnostics& diags) {
  std::vector<ShapeId> admitting;
  std::optional<ShapeId> type_only;
  std::size_t bad_field = 0;
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    std::size_t bad = 0;
    Fit f = fit(shapes_[i], fields, &bad);
    if (f == Fit::Yes) admitting.push_back(ShapeId::from_index(i));
    else if (f == Fit::Type && !type_only) {
      type_only = ShapeId::from_index(i);
      bad_field = bad;
    }
  }
  for (ShapeId id : admitting) used_[id.index()] = true;
  if (!admitting.empty()) return admitting;

  if (type_only) {
    const Shape& s = shapes_[type_only->index()];
    const FieldInfo& f = fields[bad_field];
    const Slot& sl = s.slots[bad_field];
    std::string got = f.is_const ? kind_word(f.value) + " " + f.value.to_string(symbols_)
                                 : "a value of type " + std::string(type_name(f.type));
    Diagnostic& d = diags.report(DiagKind::TypeMismatch, f.loc.valid() ? f.loc : loc,
        fmt::format("field {} of {} is {}, but ?{} is declared {}", bad_field + 1, describe(), got,
                    sl.name, type_name(sl.type)));
    d.notes.push_back({s.loc, fmt::format("the state {} is declared here", this->text(*type_only))});
    used_[type_only->index()] = true;
    return {};
  }

  std::optional<SymbolId> want;
  if (!fields.empty() && fields[0].is_const && fields[0].value.kind() == ValueKind::Symbol)
    want = fields[0].value.as_symbol();
  std::vector<ShapeId> same_head;
  for (std::size_t i = 0; i < shapes_.size(); ++i)
    if (want && head(shapes_[i]) == want) same_head.push_back(ShapeId::from_index(i));

  if (!same_head.empty()) {
    bool arity_differs = std::none_of(same_head.begin(), same_head.end(), [&](ShapeId id) {
      return shapes_[id.index()].slots.size() == fields.size();
    });
    std::string head_text(symbols_.text(*want));
    Diagnostic& d = arity_differs
        ? diags.report(DiagKind::ArityMismatch, loc,
                       fmt::format("{} has {} field{}, but no declared state of {} has that many",
                                   describe(), fields.size(), fields.size() == 1 ? "" : "s", head_text))
        : diags.report(DiagKind::NoMatchingState, loc,
                       fmt::format("no declared state admits {}", describe()));
    for (std::size_t k = 0; k < same_head.size() && k < 4; ++k)
      d.notes.push_back({shapes_[same_head[k].index()].loc,
                         fmt::format("{} is declared here", this->text(same_head[k]))});
    return {};
  }

  Diagnostic& d = diags.report(DiagKind::NoMatchingState, loc,
                               fmt::format("no declared state admits {}", describe()));
  if (want) {
    // A head close to a declared one is most likely a typo.
    std::string_view got = symbols_.text(*want);
    std::optional<ShapeId> best;
    std::size_t best_d = std::max<std::size_t>(2, got.size() / 3) + 1;
    for (std::size_t i = 0; i < shapes_.size(); ++i) {
      auto h = head(shapes_[i]);
      if (!h) continue;
      std::size_t dist = edit_distance(got, symbols_.text(*h));
      if (dist < best_d) {
        best_d = dist;
        best = ShapeId::from_index(i);
      }
    }
    if (best)
      d.notes.push_back({shapes_[best->index()].loc,
                         fmt::format("did you mean {}?", this->text(*best))});
    else
      d.notes.push_back({Loc{}, fmt::format("declare its shape in a `states {{ ... }}` block")});
  }
  return {};
}

}  // namespace fas::sema
