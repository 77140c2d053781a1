// An imported AND/OR graph reaches the rules as static facts of states declared here (unless
// the rule file declares them itself), so one rule set serves any product (docs/language.md,
// "Graphs in rules"). They are initial facts nothing deletes: the network matches them once.
#include <fmt/format.h>

#include "sema/checker.h"

namespace fas::sema {

namespace {
struct GraphState {
  const char* head;
  std::vector<std::pair<const char*, Type>> slots;
};
// (Part G p) (Assembly G n k) (Root G n) (Contains G n p) (Op G o kind parent weight time)
// (Child G o c) (Joins G o parent a b), the last for two-child ops, in both orders.
const GraphState kStates[] = {
    {"Part", {{"graph", Type::Sym}, {"part", Type::Sym}}},
    {"Assembly", {{"graph", Type::Sym}, {"node", Type::Sym}, {"parts", Type::Int}}},
    {"Root", {{"graph", Type::Sym}, {"node", Type::Sym}}},
    {"Contains", {{"graph", Type::Sym}, {"node", Type::Sym}, {"part", Type::Sym}}},
    {"Op", {{"graph", Type::Sym}, {"op", Type::Sym}, {"kind", Type::Sym}, {"parent", Type::Sym}, {"weight", Type::Int}, {"time", Type::Num}}},
    {"Child", {{"graph", Type::Sym}, {"op", Type::Sym}, {"child", Type::Sym}}},
    {"Joins", {{"graph", Type::Sym}, {"op", Type::Sym}, {"parent", Type::Sym}, {"a", Type::Sym}, {"b", Type::Sym}}},
};
}  // namespace

void Checker::add_graph_facts() {
  // The graph states are declared when a graph is imported, even one with errors of its own, so
  // that the rules over them check (and do not add "no declared state admits (Joins ...)").
  if (!graph_imported_) return;
  std::vector<ShapeId> shape(std::size(kStates));
  for (std::size_t k = 0; k < std::size(kStates); ++k) {
    Shape s;
    s.from_stdlib = true;  // never reported unused
    s.slots.push_back(Slot{true, Value::symbol(out_.symbols.intern(kStates[k].head)), Type::Any, ""});
    for (auto [name, type] : kStates[k].slots) s.slots.push_back(Slot{false, Value::integer(0), type, name});
    // A rule file that declares the same state itself keeps its own declaration.
    for (std::size_t i = 0; i < out_.shapes.size() && !shape[k].valid(); ++i) {
      const Shape& o = out_.shapes[i];
      bool same = o.slots.size() == s.slots.size();
      for (std::size_t f = 0; same && f < s.slots.size(); ++f)
        same = o.slots[f].is_const == s.slots[f].is_const &&
               (o.slots[f].is_const ? o.slots[f].constant == s.slots[f].constant : o.slots[f].type == s.slots[f].type);
      if (same) shape[k] = ShapeId::from_index(i);
    }
    if (!shape[k].valid()) {
      shape[k] = ShapeId::from_index(out_.shapes.size());
      out_.shapes.push_back(std::move(s));
    }
  }
  auto sym = [&](const std::string& t) { return Value::symbol(out_.symbols.intern(t)); };
  auto fact = [&](std::size_t k, std::vector<Value> fields) {
    fields.insert(fields.begin(), sym(kStates[k].head));
    out_.init.push_back(Fact{Loc{}, shape[k], std::move(fields)});
  };
  std::vector<bool> named(only_ops_.size(), false);
  for (const andor::Graph& g : out_.graphs) {
    Value gv = sym(g.name);
    for (std::size_t i = 0; i < g.nodes.size(); ++i) {
      const andor::Node& n = g.nodes[i];
      if (n.is_part) {
        fact(0, {gv, sym(n.name)});
        continue;
      }
      fact(1, {gv, sym(n.name), Value::integer(static_cast<std::int64_t>(n.parts.count()))});
      n.parts.for_each([&](std::size_t p) { fact(3, {gv, sym(n.name), sym(g.nodes[p].name)}); });
    }
    fact(2, {gv, sym(g.node(g.root).name)});
    for (const andor::Op& o : g.ops) {
      bool allowed = only_ops_.empty();
      for (std::size_t k = 0; k < only_ops_.size(); ++k)
        if (only_ops_[k] == o.name) allowed = named[k] = true;
      if (!allowed) continue;
      Value ov = sym(o.name), parent = sym(g.node(o.parent).name);
      fact(4, {gv, ov, sym(o.kind), parent, Value::integer(o.weight), Value::decimal(o.time.mean())});
      for (andor::NodeId c : o.children) fact(5, {gv, ov, sym(g.node(c).name)});
      if (o.children.size() == 2) {
        Value a = sym(g.node(o.children[0]).name), b = sym(g.node(o.children[1]).name);
        fact(6, {gv, ov, parent, a, b});
        fact(6, {gv, ov, parent, b, a});
      }
    }
  }
  for (std::size_t k = 0; k < only_ops_.size(); ++k)
    if (!named[k])
      diags_.report_file(DiagKind::UnknownName, "--only",
                         fmt::format("no imported graph has an operation '{}'", only_ops_[k]));
}

}  // namespace fas::sema
