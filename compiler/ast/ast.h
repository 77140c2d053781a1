// The syntax tree of .fas and .aog files, as written: names are text, nothing is resolved.
// Expressions live in one vector per file and refer to each other by ExprId.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "source/source_manager.h"

namespace fas::ast {

using ExprId = Id<struct ExprTag>;

enum class LitKind : std::uint8_t { Symbol, Int, Decimal, String };

struct Literal {
  LitKind kind = LitKind::Symbol;
  std::string text;  // the symbol, or the string's contents unescaped
  std::int64_t i = 0;
  double d = 0;
};

enum class ExprKind : std::uint8_t { Literal, Var, Wildcard, Neg, Binary, Call };
enum class BinOp : std::uint8_t { Add, Sub, Mul, Div, Mod };
enum class CmpOp : std::uint8_t { Eq, Ne, Lt, Le, Gt, Ge };

// Laid out small (112 bytes): a data file's facts are millions of literal expressions.
struct Expr {
  Loc loc;
  ExprKind kind = ExprKind::Literal;
  BinOp op = BinOp::Add;  // Binary
  ExprId lhs, rhs;        // Neg uses lhs
  Literal lit;            // Literal; lit.text is also a Var's name (without '?') or a Call's function
  std::vector<ExprId> args;  // Call

  // A Var's name (without '?') or a Call's function.
  [[nodiscard]] const std::string& name() const { return lit.text; }
};

struct Tuple {
  Loc loc;  // the opening parenthesis
  std::vector<ExprId> fields;
};

struct ShapeField {
  Loc loc;
  bool is_slot = false;  // ?name (optionally :type), else a constant
  std::string var;
  std::string type;  // empty: any
  Loc type_loc;
  Literal constant;
};

struct Shape {
  Loc loc;
  std::vector<ShapeField> fields;
};

enum class CondKind : std::uint8_t { Pattern, Not, Test };

struct Condition {
  CondKind kind = CondKind::Pattern;
  Loc loc;
  Tuple tuple;             // Pattern, Not
  std::string fact_var;    // Pattern: `?f <- (...)`
  Loc fact_var_loc;
  CmpOp op = CmpOp::Eq;    // Test
  ExprId lhs, rhs;
  std::vector<Condition> tests;  // Not: `not { (pattern) tests... }`
};

struct DeleteItem {
  Loc loc;
  bool is_fact_var = false;
  std::string fact_var;
  Tuple tuple;
};

struct DelaySpec {
  enum class Kind : std::uint8_t { None, Expr, Lookup } kind = Kind::None;
  Loc loc;
  ExprId value;                 // Expr
  std::optional<ExprId> plan;   // Expr: `plan P`, the point value the search uses
  std::string lookup_head;      // Lookup: `(Time Robot ?r op1)`; head is its first word
  Tuple lookup;                 // the fields after the head
};

enum class SectionKind : std::uint8_t { Pre, Delete, Add, Action, Delay, Priority, Unconditional };

struct SectionRef {
  SectionKind kind;
  Loc loc;
};

struct Rule {
  std::string name;
  Loc loc;
  std::vector<SectionRef> sections;  // in source order, to find duplicates
  std::vector<Condition> pre;
  std::vector<DeleteItem> deletes;
  std::vector<Tuple> adds;
  std::vector<Tuple> actions;
  DelaySpec delay;
  std::optional<std::int64_t> priority;
  Loc priority_loc;
  bool unconditional = false;  // `unconditional every T` (NULL or absent: false)
  DelaySpec period;
};

struct Import {
  std::string path;
  Loc loc;
};

struct Goal {
  Loc loc;
  std::vector<Condition> conditions;
};

struct HeuristicDecl {
  std::string name;
  Loc loc;
  std::optional<Tuple> held;
  std::optional<Tuple> units;  // `units (Unit ?unit ?graph)`: the units in play and their graphs
  std::optional<std::int64_t> robots;
  std::optional<double> fetch, op_time;
  Loc robots_loc, fetch_loc, op_time_loc;
};

struct Priorities {
  std::int64_t levels = 0;
  Loc loc;
};

struct FasFile {
  SourceId file;
  std::vector<Import> imports;
  std::vector<Shape> shapes;
  std::vector<Tuple> init;
  std::vector<Rule> rules;
  std::vector<Goal> goals;
  std::vector<Priorities> priorities;
  std::vector<HeuristicDecl> heuristics;
  std::vector<Expr> exprs;

  [[nodiscard]] const Expr& expr(ExprId id) const { return exprs[id.index()]; }
};

// --- .aog ---

struct Name {
  std::string text;
  Loc loc;
};

struct Number {
  bool is_int = true;
  std::int64_t i = 0;
  double d = 0;
  Loc loc;
  [[nodiscard]] double value() const { return is_int ? static_cast<double>(i) : d; }
};

struct TimeSpec {
  Loc loc;
  std::string function;  // empty: a constant, args[0]
  std::vector<Number> args;
};

struct NodeDecl {
  Name name;
  std::vector<Name> parts;
};

struct OpDecl {
  Name name;
  Name kind;
  Name parent;
  std::vector<Name> children;
  std::optional<Number> weight;
  std::optional<TimeSpec> time;
  Loc loc;
};

struct AogFile {
  SourceId file;
  Name graph;
  std::vector<Name> parts;
  std::vector<NodeDecl> nodes;
  std::vector<OpDecl> ops;
};

// --- a whole compilation ---

struct Module {
  SourceId file;
  std::variant<FasFile, AogFile> content;
};

// Every file of a compilation, each once, imports before the files that import them.
struct Program {
  std::vector<Module> modules;
};

}  // namespace fas::ast
