#include "ast/ast_dump.h"

#include <fmt/format.h>

#include "detail/value.h"

namespace fas::ast {

namespace {

std::string at(const Loc& l) { return fmt::format("@{}:{}", l.line, l.col); }

std::string literal_text(const Literal& lit) {
  switch (lit.kind) {
    case LitKind::Symbol: return lit.text;
    case LitKind::Int: return std::to_string(lit.i);
    case LitKind::Decimal: return format_decimal(lit.d);
    case LitKind::String: {
      std::string out = "\"";
      for (char c : lit.text) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') { out += "\\n"; continue; }
        if (c == '\t') { out += "\\t"; continue; }
        out += c;
      }
      return out + '"';
    }
  }
  return {};
}

std::string_view bin_text(BinOp op) {
  switch (op) {
    case BinOp::Add: return "+";
    case BinOp::Sub: return "-";
    case BinOp::Mul: return "*";
    case BinOp::Div: return "/";
    case BinOp::Mod: return "%";
  }
  return "?";
}

std::string_view cmp_text(CmpOp op) {
  switch (op) {
    case CmpOp::Eq: return "==";
    case CmpOp::Ne: return "!=";
    case CmpOp::Lt: return "<";
    case CmpOp::Le: return "<=";
    case CmpOp::Gt: return ">";
    case CmpOp::Ge: return ">=";
  }
  return "?";
}

std::string tuple_text(const FasFile& f, const Tuple& t) {
  std::string out = "(";
  for (std::size_t i = 0; i < t.fields.size(); ++i) {
    if (i) out += ' ';
    out += expr_text(f, t.fields[i]);
  }
  return out + ")";
}

std::string condition_text(const FasFile& f, const Condition& c) {
  switch (c.kind) {
    case CondKind::Pattern:
      return (c.fact_var.empty() ? "" : "?" + c.fact_var + " <- ") + tuple_text(f, c.tuple);
    case CondKind::Not: {
      if (c.tests.empty()) return "not " + tuple_text(f, c.tuple);
      std::string out = "not { " + tuple_text(f, c.tuple);
      for (const Condition& t : c.tests) out += " " + condition_text(f, t).substr(5);  // without "test "
      return out + " }";
    }
    case CondKind::Test:
      return fmt::format("test {} {} {}", expr_text(f, c.lhs), cmp_text(c.op), expr_text(f, c.rhs));
  }
  return {};
}

std::string delay_text(const FasFile& f, const DelaySpec& d) {
  switch (d.kind) {
    case DelaySpec::Kind::None: return "none";
    case DelaySpec::Kind::Expr:
      return expr_text(f, d.value) + (d.plan ? " plan " + expr_text(f, *d.plan) : "");
    case DelaySpec::Kind::Lookup: {
      std::string inner = tuple_text(f, d.lookup);
      return "lookup (" + d.lookup_head + (d.lookup.fields.empty() ? "" : " ") +
             inner.substr(1, inner.size() - 2) + ")";
    }
  }
  return {};
}

void dump_fas(std::string& out, const FasFile& f) {
  for (const Import& i : f.imports) out += fmt::format("  import \"{}\" {}\n", i.path, at(i.loc));
  for (const Priorities& p : f.priorities) out += fmt::format("  priorities {} {}\n", p.levels, at(p.loc));
  if (!f.shapes.empty()) out += "  states\n";
  for (const Shape& s : f.shapes) {
    std::string text = "(";
    for (std::size_t i = 0; i < s.fields.size(); ++i) {
      const ShapeField& fl = s.fields[i];
      if (i) text += ' ';
      text += fl.is_slot ? "?" + fl.var + (fl.type.empty() ? "" : ":" + fl.type) : literal_text(fl.constant);
    }
    out += fmt::format("    {}) {}\n", text, at(s.loc));
  }
  if (!f.init.empty()) out += "  init\n";
  for (const Tuple& t : f.init) out += fmt::format("    {} {}\n", tuple_text(f, t), at(t.loc));
  for (const Rule& r : f.rules) {
    out += fmt::format("  rule {} {}\n", r.name, at(r.loc));
    if (!r.pre.empty()) out += "    pre\n";
    for (const Condition& c : r.pre) out += fmt::format("      {} {}\n", condition_text(f, c), at(c.loc));
    if (!r.deletes.empty()) out += "    delete\n";
    for (const DeleteItem& d : r.deletes)
      out += fmt::format("      {} {}\n", d.is_fact_var ? "?" + d.fact_var : tuple_text(f, d.tuple), at(d.loc));
    if (!r.adds.empty()) out += "    add\n";
    for (const Tuple& t : r.adds) out += fmt::format("      {} {}\n", tuple_text(f, t), at(t.loc));
    if (!r.actions.empty()) out += "    action\n";
    for (const Tuple& t : r.actions) out += fmt::format("      {} {}\n", tuple_text(f, t), at(t.loc));
    if (r.delay.kind != DelaySpec::Kind::None)
      out += fmt::format("    delay {} {}\n", delay_text(f, r.delay), at(r.delay.loc));
    if (r.priority) out += fmt::format("    priority {} {}\n", *r.priority, at(r.priority_loc));
    if (r.unconditional) out += fmt::format("    unconditional every {} {}\n", delay_text(f, r.period), at(r.period.loc));
  }
  for (const HeuristicDecl& h : f.heuristics) {
    out += fmt::format("  heuristic {} {}\n", h.name, at(h.loc));
    if (h.held) out += fmt::format("    held {}\n", tuple_text(f, *h.held));
    if (h.units) out += fmt::format("    units {}\n", tuple_text(f, *h.units));
    if (h.robots) out += fmt::format("    robots {}\n", *h.robots);
    if (h.fetch) out += fmt::format("    fetch {}\n", format_decimal(*h.fetch));
    if (h.op_time) out += fmt::format("    op_time {}\n", format_decimal(*h.op_time));
  }
  for (const Goal& g : f.goals) {
    out += fmt::format("  goal {}\n", at(g.loc));
    for (const Condition& c : g.conditions) out += fmt::format("    {} {}\n", condition_text(f, c), at(c.loc));
  }
}

std::string number_text(const Number& n) { return n.is_int ? std::to_string(n.i) : format_decimal(n.d); }

void dump_aog(std::string& out, const AogFile& g) {
  out += fmt::format("  graph {} {}\n", g.graph.text, at(g.graph.loc));
  out += "    parts";
  for (const Name& p : g.parts) out += " " + p.text;
  out += "\n";
  for (const NodeDecl& n : g.nodes) {
    out += fmt::format("    node {} {{", n.name.text);
    for (const Name& p : n.parts) out += " " + p.text;
    out += fmt::format(" }} {}\n", at(n.name.loc));
  }
  for (const OpDecl& o : g.ops) {
    out += fmt::format("    op {} {} {} <-", o.name.text, o.kind.text, o.parent.text);
    for (const Name& c : o.children) out += " " + c.text;
    if (o.weight) out += " weight " + number_text(*o.weight);
    if (o.time) {
      out += " time ";
      if (o.time->function.empty()) {
        out += o.time->args.empty() ? "?" : number_text(o.time->args[0]);
      } else {
        out += o.time->function + "(";
        for (std::size_t i = 0; i < o.time->args.size(); ++i)
          out += (i ? ", " : "") + number_text(o.time->args[i]);
        out += ")";
      }
    }
    out += fmt::format(" {}\n", at(o.loc));
  }
}

}  // namespace

std::string expr_text(const FasFile& f, ExprId id) {
  const Expr& e = f.expr(id);
  switch (e.kind) {
    case ExprKind::Literal: return literal_text(e.lit);
    case ExprKind::Var: return "?" + e.name();
    case ExprKind::Wildcard: return "?_";
    case ExprKind::Neg: return "-" + expr_text(f, e.lhs);
    case ExprKind::Binary:
      return fmt::format("({} {} {})", expr_text(f, e.lhs), bin_text(e.op), expr_text(f, e.rhs));
    case ExprKind::Call: {
      std::string out = e.name() + "(";
      for (std::size_t i = 0; i < e.args.size(); ++i) out += (i ? ", " : "") + expr_text(f, e.args[i]);
      return out + ")";
    }
  }
  return {};
}

std::string dump(const Program& program, const SourceManager& sources) {
  std::string out;
  for (const Module& m : program.modules) {
    out += fmt::format("module {}\n", sources.get(m.file).path);
    if (auto* fas = std::get_if<FasFile>(&m.content)) dump_fas(out, *fas);
    else dump_aog(out, std::get<AogFile>(m.content));
  }
  return out;
}

}  // namespace fas::ast
