// From the ANTLR parse tree of an .aog file to ast::AogFile.
#include <charconv>

#include <fmt/format.h>

#include "AogLexer.h"
#include "AogParser.h"
#include "parse/error_listener.h"
#include "parse/run_parser.h"
#include "parse/source_check.h"
#include "parse/parse.h"

namespace fas {

namespace {

using G = grammar::AogParser;

class AogBuilder {
 public:
  AogBuilder(SourceId file, Diagnostics& diags) : file_(file), diags_(diags) {}

  ast::AogFile build(G::FileContext* ctx) {
    ast::AogFile out;
    out.file = file_;
    auto* g = ctx->graph();
    out.graph = name(g->name());
    for (auto* item : g->graphItem()) {
      if (auto* p = dynamic_cast<G::PartsItemContext*>(item)) {
        for (auto* n : p->name()) out.parts.push_back(name(n));
      } else if (auto* n = dynamic_cast<G::NodeItemContext*>(item)) {
        ast::NodeDecl node;
        auto names = n->name();
        node.name = name(names[0]);
        for (std::size_t i = 1; i < names.size(); ++i) node.parts.push_back(name(names[i]));
        out.nodes.push_back(std::move(node));
      } else if (auto* o = dynamic_cast<G::OpItemContext*>(item)) {
        out.ops.push_back(op(o));
      }
    }
    return out;
  }

 private:
  ast::Name name(G::NameContext* c) { return {c->getText(), parse::loc_of(file_, c)}; }

  ast::Number number(G::NumberContext* c) {
    ast::Number n;
    n.loc = parse::loc_of(file_, c);
    bool negative = c->children.size() > 1;
    std::string text = (negative ? "-" : "") + (c->INT() ? c->INT() : c->DECIMAL())->getText();
    const char* end = text.data() + text.size();
    if (c->INT()) {
      auto [p, ec] = std::from_chars(text.data(), end, n.i);
      if (ec != std::errc() || p != end)
        diags_.report(DiagKind::NumberOutOfRange, n.loc, fmt::format("integer {} does not fit in 64 bits", text));
    } else {
      n.is_int = false;
      auto [p, ec] = std::from_chars(text.data(), end, n.d);
      if (ec != std::errc() || p != end)
        diags_.report(DiagKind::NumberOutOfRange, n.loc, fmt::format("decimal {} is out of range", text));
    }
    return n;
  }

  ast::OpDecl op(G::OpItemContext* o) {
    ast::OpDecl op;
    auto names = o->name();
    op.name = name(names[0]);
    op.kind = name(names[1]);
    op.parent = name(names[2]);
    for (std::size_t i = 3; i < names.size(); ++i) op.children.push_back(name(names[i]));
    op.loc = op.name.loc;
    for (auto* attr : o->opAttr()) {
      if (auto* w = dynamic_cast<G::WeightAttrContext*>(attr)) {
        op.weight = number(w->number());
      } else if (auto* t = dynamic_cast<G::TimeAttrContext*>(attr)) {
        ast::TimeSpec spec;
        spec.loc = parse::loc_of(file_, t->timeSpec());
        if (auto* tc = dynamic_cast<G::TimeConstContext*>(t->timeSpec())) {
          spec.args.push_back(number(tc->number()));
        } else if (auto* td = dynamic_cast<G::TimeDistContext*>(t->timeSpec())) {
          spec.function = td->name()->getText();
          for (auto* n : td->number()) spec.args.push_back(number(n));
        }
        op.time = std::move(spec);
      }
    }
    return op;
  }

  SourceId file_;
  Diagnostics& diags_;
};

}  // namespace

ast::AogFile parse_aog(const SourceManager& sources, SourceId file, Diagnostics& diags) {
  ast::AogFile empty;
  empty.file = file;
  if (!parse::check_source(sources, file, parse::kAogLexicon, diags)) return empty;
  return parse::run_parser<grammar::AogLexer, grammar::AogParser, ast::AogFile>(
      sources, file, diags, [&](auto* tree) { return AogBuilder(file, diags).build(tree); });
}

}  // namespace fas
