// The checker's state, shared by the files that check declarations (check.cpp), rules and goals
// (check_rule.cpp) and expressions (check_expr.cpp). Internal to sema/.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "sema/check.h"
#include "sema/shape_index.h"

namespace fas::sema {

// The variables visible while checking one rule or goal body.
struct Scope {
  Body* body = nullptr;
  std::map<std::string, VarId> names;  // bound by positive patterns (or fact variables)
  std::map<std::string, VarId>* local = nullptr;  // the `not` being checked, if any

  [[nodiscard]] std::optional<VarId> find(const std::string& name) const;
};

// Each .fas file of a loaded program, in load order.
template <class F>
void for_each_fas(const ast::Program& program, F&& f) {
  for (const ast::Module& m : program.modules)
    if (const auto* fas = std::get_if<ast::FasFile>(&m.content)) f(*fas);
}

struct Builtin;  // a math function of expressions (check_expr.cpp)

// Where an expression stands: it decides what may appear in it.
enum class Use { Test, Add, Action, Delay, Period, Init, Param };

class Checker {
 public:
  Checker(const SourceManager& sources, Diagnostics& diags, const std::vector<std::string>& only_ops)
      : sources_(sources), diags_(diags), only_ops_(only_ops) {}
  std::optional<Program> run(const ast::Program& program);
  std::optional<std::vector<Fact>> run_facts(const ast::Program& program, std::vector<Shape> shapes, SymbolTable& symbols);

 private:
  // check.cpp
  void declare_shapes(const ast::FasFile& f);
  void check_init(const ast::FasFile& f);
  void check_priorities(const ast::Program& program);
  void check_graphs(const ast::Program& program);
  void add_graph_facts();  // graph_facts.cpp
  void check_heuristic(const ast::Program& program);
  void warn_no_heuristic(const ast::Program& program);
  void warn_unused(ShapeIndex& index);
  // warn_estimate.cpp
  void warn_held_unmatched();
  void warn_scaled_delay(const ast::Rule& r, const Rule& rule);
  std::string pattern_text(const Pattern& p, const Body& body) const;
  std::optional<std::string> suggested_held() const;
  Value intern(const ast::Literal& lit);

  // check_rule.cpp
  void check_rule(const ast::FasFile& f, const ast::Rule& r);
  void check_goal(const ast::FasFile& f, const ast::Goal& g);
  void check_conditions(const std::vector<ast::Condition>& conds, Scope& scope);
  std::optional<Test> check_test(const ast::Condition& c, Scope& scope);
  std::optional<Pattern> check_pattern(const ast::Tuple& t, Scope& scope, bool negated);
  std::optional<std::uint32_t> check_delete(const ast::DeleteItem& d, Scope& scope);
  std::optional<Tuple> check_tuple(const ast::Tuple& t, Scope& scope, Use use);
  void check_delay(const ast::DelaySpec& spec, Scope& scope, Rule& rule);
  void check_period(const ast::DelaySpec& spec, Rule& rule);
  void refine_types(Pattern& p, const std::vector<ShapeId>& admitting, Scope& scope);

  // check_expr.cpp
  std::optional<ExprId> check_expr(ast::ExprId id, Scope* scope, Use use);
  std::optional<Value> constant(ast::ExprId id, Use use);
  std::optional<Distribution> check_distribution(const ast::Expr& call);
  std::optional<ExprId> check_call(const ast::Expr& call, const Builtin& b, Scope* scope, Use use);
  ExprId add_expr(Expr e);
  std::string tuple_text(const ast::Tuple& t) const;

  const SourceManager& sources_;
  Diagnostics& diags_;
  Program out_;
  std::optional<ShapeIndex> index_;
  const ast::FasFile* file_ = nullptr;  // the file whose rules are being checked
  std::string held_text_;               // the heuristic's held pattern as written
  bool graph_imported_ = false;         // an .aog was imported (checked or not)
  const std::vector<std::string>& only_ops_;
  std::vector<FieldInfo> init_infos_;  // check_init's scratch, reused from fact to fact
};

}  // namespace fas::sema
