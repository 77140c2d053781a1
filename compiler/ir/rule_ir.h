// The rule IR: each rule as the chain of conditions the network will test, in network order
// (positive patterns as written, then the `not`s), with variables resolved to slots (level,
// field), repeated variables turned into equality joins, and comparisons placed at the first
// level where all their variables are bound. Right-hand sides use the runtime's expressions.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "detail/graph.h"
#include "detail/compiled_rules.h"

namespace fas::ir {

struct Condition {
  bool negated = false;
  std::uint16_t arity = 0;
  std::vector<ConstTest> consts;
  std::vector<SameTest> sames;
  std::vector<JoinTest> joins;
  std::vector<ExprId> filters;
};

struct Rule {
  std::string name;
  bool is_goal = false;
  bool never = false;  // a comparison of constants that is false: the rule can never fire
  std::vector<Condition> conditions;
  fas::Rule info;      // the right-hand side, priority, variables (terminal not yet set)
};

struct Program {
  SymbolTable symbols;
  std::vector<State> states;
  std::vector<Expr> exprs;
  std::vector<Rule> rules;
  std::optional<Rule> goal;
  FactList init;
  std::int64_t priority_levels = 10;
  std::vector<andor::Graph> graphs;
  Heuristic heuristic;
};

std::string dump(const Program& program);

}  // namespace fas::ir
