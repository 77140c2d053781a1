#include "andor/check_graph.h"

#include <algorithm>
#include <cstdint>
#include <map>

#include <fmt/format.h>

#include "detail/value.h"

namespace fas::andor {

namespace {

enum class NameKind { Graph, Part, Node, Op };

std::string_view describe(NameKind k) {
  switch (k) {
    case NameKind::Graph: return "the graph (its root)";
    case NameKind::Part: return "a part";
    case NameKind::Node: return "a subassembly";
    case NameKind::Op: return "an operation";
  }
  return "";
}

struct NameInfo {
  NameKind kind;
  Loc loc;
  std::size_t index;  // node index for parts, nodes and the graph
};

class GraphChecker {
 public:
  GraphChecker(const ast::AogFile& file, Diagnostics& diags) : file_(file), diags_(diags) {}

  std::optional<Graph> run() {
    int errors = diags_.error_count();
    g_.name = file_.graph.text;
    declare_names();
    if (g_.part_count == 0)
      diags_.report(DiagKind::NoParts, file_.graph.loc,
                    fmt::format("graph '{}' has no parts (list them in `parts {{ ... }}`)", g_.name));
    fill_node_parts();
    check_same_sets();
    for (const ast::OpDecl& op : file_.ops) check_op(op);
    if (diags_.error_count() > errors) return std::nullopt;
    warn_structure();
    return std::move(g_);
  }

 private:
  bool define(const ast::Name& n, NameKind kind, std::size_t index) {
    auto [it, fresh] = names_.emplace(n.text, NameInfo{kind, n.loc, index});
    if (!fresh) {
      Diagnostic& d = diags_.report(DiagKind::DuplicateName, n.loc,
                                    fmt::format("'{}' is defined twice", n.text));
      d.notes.push_back({it->second.loc, fmt::format("'{}' is first defined here, as {}", n.text,
                                                     describe(it->second.kind))});
    }
    return fresh;
  }

  // Parts first (nodes [0, parts)), then the declared nodes, then the root.
  void declare_names() {
    names_.emplace(file_.graph.text, NameInfo{NameKind::Graph, file_.graph.loc, 0});
    for (const ast::Name& p : file_.parts) {
      if (!define(p, NameKind::Part, g_.nodes.size())) continue;
      g_.nodes.push_back(Node{p.text, {}, true, {}});
      node_locs_.push_back(p.loc);
    }
    g_.part_count = g_.nodes.size();
    for (const ast::NodeDecl& n : file_.nodes) {
      node_decl_.push_back(g_.nodes.size());
      if (!define(n.name, NameKind::Node, g_.nodes.size())) {
        node_decl_.back() = SIZE_MAX;
        continue;
      }
      g_.nodes.push_back(Node{n.name.text, {}, false, {}});
      node_locs_.push_back(n.name.loc);
    }
    g_.root = NodeId::from_index(g_.nodes.size());
    names_[file_.graph.text].index = g_.nodes.size();
    g_.nodes.push_back(Node{g_.name, PartSet(g_.part_count), false, {}});
    node_locs_.push_back(file_.graph.loc);
    for (std::size_t i = 0; i < g_.part_count; ++i) {
      g_.nodes[i].parts = PartSet(g_.part_count);
      g_.nodes[i].parts.insert(i);
      g_.nodes[g_.root.index()].parts.insert(i);
    }
  }

  void fill_node_parts() {
    for (std::size_t k = 0; k < file_.nodes.size(); ++k) {
      const ast::NodeDecl& decl = file_.nodes[k];
      PartSet set(g_.part_count);
      bool ok = true;
      for (const ast::Name& p : decl.parts) {
        auto it = names_.find(p.text);
        if (it == names_.end()) {
          diags_.report(DiagKind::UnknownName, p.loc, fmt::format("unknown part '{}'", p.text));
          ok = false;
        } else if (it->second.kind != NameKind::Part) {
          Diagnostic& d = diags_.report(DiagKind::NotAPart, p.loc,
              fmt::format("'{}' is {}; a node lists component parts only", p.text, describe(it->second.kind)));
          d.notes.push_back({it->second.loc, fmt::format("'{}' is defined here", p.text)});
          ok = false;
        } else if (set.contains(it->second.index)) {
          diags_.report(DiagKind::DuplicatePart, p.loc,
                        fmt::format("part '{}' is listed twice in node '{}'", p.text, decl.name.text));
          ok = false;
        } else {
          set.insert(it->second.index);
        }
      }
      if (ok && set.count() < 2)
        diags_.report(DiagKind::NodeTooSmall, decl.name.loc,
                      fmt::format("node '{}' has {} part{}; a subassembly has 2 or more (a single part "
                                  "is its own node)", decl.name.text, set.count(), set.count() == 1 ? "" : "s"));
      if (node_decl_[k] != SIZE_MAX) g_.nodes[node_decl_[k]].parts = std::move(set);
    }
  }

  void check_same_sets() {
    std::map<std::size_t, std::vector<std::size_t>> by_hash;
    for (std::size_t i = g_.part_count; i < g_.nodes.size(); ++i) {
      const Node& n = g_.nodes[i];
      if (n.parts.count() < 2) continue;
      auto& bucket = by_hash[n.parts.hash()];
      for (std::size_t j : bucket) {
        if (!(g_.nodes[j].parts == n.parts)) continue;
        // The root is created last; report on the declared node.
        bool root = i == g_.root.index();
        std::size_t later_i = root ? j : i, earlier_i = root ? i : j;
        const Node& later = g_.nodes[later_i];
        const Node& earlier = g_.nodes[earlier_i];
        Diagnostic& d = diags_.report(DiagKind::SamePartSet, node_locs_[later_i],
            fmt::format("node '{}' has the same parts as '{}'", later.name, earlier.name));
        d.notes.push_back({node_locs_[earlier_i], root ? fmt::format("'{}' is the whole product", earlier.name)
                                             : fmt::format("'{}' is defined here", earlier.name)});
      }
      bucket.push_back(i);
    }
  }

  std::string parts_text(const PartSet& s) const {
    std::string out;
    s.for_each([&](std::size_t p) { out += (out.empty() ? "" : " ") + g_.nodes[p].name; });
    return out;
  }

  // The node a name in an op refers to, or nothing (with a diagnostic).
  std::optional<NodeId> node_ref(const ast::Name& n, bool parent) {
    auto it = names_.find(n.text);
    if (it == names_.end()) {
      diags_.report(DiagKind::UnknownName, n.loc, fmt::format("unknown assembly '{}'", n.text));
      return std::nullopt;
    }
    if (it->second.kind == NameKind::Op) {
      Diagnostic& d = diags_.report(DiagKind::UnknownName, n.loc,
          fmt::format("'{}' is an operation, not an assembly", n.text));
      d.notes.push_back({it->second.loc, fmt::format("'{}' is defined here", n.text)});
      return std::nullopt;
    }
    if (parent && it->second.kind == NameKind::Part) {
      diags_.report(DiagKind::OpMakesPart, n.loc,
                    fmt::format("'{}' is a component part: no operation makes it", n.text));
      return std::nullopt;
    }
    return NodeId::from_index(it->second.index);
  }

  void check_time(const ast::TimeSpec& t, Op& op) {
    if (t.function.empty()) {
      double v = t.args[0].value();
      if (v < 0) {
        diags_.report(DiagKind::NegativeDelay, t.loc, fmt::format("operation time {} is negative: a duration cannot be", t.args[0].is_int ? std::to_string(t.args[0].i) : format_decimal(v)));
        return;
      }
      op.time = Distribution::constant(v);
      return;
    }
    auto sig = find_distribution(t.function);
    if (!sig) {
      diags_.report(DiagKind::UnknownFunction, t.loc,
                    fmt::format("unknown distribution '{}' (uniform, gauss, triangular or exponential)", t.function));
      return;
    }
    if (static_cast<int>(t.args.size()) != sig->arity) {
      diags_.report(DiagKind::WrongArgumentCount, t.loc,
                    fmt::format("{} takes {} parameter{}, not {}", t.function, sig->arity,
                                sig->arity == 1 ? "" : "s", t.args.size()));
      return;
    }
    Distribution d{sig->kind, t.args[0].value(), t.args.size() > 1 ? t.args[1].value() : 0,
                   t.args.size() > 2 ? t.args[2].value() : 0};
    if (auto why = d.invalid_reason()) {
      diags_.report(DiagKind::InvalidDistribution, t.loc, *why);
      return;
    }
    op.time = d;
  }

  void check_op(const ast::OpDecl& decl) {
    bool named = define(decl.name, NameKind::Op, g_.ops.size());
    Op op;
    op.name = decl.name.text;
    op.kind = decl.kind.text;
    if (decl.weight) {
      if (!decl.weight->is_int || decl.weight->i < 0)
        diags_.report(DiagKind::InvalidWeight, decl.weight->loc,
                      "a weight is a non-negative integer (the cost of choosing this operation)");
      else
        op.weight = decl.weight->i;
    }
    if (decl.time) check_time(*decl.time, op);

    auto parent = node_ref(decl.parent, true);
    std::vector<NodeId> children;
    bool children_ok = true;
    for (const ast::Name& c : decl.children) {
      auto id = node_ref(c, false);
      if (id) children.push_back(*id);
      else children_ok = false;
    }
    if (decl.children.size() < 2) {
      diags_.report(DiagKind::OpTooFewChildren, decl.name.loc,
                    fmt::format("operation '{}' joins {} assembl{}; an operation joins 2 or more",
                                op.name, decl.children.size(), decl.children.size() == 1 ? "y" : "ies"));
      children_ok = false;
    }
    if (children_ok) {
      PartSet all(g_.part_count);
      for (std::size_t i = 0; i < children.size(); ++i) {
        const Node& c = g_.node(children[i]);
        if (all.intersects(c.parts)) {
          diags_.report(DiagKind::OpChildrenOverlap, decl.children[i].loc,
                        fmt::format("'{}' shares {} with the other children of '{}'", c.name,
                                    parts_text(all & c.parts), op.name));
          children_ok = false;
        }
        all |= c.parts;
      }
      if (children_ok && parent && !(all == g_.node(*parent).parts)) {
        const PartSet& want = g_.node(*parent).parts;
        std::string missing = parts_text(want.minus(all)), extra = parts_text(all.minus(want));
        std::string detail;
        if (!missing.empty()) detail += "lack " + missing;
        if (!extra.empty()) detail += (detail.empty() ? "" : " and ") + std::string("have ") + extra + " too";
        diags_.report(DiagKind::OpPartsMismatch, decl.parent.loc,
                      fmt::format("the children of '{}' do not make '{}': together the children {}",
                                  op.name, g_.node(*parent).name, detail));
        children_ok = false;
      }
    }
    if (!named || !parent || !children_ok) return;
    op.parent = *parent;
    op.children = std::move(children);
    g_.nodes[parent->index()].made_by.push_back(OpId::from_index(g_.ops.size()));
    g_.ops.push_back(std::move(op));
  }

  void warn_structure() {
    std::vector<bool> reached(g_.nodes.size(), false);
    std::vector<NodeId> stack{g_.root};
    reached[g_.root.index()] = true;
    while (!stack.empty()) {
      NodeId n = stack.back();
      stack.pop_back();
      for (OpId o : g_.node(n).made_by)
        for (NodeId c : g_.op(o).children)
          if (!reached[c.index()]) {
            reached[c.index()] = true;
            stack.push_back(c);
          }
    }
    // Solvable: a part, or made by an op whose children are all solvable. Children have fewer
    // parts than their parent, so visiting nodes by part count settles each once.
    std::vector<std::size_t> order(g_.nodes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return g_.nodes[a].parts.count() < g_.nodes[b].parts.count();
    });
    std::vector<bool> solvable(g_.nodes.size(), false);
    for (std::size_t i : order) {
      const Node& n = g_.nodes[i];
      if (n.is_part) { solvable[i] = true; continue; }
      for (OpId o : n.made_by) {
        bool all = true;
        for (NodeId c : g_.op(o).children) all = all && solvable[c.index()];
        if (all) { solvable[i] = true; break; }
      }
    }
    for (std::size_t i = g_.part_count; i < g_.nodes.size(); ++i) {
      const Node& n = g_.nodes[i];
      if (i == g_.root.index()) continue;
      if (n.made_by.empty())
        diags_.report(DiagKind::NodeUnmade, node_locs_[i], fmt::format("no operation makes node '{}'", n.name));
      if (!reached[i])
        diags_.report(DiagKind::NodeUnreachable, node_locs_[i],
                      fmt::format("node '{}' is not reached from the root '{}' by any operation", n.name, g_.name));
    }
    if (!solvable[g_.root.index()])
      diags_.report(DiagKind::RootUnsolvable, file_.graph.loc,
                    fmt::format("'{}' has no solution tree: no way to assemble it from its parts with "
                                "the operations given", g_.name));
  }

  const ast::AogFile& file_;
  Diagnostics& diags_;
  Graph g_;
  std::map<std::string, NameInfo> names_;
  std::vector<std::size_t> node_decl_;  // node index of each declared node, SIZE_MAX if a duplicate
  std::vector<Loc> node_locs_;          // where each node of g_ is defined
};

}  // namespace

std::optional<Graph> check_graph(const ast::AogFile& file, Diagnostics& diags) {
  return GraphChecker(file, diags).run();
}

}  // namespace fas::andor
