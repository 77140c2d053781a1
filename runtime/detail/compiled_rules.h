// A compiled rule set: the RETE network, the rules' right-hand sides, the initial facts and the
// symbol table. Immutable once built (by the compiler, or by loading a .fasb file) and shared by
// every session that runs it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "detail/distribution.h"
#include "detail/graph.h"
#include "detail/id.h"
#include "detail/symbol_table.h"
#include "detail/fact_list.h"
#include "detail/value.h"

namespace fas {

using RuleId = Id<struct RuleTag>;
using AlphaId = Id<struct AlphaTag>;
using NodeId = Id<struct BetaNodeTag>;
using ExprId = Id<struct RuntimeExprTag>;

// Where a variable's value is in a match: field `field` of the fact at `level` (the level-th
// condition of the rule, counted from 0 in network order).
struct Slot {
  std::uint16_t level = 0;
  std::uint16_t field = 0;
  friend bool operator==(const Slot&, const Slot&) = default;
};

enum class ExprOp : std::uint8_t {
#define FASC_EXPR_OP(e, text) e,
#include "detail/expr_ops.def"
#undef FASC_EXPR_OP
};

constexpr bool is_comparison(ExprOp op) { return op >= ExprOp::Eq && op <= ExprOp::Ge; }
constexpr bool is_function(ExprOp op) { return op >= ExprOp::Abs; }
// How many operands (lhs, then rhs) an operation reads.
constexpr int operand_count(ExprOp op) {
  switch (op) {
    case ExprOp::Const:
    case ExprOp::Slot: return 0;
    case ExprOp::Neg:
    case ExprOp::Abs:
    case ExprOp::Sqrt:
    case ExprOp::Floor: return 1;
    default: return 2;
  }
}

// An expression over the facts of a match: a tree in the rule set's pool.
struct Expr {
  ExprOp op = ExprOp::Const;
  Value value = Value::integer(0);  // Const
  Slot slot;                        // Slot
  ExprId lhs, rhs;
};

// --- the alpha network: tests on one fact ---

struct ConstTest {
  std::uint16_t field;
  Value value;
  friend bool operator==(const ConstTest&, const ConstTest&) = default;
};

struct SameTest {  // a variable repeated inside one pattern: (Pair ?x ?x)
  std::uint16_t a, b;
  friend bool operator==(const SameTest&, const SameTest&) = default;
};

// The facts of one arity that pass the constant tests; shared by every pattern of the same
// shape and constants.
struct AlphaNode {
  std::uint16_t arity = 0;
  std::vector<ConstTest> consts;
  std::vector<SameTest> sames;
  std::vector<NodeId> successors;  // join and negative nodes fed by this memory, deepest first
};

// --- the beta network: joins of facts into matches ---

// token[left.level].field == fact[right_field]
struct JoinTest {
  Slot left;
  std::uint16_t right_field;
  friend bool operator==(const JoinTest&, const JoinTest&) = default;
};

enum class NodeKind : std::uint8_t {
#define FASC_NODE_KIND(e, text) e,
#include "detail/node_kinds.def"
#undef FASC_NODE_KIND
};

// Each join or negative node keeps its own output matches (its beta memory). `level` is the
// length of those matches; the fact a node joins is at level - 1.
struct BetaNode {
  NodeKind kind = NodeKind::Root;
  NodeId parent;
  AlphaId alpha;                  // Join, Negative
  std::uint16_t level = 0;
  std::vector<JoinTest> tests;    // equalities, hash-indexed on both sides
  std::vector<ExprId> filters;    // other comparisons, evaluated once their variables are bound
  std::vector<NodeId> children;
  RuleId rule;                    // Terminal: the rule (invalid for the goal's terminal)
};

// --- right-hand sides ---

struct Template {  // a fact to add or an action to emit
  std::vector<ExprId> fields;
};

struct Delay {
  enum class Kind : std::uint8_t { Fixed, Expr } kind = Kind::Fixed;
  // Fixed: the duration. Expr: the scale the computed duration is multiplied by (constant 1
  // unless the rule says `delay EXPR * DIST`).
  Distribution fixed = Distribution::constant(0);
  std::optional<double> plan;
  ExprId expr;
  // The point value of `fixed` the search plans on: the plan value, else the mean. For Fixed it
  // is the duration, for Expr the scale.
  [[nodiscard]] double plan_value() const { return plan ? *plan : fixed.mean(); }
  // True when the simulator's duration can differ from the planned one.
  [[nodiscard]] bool stochastic() const { return fixed.kind != DistributionKind::Constant; }
};

struct VarInfo {  // for traces: a variable's name and where its value is
  std::string name;
  Slot slot;
};

struct Rule {
  std::string name;
  std::int64_t priority = 1;
  NodeId terminal;
  std::uint16_t levels = 0;                 // conditions in network order
  std::vector<std::uint16_t> deletes;       // levels whose facts the rule deletes
  std::vector<Template> adds;
  std::vector<Template> actions;
  Delay delay;
  bool unconditional = false;
  Distribution period;
  std::optional<double> period_plan;
  std::vector<VarInfo> vars;
  std::vector<std::uint16_t> pattern_level;  // source pattern i is at level pattern_level[i]
  std::vector<bool> negated_level;           // per level: a `not` (no fact)
  // The period the search and chain runs use: the plan value, else the mean.
  [[nodiscard]] double period_value() const { return period_plan ? *period_plan : period.mean(); }
};

// A declared state (`states { ... }`): constants and slots, a slot optionally typed.
enum class SlotType : std::uint8_t { Any, Sym, Int, Num, Str };
struct StateSlot {
  bool is_const = false;
  Value constant = Value::integer(0);
  SlotType type = SlotType::Any;
  std::string name;
};
struct State {
  std::vector<StateSlot> slots;
};

// The search's estimate of the time still needed (seed 000, section 4.3; docs/language.md).
struct Heuristic {
  enum class Kind : std::uint8_t { Zero, Assembly } kind = Kind::Zero;
  AlphaNode held;              // the facts that say an assembly is at a robot...
  std::uint16_t field = 0;     // ...and which field names it
  std::optional<std::uint16_t> unit_field;  // ...and which names its unit (a product's copy)
  // The facts that put a unit in play before any of it is held, with the graph it is a copy of.
  std::optional<AlphaNode> units;
  std::uint16_t units_unit = 0, units_graph = 0;
  std::int64_t robots = 1;     // how many operations can run at once
  double fetch = 0;            // the least time to bring a part to a robot
  std::optional<double> op_time;  // every op's time; else the graph's (the mean)
};

class NativeModule;  // native/native_module.h

struct CompiledRules {
  SymbolTable symbols;
  std::vector<State> states;
  std::vector<AlphaNode> alphas;
  std::vector<BetaNode> nodes;  // nodes[0] is the root
  std::vector<Expr> exprs;
  std::vector<Rule> rules;
  std::optional<NodeId> goal;   // the terminal whose matches mean the goal holds
  FactList init;
  std::int64_t priority_levels = 10;
  std::vector<andor::Graph> graphs;
  Heuristic heuristic;
  // The rule set's matcher compiled to C++ (`fasc compile --native`), when one is attached: the
  // environments of this rule set then match through it instead of the RETE interpreter.
  std::shared_ptr<const NativeModule> native;

  [[nodiscard]] const Expr& expr(ExprId id) const { return exprs[id.index()]; }
  [[nodiscard]] const BetaNode& node(NodeId id) const { return nodes[id.index()]; }
  [[nodiscard]] const AlphaNode& alpha(AlphaId id) const { return alphas[id.index()]; }
  [[nodiscard]] const Rule& rule(RuleId id) const { return rules[id.index()]; }
};

}  // namespace fas
