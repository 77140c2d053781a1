// The checked program: every name resolved, every fact and pattern tied to a declared state,
// variables numbered per rule, constants interned. The input of the rule IR (and of the dumps).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "detail/graph.h"
#include "ast/ast.h"
#include "detail/distribution.h"
#include "detail/symbol_table.h"
#include "detail/value.h"

namespace fas::sema {

using ShapeId = Id<struct ShapeTag>;
using VarId = Id<struct VarTag>;
using ExprId = Id<struct CheckedExprTag>;

// Field types a state declaration may give a slot (`?n:int`); Any when none is given.
enum class Type : std::uint8_t { Any, Sym, Int, Num, Str };
std::string_view type_name(Type t);

struct Slot {
  bool is_const = false;
  Value constant = Value::integer(0);
  Type type = Type::Any;
  std::string name;  // the slot's ?name, for messages
};

struct Shape {
  Loc loc;
  std::vector<Slot> slots;
  bool from_stdlib = false;
};

struct Term {
  enum class Kind : std::uint8_t { Const, Var, Wildcard };
  Kind kind = Kind::Wildcard;
  Value value = Value::integer(0);
  VarId var;

  static Term constant(Value v) { return Term{Kind::Const, v, {}}; }
  static Term variable(VarId v) { return Term{Kind::Var, Value::integer(0), v}; }
};

struct Test;

struct Pattern {
  Loc loc;
  ShapeId shape;
  std::vector<Term> terms;
  bool negated = false;
  std::vector<Test> tests;  // a `not { ... }`'s own tests, over its local and outer variables
  bool from_delay = false;  // the lookup of `delay (Time ...)`, whose last term is the duration
  VarId fact_var;           // `?f <- (...)`
};

enum class ExprOp : std::uint8_t { Const, Var, Neg, Add, Sub, Mul, Div, Mod, Abs, Min, Max, Atan2, Sqrt, Floor };

struct Expr {
  ExprOp op = ExprOp::Const;
  Type type = Type::Any;
  Value value = Value::integer(0);  // Const
  VarId var;                        // Var
  ExprId lhs, rhs;
};

struct Test {
  Loc loc;
  ast::CmpOp op = ast::CmpOp::Eq;
  ExprId lhs, rhs;
};

// A fact to add or an action to emit: fields evaluated under the rule's bindings.
struct Tuple {
  Loc loc;
  std::vector<ExprId> fields;
  ShapeId shape;  // facts only
};

struct Delay {
  enum class Kind : std::uint8_t { Fixed, Expr } kind = Kind::Fixed;
  // Fixed: the duration, a constant or a distribution. Expr: the scale the computed duration
  // is multiplied by (constant 1 when the rule gives none).
  Distribution fixed = Distribution::constant(0);
  std::optional<double> plan;  // the point value the search plans on for `fixed` (else the mean)
  ExprId expr;                 // Expr: computed from the bindings (a lookup's duration among them)
};

struct Variable {
  std::string name;
  Type type = Type::Any;
  Loc loc;  // where it is first bound
  bool is_fact = false;
  bool local = false;  // bound only inside one `not`: invisible outside it
};

// The conditions of a rule or of the goal.
struct Body {
  std::vector<Pattern> patterns;  // in source order, negated ones among them
  std::vector<Test> tests;
  std::vector<Variable> vars;
};

struct Rule {
  std::string name;
  Loc loc;
  Body body;
  std::vector<std::uint32_t> deletes;  // indices into body.patterns
  std::vector<Tuple> adds;
  std::vector<Tuple> actions;
  Delay delay;
  std::int64_t priority = 1;
  bool unconditional = false;
  Distribution period;  // unconditional rules
  std::optional<double> period_plan;
};

struct Goal {
  Loc loc;
  Body body;
};

struct Fact {
  Loc loc;
  ShapeId shape;
  std::vector<Value> fields;
};

struct HeuristicChoice {
  bool assembly = false;  // else zero
  Pattern held;           // `held (...)`: an assembly at a robot
  std::uint16_t field = 0;
  std::optional<std::uint16_t> unit_field;  // a second variable: the unit (copy of a product)
  std::optional<Pattern> units;             // `units (...)`: a unit and its graph's name
  std::uint16_t units_unit = 0, units_graph = 0;
  std::int64_t robots = 1;
  double fetch = 0;
  std::optional<double> op_time;
};

struct Program {
  SymbolTable symbols;
  std::vector<Shape> shapes;
  std::vector<Fact> init;
  std::vector<Rule> rules;
  std::optional<Goal> goal;
  std::int64_t priority_levels = 10;
  std::vector<andor::Graph> graphs;
  std::vector<Expr> exprs;
  HeuristicChoice heuristic;

  [[nodiscard]] const Expr& expr(ExprId id) const { return exprs[id.index()]; }
};

}  // namespace fas::sema
