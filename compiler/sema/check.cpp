#include <map>

#include <fmt/format.h>

#include "andor/check_graph.h"
#include "ast/ast_dump.h"
#include "sema/checker.h"

namespace fas::sema {

std::optional<VarId> Scope::find(const std::string& name) const {
  if (local)
    if (auto it = local->find(name); it != local->end()) return it->second;
  if (auto it = names.find(name); it != names.end()) return it->second;
  return std::nullopt;
}

Value literal_value(const ast::Literal& lit, SymbolTable& symbols) {
  switch (lit.kind) {
    case ast::LitKind::Symbol: return Value::symbol(symbols.intern(lit.text));
    case ast::LitKind::String: return Value::string(symbols.intern(lit.text));
    case ast::LitKind::Int: return Value::integer(lit.i);
    case ast::LitKind::Decimal: return Value::decimal(lit.d);
  }
  return Value::integer(0);
}

Value Checker::intern(const ast::Literal& lit) { return literal_value(lit, out_.symbols); }

namespace {
std::optional<Type> parse_type(const std::string& t) {
  if (t.empty()) return Type::Any;
  if (t == "sym") return Type::Sym;
  if (t == "int") return Type::Int;
  if (t == "num") return Type::Num;
  if (t == "str") return Type::Str;
  return std::nullopt;
}

bool same_shape(const Shape& a, const Shape& b) {
  if (a.slots.size() != b.slots.size()) return false;
  for (std::size_t i = 0; i < a.slots.size(); ++i) {
    const Slot &x = a.slots[i], &y = b.slots[i];
    if (x.is_const != y.is_const) return false;
    if (x.is_const ? !(x.constant == y.constant) : x.type != y.type) return false;
  }
  return true;
}
}  // namespace

void Checker::declare_shapes(const ast::FasFile& f) {
  bool stdlib = sources_.get(f.file).from_stdlib;
  for (const ast::Shape& s : f.shapes) {
    Shape shape;
    shape.loc = s.loc;
    shape.from_stdlib = stdlib;
    bool ok = true;
    if (s.fields.empty()) {
      diags_.report(DiagKind::EmptyTuple, s.loc, "a state has at least one field");
      ok = false;
    }
    for (const ast::ShapeField& fl : s.fields) {
      Slot slot;
      if (fl.is_slot) {
        slot.name = fl.var;
        auto t = parse_type(fl.type);
        if (!t) {
          diags_.report(DiagKind::UnknownType, fl.type_loc,
                        fmt::format("unknown type '{}' (sym, int, num or str)", fl.type));
          ok = false;
        } else {
          slot.type = *t;
        }
      } else {
        slot.is_const = true;
        slot.constant = intern(fl.constant);
      }
      shape.slots.push_back(std::move(slot));
    }
    if (!ok) continue;
    for (const Shape& other : out_.shapes) {
      if (!same_shape(shape, other)) continue;
      Diagnostic& d = diags_.report(DiagKind::DuplicateState, s.loc, "this state is declared twice");
      d.notes.push_back({other.loc, "it is first declared here"});
      ok = false;
      break;
    }
    if (ok) out_.shapes.push_back(std::move(shape));
  }
}

void Checker::check_init(const ast::FasFile& f) {
  file_ = &f;
  out_.init.reserve(out_.init.size() + f.init.size());
  for (const ast::Tuple& t : f.init) {
    if (t.fields.empty()) {
      diags_.report(DiagKind::EmptyTuple, t.loc, "a fact has at least one field");
      continue;
    }
    Fact fact;
    fact.loc = t.loc;
    // A data file admits millions of facts: each one's fields are sized once, and the field
    // infos' buffer is the checker's, reused (growing both was eight allocations a fact).
    fact.fields.reserve(t.fields.size());
    std::vector<FieldInfo>& infos = init_infos_;
    infos.clear();
    bool ground = true;
    for (ast::ExprId id : t.fields) {
      auto v = constant(id, Use::Init);
      if (!v) {
        ground = false;
        continue;
      }
      fact.fields.push_back(*v);
      infos.push_back(FieldInfo{true, *v, type_of(*v), f.expr(id).loc});
    }
    if (!ground) continue;
    auto shape = index_->first(infos);
    if (!shape) {
      index_->admit(infos, t.loc, [&] { return tuple_text(t); }, diags_);  // the diagnostic
      continue;
    }
    fact.shape = *shape;
    out_.init.push_back(std::move(fact));
  }
}

namespace {
// A declaration a rule set makes once (`priorities`, `heuristic`, `goal`): `check` gets the
// first, each later one is a duplicate-declaration pointing back at it.
template <class Decl, class Member, class Check>
void once_per_rule_set(const ast::Program& program, Member member, Diagnostics& diags,
                       std::string_view what, std::string_view first_note, Check&& check) {
  const Decl* first = nullptr;
  for_each_fas(program, [&](const ast::FasFile& f) {
    for (const Decl& d : f.*member) {
      if (first) {
        Diagnostic& diag = diags.report(DiagKind::DuplicateDeclaration, d.loc, std::string(what));
        diag.notes.push_back({first->loc, std::string(first_note)});
        continue;
      }
      first = &d;
      check(f, d);
    }
  });
}
}  // namespace

void Checker::check_priorities(const ast::Program& program) {
  once_per_rule_set<ast::Priorities>(
      program, &ast::FasFile::priorities, diags_, "the number of priority levels is declared twice",
      "it is first declared here", [&](const ast::FasFile&, const ast::Priorities& p) {
        if (p.levels < 1)
          diags_.report(DiagKind::PriorityOutOfRange, p.loc,
                        fmt::format("a rule set has 1 or more priority levels, not {}", p.levels));
        else
          out_.priority_levels = p.levels;
      });
}

void Checker::check_heuristic(const ast::Program& program) {
  once_per_rule_set<ast::HeuristicDecl>(
      program, &ast::FasFile::heuristics, diags_, "a rule set has one heuristic", "the heuristic is first chosen here",
      [&](const ast::FasFile& f, const ast::HeuristicDecl& h) {
        file_ = &f;
        if (h.name == "zero") return;
        if (h.name != "assembly") {
          diags_.report(DiagKind::InvalidHeuristic, h.loc,
                        fmt::format("unknown heuristic '{}' (zero, or assembly: from the AND/OR graphs)", h.name));
          return;
        }
        HeuristicChoice c;
        c.assembly = true;
        if (out_.graphs.empty()) {
          // A graph that was imported but has errors of its own is reported there, not again.
          if (!graph_imported_)
            diags_.report(DiagKind::InvalidHeuristic, h.loc, "the assembly heuristic estimates from a graph; import one");
          return;
        }
        if (!h.held) {
          diags_.report(DiagKind::InvalidHeuristic, h.loc,
                        "the assembly heuristic needs `held (pattern)`: the facts saying an assembly is at a robot");
          return;
        }
        Body body;
        Scope scope;
        scope.body = &body;
        auto p = check_pattern(*h.held, scope, false);
        if (!p) return;
        // One variable names the assembly; with two, the first names its unit (a copy of a
        // product, so that a stream may hold several of one graph).
        std::vector<std::uint16_t> firsts;  // each distinct variable's first field
        for (std::size_t i = 0; i < p->terms.size(); ++i) {
          if (p->terms[i].kind != Term::Kind::Var) continue;
          bool seen = false;
          for (std::uint16_t at : firsts) seen = seen || p->terms[at].var == p->terms[i].var;
          if (!seen) firsts.push_back(static_cast<std::uint16_t>(i));
        }
        if (firsts.empty() || firsts.size() > 2) {
          diags_.report(DiagKind::InvalidHeuristic, h.held->loc,
                        "the held pattern names the assembly with one variable, and may name its unit with "
                        "one before it (use ?_ for the other fields)");
          return;
        }
        c.field = firsts.back();
        if (firsts.size() == 2) c.unit_field = firsts.front();
        if (h.units) {
          if (!c.unit_field) {
            diags_.report(DiagKind::InvalidHeuristic, h.units->loc,
                          "`units` needs a held pattern that names the unit: held (Has ?_ ?unit ?assembly)");
            return;
          }
          auto u = check_pattern(*h.units, scope, false);
          if (!u) return;
          std::vector<std::uint16_t> vars;
          for (std::size_t i = 0; i < u->terms.size(); ++i)
            if (u->terms[i].kind == Term::Kind::Var) vars.push_back(static_cast<std::uint16_t>(i));
          if (vars.size() != 2 || u->terms[vars[0]].var == u->terms[vars[1]].var) {
            diags_.report(DiagKind::InvalidHeuristic, h.units->loc,
                          "the units pattern names a unit, then its graph, with two variables (use ?_ for the other fields)");
            return;
          }
          c.units_unit = vars[0];
          c.units_graph = vars[1];
          c.units = std::move(*u);
        }
        c.held = std::move(*p);
        held_text_ = tuple_text(*h.held);
        if (h.robots) {
          if (*h.robots < 1) {
            diags_.report(DiagKind::InvalidHeuristic, h.robots_loc, "robots: at least one works");
            return;
          }
          c.robots = *h.robots;
        }
        for (auto [v, l, name] : {std::tuple{h.fetch, h.fetch_loc, "fetch"}, std::tuple{h.op_time, h.op_time_loc, "op_time"}})
          if (v && *v < 0) diags_.report(DiagKind::InvalidHeuristic, l, fmt::format("{} is a time, not negative", name));
        c.fetch = h.fetch.value_or(0);
        c.op_time = h.op_time;
        out_.heuristic = std::move(c);
      });
}

void Checker::check_graphs(const ast::Program& program) {
  std::map<std::string, Loc> names;
  for (const ast::Module& m : program.modules) {
    const auto* g = std::get_if<ast::AogFile>(&m.content);
    if (!g || g->graph.text.empty()) continue;
    graph_imported_ = true;
    auto [it, fresh] = names.emplace(g->graph.text, g->graph.loc);
    if (!fresh) {
      Diagnostic& d = diags_.report(DiagKind::DuplicateName, g->graph.loc,
                                    fmt::format("two graphs are named '{}'", g->graph.text));
      d.notes.push_back({it->second, "the other is defined here"});
    }
    if (auto graph = andor::check_graph(*g, diags_)) out_.graphs.push_back(std::move(*graph));
  }
}

// A goal over imported graphs with no heuristic chosen: the search's estimate is zero, and IDA*
// then expands every schedule shorter than the optimum. `heuristic zero` says it is meant.
void Checker::warn_no_heuristic(const ast::Program& program) {
  if (!out_.goal || out_.graphs.empty()) return;
  bool chosen = false;
  for_each_fas(program, [&](const ast::FasFile& f) { chosen = chosen || !f.heuristics.empty(); });
  if (chosen) return;
  // The line to add, with the held pattern the rules suggest when they add graph assemblies.
  std::string held = suggested_held().value_or("(PATTERN ?assembly)");
  diags_.report(DiagKind::NoHeuristic, out_.goal->loc,
                fmt::format("no heuristic is chosen, so the search's estimate is zero and IDA* expands every schedule shorter "
                            "than the best; `heuristic assembly {{ held {} }}` estimates from the graphs "
                            "(docs/language.md), `heuristic zero` keeps h = 0 and silences this",
                            held));
}

void Checker::warn_unused(ShapeIndex& index) {
  for (std::size_t i = 0; i < out_.shapes.size(); ++i) {
    const Shape& s = out_.shapes[i];
    if (s.from_stdlib || index.used(ShapeId::from_index(i))) continue;
    diags_.report(DiagKind::UnusedState, s.loc,
                  fmt::format("the state {} is declared but no fact, rule or goal uses it",
                              index.text(ShapeId::from_index(i))));
  }
}

std::optional<Program> Checker::run(const ast::Program& program) {
  int errors = diags_.error_count();
  for_each_fas(program, [&](const ast::FasFile& f) { declare_shapes(f); });
  // The graphs first: their static facts and states are there for the rules to match.
  check_graphs(program);
  add_graph_facts();
  index_.emplace(out_.shapes, out_.symbols);
  check_priorities(program);
  check_heuristic(program);

  std::map<std::string, Loc> rule_names;
  for_each_fas(program, [&](const ast::FasFile& f) {
    check_init(f);
    for (const ast::Rule& r : f.rules) {
      auto [it, fresh] = rule_names.emplace(r.name, r.loc);
      if (!fresh) {
        Diagnostic& d = diags_.report(DiagKind::DuplicateName, r.loc,
                                      fmt::format("two rules are named '{}'", r.name));
        d.notes.push_back({it->second, "the other is defined here"});
      }
      check_rule(f, r);
    }
  });
  once_per_rule_set<ast::Goal>(program, &ast::FasFile::goals, diags_,
                               "a rule set has one goal (write its conditions in one block)",
                               "the goal is first given here",
                               [&](const ast::FasFile& f, const ast::Goal& g) { check_goal(f, g); });
  // With errors, a state may look unused only because the code using it did not check.
  if (diags_.error_count() == errors) warn_unused(*index_);
  if (diags_.error_count() == errors) warn_no_heuristic(program);
  if (diags_.error_count() == errors) warn_held_unmatched();
  if (diags_.error_count() > errors) return std::nullopt;
  return std::move(out_);
}

std::optional<std::vector<Fact>> Checker::run_facts(const ast::Program& program, std::vector<Shape> shapes,
                                                    SymbolTable& symbols) {
  int errors = diags_.error_count();
  out_.shapes = std::move(shapes);
  out_.symbols = std::move(symbols);
  index_.emplace(out_.shapes, out_.symbols);
  for_each_fas(program, [&](const ast::FasFile& f) { check_init(f); });
  symbols = std::move(out_.symbols);
  if (diags_.error_count() > errors) return std::nullopt;
  return std::move(out_.init);
}

std::optional<std::vector<Fact>> check_facts(const ast::Program& program, std::vector<Shape> shapes,
                                             SymbolTable& symbols, const SourceManager& sources, Diagnostics& diags) {
  const std::vector<std::string> no_ops;
  return Checker(sources, diags, no_ops).run_facts(program, std::move(shapes), symbols);
}

std::optional<Program> check(const ast::Program& program, const SourceManager& sources,
                             Diagnostics& diags, const std::vector<std::string>& only_ops) {
  return Checker(sources, diags, only_ops).run(program);
}

}  // namespace fas::sema
