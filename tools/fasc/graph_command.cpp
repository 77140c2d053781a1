// fasc graph FILE: the solution trees of an AND/OR graph, the best plan by AO*, the assembly
// sequences, restrictions to some ops, and the graph for Graphviz (seed 001).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "option_checks.h"
#include "detail/solution_trees.h"
#include "detail/tree_times.h"
#include "front_end.h"
#include "output_file.h"
#include "rule_set_input.h"

namespace fas::cli {

namespace {

using namespace fas::andor;

struct GraphArgs {
  std::vector<std::string> files;
  std::string graph;
  bool trees = false;
  bool sequences = false;
  bool json = false;
  std::string dot, svg;
  std::string only, sequence;
  std::size_t limit = 10000;
  std::string by = "weight";  // weight (seed 001's cost), time (total) or path (critical path)
};

std::string ops_text(const Graph& g, const std::vector<OpId>& ops, const char* sep = " ") {
  std::string out;
  for (OpId o : ops) out += (out.empty() ? "" : sep) + g.op(o).name;
  return out;
}

nlohmann::json ops_json(const Graph& g, const std::vector<OpId>& ops) {
  nlohmann::json a = nlohmann::json::array();
  for (OpId o : ops) a.push_back(g.op(o).name);
  return a;
}

std::string dot_of(const Graph& g, const std::vector<SolutionTree>& best) {
  std::vector<bool> hot(g.ops.size(), false);
  for (const SolutionTree& t : best)
    for (OpId o : t.ops) hot[o.index()] = true;
  std::string out = fmt::format("digraph \"{}\" {{\n  rankdir=TB;\n  node [fontname=\"Helvetica\" fontsize=10];\n", g.name);
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    std::string parts;
    n.parts.for_each([&](std::size_t p) { parts += (parts.empty() ? "" : " ") + g.nodes[p].name; });
    out += fmt::format("  \"{}\" [shape={} label=\"{}\\n{{{}}}\"];\n", n.name, n.is_part ? "ellipse" : "box", n.name, parts);
  }
  // A hyperarc: a point joined to its parent, with an edge to each child.
  for (const Op& o : g.ops) {
    std::size_t i = static_cast<std::size_t>(&o - g.ops.data());
    std::string style = hot[i] ? " color=red penwidth=2" : "";
    out += fmt::format("  \"op:{}\" [shape=point width=0.08{}];\n", o.name, style);
    out += fmt::format("  \"{}\" -> \"op:{}\" [arrowhead=none label=\"{} {} w{}\"{}];\n", g.node(o.parent).name, o.name,
                       o.name, o.kind, o.weight, style);
    for (andor::NodeId c : o.children) out += fmt::format("  \"op:{}\" -> \"{}\" [{}];\n", o.name, g.node(c).name, style.empty() ? "" : style.substr(1));
  }
  return out + "}\n";
}

std::string find_dot() {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    std::filesystem::path p = std::filesystem::path(dir) / "dot";
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) return p.string();
  }
  return {};
}

int run_graph(const GraphArgs& args, const GlobalOptions& global) {
  SourceManager sources;
  Diagnostics diags;
  FrontEnd fe = run_front_end(args.files, global.load_options(), sources, diags);
  int status = report(diags, sources, global);
  if (status != kExitOk) return status;
  const auto& graphs = fe.checked->graphs;
  const Graph* g = nullptr;
  for (const Graph& x : graphs)
    if (args.graph.empty() ? graphs.size() == 1 : x.name == args.graph) g = &x;
  if (!g) {
    std::string names;
    for (const Graph& x : graphs) names += " " + x.name;
    std::cerr << (graphs.empty() ? std::string("fasc: error: the files hold no AND/OR graph\n")
                                 : fmt::format("fasc: error: {} (the graphs:{})\n",
                                               args.graph.empty() ? "several graphs: name one with --graph NAME"
                                                                  : "no graph named '" + args.graph + "'",
                                               names));
    return kExitInputError;
  }

  OpFilter filter;
  std::vector<std::string> fixed = split_list(args.sequence);
  std::string restriction = !args.sequence.empty() ? args.sequence : args.only;
  if (!restriction.empty()) {
    std::vector<std::string> unknown;
    filter = only_ops(*g, split_list(restriction), unknown);
    if (!unknown.empty()) {
      std::cerr << fmt::format("fasc: error: graph {} has no operation {}\n", g->name, fmt::join(unknown, ", "));
      return kExitInputError;
    }
  }

  BigCount count = count_solution_trees(*g, g->root, filter);
  AoStarResult best = best_solution_trees(*g, g->root, args.limit, filter);
  std::vector<SolutionTree> trees;
  if (args.trees || args.sequences) trees = list_solution_trees(*g, g->root, args.limit, filter);
  // Ranked by time: the best by that measure replaces AO*'s by weight, and the listed trees are
  // sorted by it (ties in file order).
  std::optional<TreeTime> by_time;
  if (args.by == "time") by_time = TreeTime::Total;
  if (args.by == "path") by_time = TreeTime::Path;
  std::optional<Time> best_time;
  if (by_time) {
    TimedTrees timed = best_trees_by_time(*g, g->root, *by_time, args.limit, filter);
    best_time = timed.best;
    best.best = std::move(timed.trees);
    std::stable_sort(trees.begin(), trees.end(), [&](const SolutionTree& a, const SolutionTree& b) {
      return tree_time(*g, a, *by_time) < tree_time(*g, b, *by_time);
    });
  }
  const char* measure = args.by == "path" ? "critical path" : "total time";

  if (!fixed.empty())
    if (std::string why = fixed_sequence_problem(*g, fixed); !why.empty()) {
      std::cerr << fmt::format("fasc: error: --sequence {} is not an assembly sequence of {}: {}\n", args.sequence, g->name, why);
      return kExitInputError;
    }

  std::string count_text = count.str();
  if (args.json) {
    nlohmann::json j;
    j["graph"] = g->name;
    if (count <= std::numeric_limits<std::uint64_t>::max()) j["solution_trees"] = static_cast<std::uint64_t>(count);
    else j["solution_trees"] = count_text;  // beyond 64 bits: the exact count as a string
    j["best_cost"] = best.cost ? nlohmann::json(*best.cost) : nlohmann::json();
    if (by_time) {
      j["by"] = args.by;
      j["best_time"] = best_time ? nlohmann::json(best_time->units()) : nlohmann::json();
    }
    j["best"] = nlohmann::json::array();
    for (const SolutionTree& t : best.best) j["best"].push_back(ops_json(*g, t.ops));
    j["ao_star_expansions"] = best.expansions;
    if (args.trees || args.sequences) {
      j["trees"] = nlohmann::json::array();
      for (const SolutionTree& t : trees) {
        nlohmann::json e{{"ops", ops_json(*g, t.ops)}, {"cost", t.cost}};
        if (by_time) e["time"] = tree_time(*g, t, *by_time).units();
        if (args.sequences) {
          e["sequences"] = nlohmann::json::array();
          for (const auto& s : assembly_sequences(*g, t, args.limit)) e["sequences"].push_back(ops_json(*g, s));
        }
        j["trees"].push_back(std::move(e));
      }
    }
    std::cout << j.dump() << "\n";
  } else {
    std::cout << fmt::format("graph {}: {} parts, {} subassemblies, {} operations{}\n", g->name, g->part_count,
                             g->nodes.size() - g->part_count - 1, g->ops.size(),
                             restriction.empty() ? "" : fmt::format(" (restricted to {})", restriction));
    std::cout << fmt::format("solution trees: {}\n", count_text);
    if (by_time && best_time) {
      std::cout << fmt::format("best {}: {} ({} tree{})\n", measure, best_time->text(), best.best.size(),
                               best.best.size() == 1 ? "" : "s");
      for (const SolutionTree& t : best.best) std::cout << fmt::format("  cost {}: {}\n", t.cost, ops_text(*g, t.ops));
    } else if (best.cost) {
      std::cout << fmt::format("best cost: {} ({} tree{}; AO* expanded {} nodes)\n", *best.cost, best.best.size(),
                               best.best.size() == 1 ? "" : "s", best.expansions);
      for (const SolutionTree& t : best.best) std::cout << "  " << ops_text(*g, t.ops) << "\n";
    } else {
      std::cout << "best cost: none (no solution tree)\n";
    }
    if (args.trees || args.sequences) {
      std::size_t total = 0;
      std::cout << fmt::format("trees{}:\n", trees.size() < count ? fmt::format(" (the first {})", trees.size()) : "");
      for (const SolutionTree& t : trees) {
        if (by_time)
          std::cout << fmt::format("  {} {:>5}, cost {:>3}: {}\n", args.by, tree_time(*g, t, *by_time).text(), t.cost,
                                   ops_text(*g, t.ops));
        else
          std::cout << fmt::format("  cost {:>3}: {}\n", t.cost, ops_text(*g, t.ops));
        if (!args.sequences) continue;
        for (const auto& s : assembly_sequences(*g, t, args.limit)) {
          std::cout << fmt::format("             {}\n", ops_text(*g, s, " -> "));
          ++total;
        }
      }
      if (args.sequences) std::cout << fmt::format("assembly sequences: {}\n", total);
    }
  }

  if (!args.dot.empty() || !args.svg.empty()) {
    std::string dot = dot_of(*g, best.best);
    if (!args.dot.empty()) {
      std::string err = write_file_atomically(args.dot, dot);
      if (!err.empty()) {
        std::cerr << "fasc: error: " << err << "\n";
        return kExitOutput;
      }
    }
    if (!args.svg.empty()) {
      std::string dot_tool = find_dot();
      if (dot_tool.empty()) {
        std::cerr << "fasc: error: --svg needs Graphviz's dot, which is not installed (apt-get install graphviz); --dot FILE writes its input\n";
        return kExitUsage;
      }
      std::string tmp = args.svg + ".dot.tmp";
      std::string err = write_file_atomically(tmp, dot);
      std::string part = args.svg + ".part";
      int rc = err.empty() ? std::system(fmt::format("'{}' -Tsvg -o '{}' '{}'", dot_tool, part, tmp).c_str()) : -1;
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      if (rc != 0) {
        std::filesystem::remove(part, ec);
        std::cerr << "fasc: error: dot could not render " << args.svg << "\n";
        return kExitOutput;
      }
      std::filesystem::rename(part, args.svg, ec);
      if (ec) {
        std::cerr << "fasc: error: cannot write '" << args.svg << "': " << ec.message() << "\n";
        return kExitOutput;
      }
    }
  }
  return kExitOk;
}

}  // namespace

Command add_graph(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<GraphArgs>();
  CLI::App* sub = app.add_subcommand("graph", "solution trees, the best plan and assembly sequences of an AND/OR graph");
  sub->add_option("files", args->files, "an .aog file (or .fas files importing graphs)")->required()->type_name("FILE");
  sub->add_option("--graph", args->graph, "the graph to show, when the files hold several")->type_name("NAME");
  sub->add_flag("--trees", args->trees, "list the solution trees, each with its cost");
  sub->add_flag("--sequences", args->sequences, "list the assembly sequences each tree allows");
  sub->add_flag("--json", args->json, "print JSON");
  sub->add_option("--by", args->by, "rank trees by weight (seed 001's cost), time (their ops' total time) or path (their critical path)")
      ->check(CLI::IsMember({"weight", "time", "path"}))
      ->type_name("weight|time|path");
  auto* only = sub->add_option("--only", args->only, "restrict the graph to these ops (e.g. a precedence diagram's)")
                   ->type_name("OPS");
  sub->add_option("--sequence", args->sequence, "a fixed sequence: ops that make one tree, in this order")
      ->type_name("OPS")
      ->excludes(only);
  sub->add_option("--max-trees", args->limit, "list at most this many trees and sequences (counts stay exact)")
      ->check(integer_in(1, std::uint64_t{1} << 62))
      ->type_name("N");
  sub->add_option("--dot", args->dot, "write the graph for Graphviz, the best trees highlighted")
      ->check(non_empty_path())
      ->type_name("FILE");
  sub->add_option("--svg", args->svg, "render it to an SVG file (needs Graphviz's dot)")
      ->check(non_empty_path())
      ->type_name("FILE");
  return {sub, [args, &global] { return run_graph(*args, global); }};
}

}  // namespace fas::cli
