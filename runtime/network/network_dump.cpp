#include "detail/network_dump.h"

#include <algorithm>
#include <array>

#include <fmt/format.h>

namespace fas {

namespace {

constexpr std::array kOpText = {
#define FASC_EXPR_OP(e, text) std::string_view(text),
#include "detail/expr_ops.def"
#undef FASC_EXPR_OP
};
constexpr std::array kNodeText = {
#define FASC_NODE_KIND(e, text) std::string_view(text),
#include "detail/node_kinds.def"
#undef FASC_NODE_KIND
};

std::string slot_text(Slot s) { return fmt::format("L{}[{}]", s.level, s.field); }

std::string node_line(const CompiledRules& rs, std::size_t i) {
  const BetaNode& n = rs.nodes[i];
  std::string out = fmt::format("n{} {}", i, kNodeText[static_cast<std::size_t>(n.kind)]);
  if (n.kind == NodeKind::Root) return out;
  out += fmt::format(" parent n{}", n.parent.value);
  if (n.kind == NodeKind::Terminal) {
    return out + (n.rule.valid() ? " rule " + rs.rule(n.rule).name : std::string(" goal"));
  }
  out += fmt::format(" level {} alpha a{}", n.level, n.alpha.value);
  for (const JoinTest& t : n.tests) out += fmt::format(" {}==[{}]", slot_text(t.left), t.right_field);
  for (ExprId f : n.filters) out += " filter " + expr_text(rs.exprs, rs.symbols, f);
  return out;
}

}  // namespace

std::string expr_text(std::span<const Expr> exprs, const SymbolTable& symbols, ExprId id) {
  const Expr& e = exprs[id.index()];
  switch (e.op) {
    case ExprOp::Const: return e.value.to_string(symbols);
    case ExprOp::Slot: return slot_text(e.slot);
    case ExprOp::Neg: return "-" + expr_text(exprs, symbols, e.lhs);
    default:
      if (is_function(e.op))
        return fmt::format("{}({}{})", kOpText[static_cast<std::size_t>(e.op)], expr_text(exprs, symbols, e.lhs),
                           operand_count(e.op) == 2 ? ", " + expr_text(exprs, symbols, e.rhs) : std::string());
      return fmt::format("({} {} {})", expr_text(exprs, symbols, e.lhs),
                         kOpText[static_cast<std::size_t>(e.op)], expr_text(exprs, symbols, e.rhs));
  }
}

std::string alpha_text(const AlphaNode& a, const SymbolTable& symbols) {
  std::string out = fmt::format("arity {}", a.arity);
  for (const ConstTest& t : a.consts) out += fmt::format(" [{}]={}", t.field, t.value.to_string(symbols));
  for (const SameTest& t : a.sames) out += fmt::format(" [{}]==[{}]", t.a, t.b);
  return out;
}

std::string dump_network(const CompiledRules& rs) {
  std::string out = fmt::format("network: {} alpha memories, {} nodes, {} rules\n", rs.alphas.size(),
                                rs.nodes.size(), rs.rules.size());
  for (std::size_t i = 0; i < rs.alphas.size(); ++i) {
    out += fmt::format("a{} {} ->", i, alpha_text(rs.alphas[i], rs.symbols));
    for (NodeId s : rs.alphas[i].successors) out += fmt::format(" n{}", s.value);
    out += "\n";
  }
  for (std::size_t i = 0; i < rs.nodes.size(); ++i) out += node_line(rs, i) + "\n";
  // The join order each rule's patterns got (ir/join_order.h): the written patterns, numbered
  // from 1, level by level (the `not`s last); "as written" when the positive ones are in order.
  for (const Rule& r : rs.rules) {
    std::vector<std::size_t> by_level(r.pattern_level.size());
    for (std::size_t i = 0; i < r.pattern_level.size(); ++i)
      if (r.pattern_level[i] < by_level.size()) by_level[r.pattern_level[i]] = i + 1;
    bool written = std::is_sorted(by_level.begin(), by_level.begin() + r.levels - std::count(r.negated_level.begin(), r.negated_level.end(), true));
    out += fmt::format("rule {} joins patterns {}{}\n", r.name, fmt::join(by_level, " "), written ? " (as written)" : "");
  }
  return out;
}

std::string network_dot(const CompiledRules& rs) {
  std::string out = "digraph rete {\n  rankdir=TB;\n  node [fontname=\"monospace\" fontsize=10];\n";
  auto quote = [](std::string s) {
    std::string q;
    for (char c : s) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q;
  };
  for (std::size_t i = 0; i < rs.alphas.size(); ++i)
    out += fmt::format("  a{} [shape=box style=rounded label=\"a{}\\n{}\"];\n", i, i,
                       quote(alpha_text(rs.alphas[i], rs.symbols)));
  for (std::size_t i = 0; i < rs.nodes.size(); ++i) {
    const BetaNode& n = rs.nodes[i];
    std::string shape = n.kind == NodeKind::Terminal ? "doubleoctagon" : n.kind == NodeKind::Negative ? "invtrapezium" : "ellipse";
    out += fmt::format("  n{} [shape={} label=\"{}\"];\n", i, shape, quote(node_line(rs, i)));
    if (n.parent.valid()) out += fmt::format("  n{} -> n{};\n", n.parent.value, i);
    if (n.alpha.valid()) out += fmt::format("  a{} -> n{} [style=dashed];\n", n.alpha.value, i);
  }
  return out + "}\n";
}

}  // namespace fas
