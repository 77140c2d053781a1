// From the ANTLR parse tree of a .fas file to ast::FasFile.
#include <charconv>

#include <fmt/format.h>

#include "FasLexer.h"
#include "FasParser.h"
#include "parse/error_listener.h"
#include "parse/fact_scanner.h"
#include "parse/run_parser.h"
#include "parse/source_check.h"
#include "detail/limits.h"
#include "parse/parse.h"

namespace fas {

namespace {

using G = grammar::FasParser;

class FasBuilder {
 public:
  FasBuilder(SourceId file, Diagnostics& diags) : file_(file), diags_(diags) { out_.file = file; }

  ast::FasFile build(G::FileContext* ctx) {
    for (auto* item : ctx->item()) {
      if (auto* i = item->importDecl()) {
        std::string raw = i->STRING()->getText();
        out_.imports.push_back({unescape(raw), loc(i->STRING())});
      } else if (auto* p = item->prioritiesDecl()) {
        out_.priorities.push_back({signed_int(p->signedInt()), loc(p->signedInt())});
      } else if (auto* s = item->statesBlock()) {
        for (auto* sh : s->shape()) out_.shapes.push_back(shape(sh));
      } else if (auto* in = item->initBlock()) {
        for (auto* t : in->tuple()) out_.init.push_back(tuple(t));
      } else if (auto* r = item->ruleDecl()) {
        out_.rules.push_back(rule(r));
      } else if (auto* h = item->heuristicDecl()) {
        out_.heuristics.push_back(heuristic(h));
      } else if (auto* g = item->goalDecl()) {
        ast::Goal goal;
        goal.loc = loc(g->GOAL());
        for (auto* c : g->condition()) goal.conditions.push_back(condition(c));
        out_.goals.push_back(std::move(goal));
      }
    }
    return std::move(out_);
  }

 private:
  Loc loc(antlr4::tree::TerminalNode* n) { return parse::loc_of(file_, n); }
  Loc loc(antlr4::ParserRuleContext* c) { return parse::loc_of(file_, c); }
  Loc loc(const antlr4::Token* t) { return parse::loc_of(file_, t); }

  static std::string unescape(const std::string& raw) {
    std::string s;
    for (std::size_t i = 1; i + 1 < raw.size(); ++i) {
      if (raw[i] == '\\' && i + 2 < raw.size()) {
        char c = raw[++i];
        s += c == 'n' ? '\n' : c == 't' ? '\t' : c;
      } else {
        s += raw[i];
      }
    }
    return s;
  }

  std::int64_t parse_int(const std::string& text, Loc l, bool negative = false) {
    std::string digits = negative ? "-" + text : text;
    std::int64_t v = 0;
    auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec != std::errc() || p != digits.data() + digits.size()) {
      diags_.report(DiagKind::NumberOutOfRange, l,
                    fmt::format("integer {} does not fit in 64 bits", digits));
      return 0;
    }
    return v;
  }

  double parse_decimal(const std::string& text, Loc l) {
    double v = 0;
    auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || p != text.data() + text.size()) {
      diags_.report(DiagKind::NumberOutOfRange, l, fmt::format("decimal {} is out of range", text));
      return 0;
    }
    return v;
  }

  std::int64_t signed_int(G::SignedIntContext* c) {
    if (!c || !c->INT()) return 0;
    return parse_int(c->INT()->getText(), loc(c), c->children.size() > 1);
  }

  ast::Literal literal(G::LiteralContext* c) {
    ast::Literal lit;
    if (c->ID()) {
      lit.kind = ast::LitKind::Symbol;
      lit.text = c->ID()->getText();
    } else if (c->INT()) {
      lit.kind = ast::LitKind::Int;
      lit.i = parse_int(c->INT()->getText(), loc(c->INT()));
    } else if (c->DECIMAL()) {
      lit.kind = ast::LitKind::Decimal;
      lit.d = parse_decimal(c->DECIMAL()->getText(), loc(c->DECIMAL()));
    } else if (c->STRING()) {
      lit.kind = ast::LitKind::String;
      lit.text = unescape(c->STRING()->getText());
    }
    return lit;
  }

  ast::ExprId add(ast::Expr e) {
    out_.exprs.push_back(std::move(e));
    return ast::ExprId::from_index(out_.exprs.size() - 1);
  }

  ast::ExprId var_expr(antlr4::tree::TerminalNode* var) {
    ast::Expr e;
    e.loc = loc(var);
    e.lit.text = var->getText().substr(1);
    e.kind = e.lit.text == "_" ? ast::ExprKind::Wildcard : ast::ExprKind::Var;
    return add(std::move(e));
  }

  // The parser nests brackets and prefix minus no deeper than kMaxExprDepth (source_check.h),
  // but a chain of operators (`1 + 1 + ...`) is a loop to it and a tree as deep as it is long
  // here: past the limit, one diagnostic and an empty expression.
  ast::ExprId expr(G::ExprContext* c) {
    ast::Expr e;
    e.loc = loc(c);
    if (!c) return add(std::move(e));
    struct Level {
      int& d;
      explicit Level(int& x) : d(++x) {}
      ~Level() { --d; }
    } level(depth_);
    if (depth_ > kMaxExprDepth) {
      if (!deep_reported_)
        diags_.report(DiagKind::NestingTooDeep, e.loc,
                      fmt::format("this expression is nested more than {} levels deep", kMaxExprDepth));
      deep_reported_ = true;
      return add(ast::Expr{});
    }
    if (depth_ == 1) deep_reported_ = false;
    if (auto* n = dynamic_cast<G::NegExprContext*>(c)) {
      e.kind = ast::ExprKind::Neg;
      e.lhs = expr(n->expr());
    } else if (auto* m = dynamic_cast<G::MulExprContext*>(c)) {
      e.kind = ast::ExprKind::Binary;
      std::string op = m->op->getText();
      e.op = op == "*" ? ast::BinOp::Mul : op == "/" ? ast::BinOp::Div : ast::BinOp::Mod;
      e.lhs = expr(m->expr(0));
      e.rhs = expr(m->expr(1));
      e.loc = loc(m->op);
    } else if (auto* a = dynamic_cast<G::AddExprContext*>(c)) {
      e.kind = ast::ExprKind::Binary;
      e.op = a->op->getText() == "+" ? ast::BinOp::Add : ast::BinOp::Sub;
      e.lhs = expr(a->expr(0));
      e.rhs = expr(a->expr(1));
      e.loc = loc(a->op);
    } else if (auto* call = dynamic_cast<G::CallExprContext*>(c)) {
      e.kind = ast::ExprKind::Call;
      std::string t = call->CALL()->getText();
      e.lit.text = t.substr(0, t.size() - 1);
      e.loc = loc(call->CALL());
      e.loc.len = static_cast<std::uint32_t>(e.lit.text.size());
      for (auto* arg : call->expr()) e.args.push_back(expr(arg));
    } else if (auto* p = dynamic_cast<G::ParenExprContext*>(c)) {
      return expr(p->expr());
    } else if (auto* l = dynamic_cast<G::LiteralExprContext*>(c)) {
      e.kind = ast::ExprKind::Literal;
      e.lit = literal(l->literal());
    } else if (auto* v = dynamic_cast<G::VarExprContext*>(c)) {
      return var_expr(v->VAR());
    }
    return add(std::move(e));
  }

  ast::ExprId field(G::FieldContext* c) {
    if (auto* k = dynamic_cast<G::KeywordFieldContext*>(c)) {
      ast::Expr e;
      e.kind = ast::ExprKind::Literal;
      e.loc = loc(k);
      e.lit.kind = ast::LitKind::Symbol;
      e.lit.text = k->getText();
      return add(std::move(e));
    }
    return expr(static_cast<G::ExprFieldContext*>(c)->expr());
  }

  ast::Tuple tuple(G::TupleContext* c) {
    ast::Tuple t;
    t.loc = loc(c);
    for (auto* f : c->field()) t.fields.push_back(field(f));
    return t;
  }

  ast::Shape shape(G::ShapeContext* c) {
    ast::Shape s;
    s.loc = loc(c);
    for (auto* f : c->shapeField()) {
      ast::ShapeField sf;
      sf.loc = loc(f);
      if (auto* slot = dynamic_cast<G::ShapeSlotContext*>(f)) {
        sf.is_slot = true;
        sf.var = slot->VAR()->getText().substr(1);
        sf.loc = loc(slot->VAR());
        if (slot->ID()) {
          sf.type = slot->ID()->getText();
          sf.type_loc = loc(slot->ID());
        }
      } else if (auto* k = dynamic_cast<G::ShapeKeywordContext*>(f)) {
        sf.constant.kind = ast::LitKind::Symbol;
        sf.constant.text = k->getText();
      } else {
        sf.constant = literal(static_cast<G::ShapeConstContext*>(f)->literal());
      }
      s.fields.push_back(std::move(sf));
    }
    return s;
  }

  ast::Condition condition(G::ConditionContext* c) {
    ast::Condition cond;
    cond.loc = loc(c);
    if (auto* p = dynamic_cast<G::PatternCondContext*>(c)) {
      cond.kind = ast::CondKind::Pattern;
      cond.tuple = tuple(p->tuple());
      if (p->VAR()) {
        cond.fact_var = p->VAR()->getText().substr(1);
        cond.fact_var_loc = loc(p->VAR());
      }
    } else if (auto* n = dynamic_cast<G::NotCondContext*>(c)) {
      cond.kind = ast::CondKind::Not;
      cond.tuple = tuple(n->tuple());
    } else if (auto* nb = dynamic_cast<G::NotBlockCondContext*>(c)) {
      cond.kind = ast::CondKind::Not;
      cond.tuple = tuple(nb->tuple());
      for (auto* t : nb->test()) cond.tests.push_back(test(t));
    } else if (auto* tc = dynamic_cast<G::TestCondContext*>(c)) {
      return test(tc->test());
    }
    return cond;
  }

  ast::Condition test(G::TestContext* t) {
    ast::Condition cond;
    cond.kind = ast::CondKind::Test;
    std::string op = t->op->getText();
    cond.op = op == "==" ? ast::CmpOp::Eq
            : op == "!=" ? ast::CmpOp::Ne
            : op == "<"  ? ast::CmpOp::Lt
            : op == "<=" ? ast::CmpOp::Le
            : op == ">"  ? ast::CmpOp::Gt
                         : ast::CmpOp::Ge;
    cond.lhs = expr(t->expr(0));
    cond.rhs = expr(t->expr(1));
    cond.loc = loc(t->op);
    return cond;
  }

  ast::DelaySpec delay(G::DelaySpecContext* c) {
    ast::DelaySpec d;
    if (!c) return d;
    d.loc = loc(c);
    if (auto* l = dynamic_cast<G::DelayLookupContext*>(c)) {
      d.kind = ast::DelaySpec::Kind::Lookup;
      auto* lk = l->lookup();
      d.lookup_head = lk->word()->getText();
      d.lookup.loc = loc(lk);
      for (auto* f : lk->field()) d.lookup.fields.push_back(field(f));
    } else if (auto* e = dynamic_cast<G::DelayExprContext*>(c)) {
      d.kind = ast::DelaySpec::Kind::Expr;
      d.value = expr(e->expr(0));
      if (e->PLAN()) d.plan = expr(e->expr(1));
    }
    return d;
  }

  double number(G::NumberContext* n) {
    return n->INT() ? static_cast<double>(parse_int(n->INT()->getText(), loc(n)))
                    : parse_decimal(n->DECIMAL()->getText(), loc(n));
  }

  ast::HeuristicDecl heuristic(G::HeuristicDeclContext* c) {
    ast::HeuristicDecl h;
    h.name = c->ID() ? c->ID()->getText() : "";
    h.loc = loc(c->ID());
    for (auto* item : c->heuristicItem()) {
      if (auto* held = dynamic_cast<G::HeldItemContext*>(item)) h.held = tuple(held->tuple());
      else if (auto* u = dynamic_cast<G::UnitsItemContext*>(item)) h.units = tuple(u->tuple());
      else if (auto* r = dynamic_cast<G::RobotsItemContext*>(item)) {
        h.robots = parse_int(r->INT()->getText(), loc(r->INT()));
        h.robots_loc = loc(r->INT());
      } else if (auto* f = dynamic_cast<G::FetchItemContext*>(item)) {
        h.fetch = number(f->number());
        h.fetch_loc = loc(f->number());
      } else if (auto* o = dynamic_cast<G::OpTimeItemContext*>(item)) {
        h.op_time = number(o->number());
        h.op_time_loc = loc(o->number());
      }
    }
    return h;
  }

  ast::Rule rule(G::RuleDeclContext* c) {
    ast::Rule r;
    r.name = c->ID() ? c->ID()->getText() : "";
    r.loc = loc(c->ID());
    for (auto* s : c->section()) {
      Loc sl = loc(s->getStart());
      if (auto* pre = dynamic_cast<G::PreSectionContext*>(s)) {
        r.sections.push_back({ast::SectionKind::Pre, sl});
        for (auto* cond : pre->condition()) r.pre.push_back(condition(cond));
      } else if (auto* del = dynamic_cast<G::DeleteSectionContext*>(s)) {
        r.sections.push_back({ast::SectionKind::Delete, sl});
        for (auto* item : del->deleteItem()) {
          ast::DeleteItem d;
          d.loc = loc(item);
          if (auto* fv = dynamic_cast<G::DeleteFactContext*>(item)) {
            d.is_fact_var = true;
            d.fact_var = fv->VAR()->getText().substr(1);
          } else {
            d.tuple = tuple(static_cast<G::DeleteTupleContext*>(item)->tuple());
          }
          r.deletes.push_back(std::move(d));
        }
      } else if (auto* ad = dynamic_cast<G::AddSectionContext*>(s)) {
        r.sections.push_back({ast::SectionKind::Add, sl});
        for (auto* t : ad->tuple()) r.adds.push_back(tuple(t));
      } else if (auto* ac = dynamic_cast<G::ActionSectionContext*>(s)) {
        r.sections.push_back({ast::SectionKind::Action, sl});
        for (auto* t : ac->tuple()) r.actions.push_back(tuple(t));
      } else if (auto* de = dynamic_cast<G::DelaySectionContext*>(s)) {
        r.sections.push_back({ast::SectionKind::Delay, sl});
        r.delay = delay(de->delaySpec());
      } else if (auto* pr = dynamic_cast<G::PrioritySectionContext*>(s)) {
        r.sections.push_back({ast::SectionKind::Priority, sl});
        r.priority = signed_int(pr->signedInt());
        r.priority_loc = loc(pr->signedInt());
      } else if (auto* u = dynamic_cast<G::UnconditionalSectionContext*>(s)) {
        r.sections.push_back({ast::SectionKind::Unconditional, sl});
        if (u->EVERY()) {
          r.unconditional = true;
          r.period = delay(u->delaySpec());
        }
      }
    }
    return r;
  }

  SourceId file_;
  Diagnostics& diags_;
  ast::FasFile out_;
  int depth_ = 0;
  bool deep_reported_ = false;  // for the expression being built
};

}  // namespace

ast::FasFile parse_fas(const SourceManager& sources, SourceId file, Diagnostics& diags) {
  ast::FasFile empty;
  empty.file = file;
  if (!parse::check_source(sources, file, parse::kFasLexicon, diags)) return empty;
  if (auto facts = parse::scan_fact_file(sources.get(file), file)) return std::move(*facts);
  return parse_fas_with_grammar(sources, file, diags);
}

ast::FasFile parse_fas_with_grammar(const SourceManager& sources, SourceId file, Diagnostics& diags) {
  return parse::run_parser<grammar::FasLexer, grammar::FasParser, ast::FasFile>(
      sources, file, diags, [&](auto* tree) { return FasBuilder(file, diags).build(tree); });
}

}  // namespace fas
