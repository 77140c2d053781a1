#include "instance_facts.h"

#include <filesystem>
#include <set>

#include "parse/fact_scanner.h"
#include "parse/source_check.h"
#include "sema/check.h"
#include "sema/shape_index.h"

namespace fas {

namespace {

namespace fs = std::filesystem;

// The rule set's states as the checker declares them (lower.cpp makes the opposite step).
std::vector<sema::Shape> declared_shapes(const CompiledRules& rules) {
  std::vector<sema::Shape> shapes;
  for (const State& st : rules.states) {
    sema::Shape s;
    s.from_stdlib = true;  // never reported unused here
    for (const StateSlot& sl : st.slots)
      s.slots.push_back(sema::Slot{sl.is_const, sl.constant, static_cast<sema::Type>(sl.type), sl.name});
    shapes.push_back(std::move(s));
  }
  return shapes;
}

// Each fact of a scanned file to values, checked against the states; stops at the first fact
// that is empty or that no state admits.
class FactValues final : public parse::FactVisitor {
 public:
  FactValues(const std::vector<sema::Shape>& shapes, SymbolTable& symbols, std::vector<std::vector<Value>>& out)
      : index_(shapes, symbols), symbols_(symbols), out_(out) {}

  void reserve(std::size_t tuples, std::size_t) override { out_.reserve(out_.size() + tuples); }

  bool fact(std::span<const ast::Literal> fields) override {
    if (fields.empty()) return false;
    infos_.clear();
    for (const ast::Literal& lit : fields) infos_.push_back(sema::FieldInfo::constant(sema::literal_value(lit, symbols_), Loc{}));
    if (!index_.first(infos_)) return false;
    std::vector<Value>& f = out_.emplace_back();
    f.reserve(infos_.size());
    for (const sema::FieldInfo& i : infos_) f.push_back(i.value);
    return true;
  }

 private:
  sema::ShapeIndex index_;
  SymbolTable& symbols_;
  std::vector<std::vector<Value>>& out_;
  std::vector<sema::FieldInfo> infos_;
};

// The fast path: every file read and scanned straight to values, with no syntax tree and no
// diagnostic. Nothing when any part of any file is outside it (a file that cannot be read, a
// source-check finding, anything but init blocks of ground facts, a fact no state admits): the
// full path then reads them all again and reports. It takes the files as load() does: each
// .fas file once, however often it is named.
std::optional<CompiledRules> direct(const CompiledRules& rules, std::span<const std::string> files,
                                    const LoadOptions& options) {
  SymbolTable symbols = rules.symbols;
  std::vector<std::vector<Value>> facts;
  std::vector<sema::Shape> shapes = declared_shapes(rules);
  FactValues values(shapes, symbols, facts);
  std::set<fs::path> seen;
  for (const std::string& arg : files) {
    fs::path path = fs::path(arg).lexically_normal();
    if (path.extension() != ".fas") return std::nullopt;
    std::error_code ec;
    fs::path key = fs::weakly_canonical(path, ec);
    if (ec) key = path;
    if (!seen.insert(key).second) continue;
    std::uintmax_t too_large = 0;
    std::optional<std::string> text = read_file(path, options.max_source_bytes, too_large);
    if (!text) return std::nullopt;
    SourceManager sources;
    Diagnostics diags;
    SourceId id = sources.add(path.string(), std::move(*text));
    if (!parse::check_source(sources, id, parse::kFasLexicon, diags) || !diags.all().empty()) return std::nullopt;
    if (!parse::scan_fact_literals(sources.get(id), values)) return std::nullopt;
  }
  CompiledRules out = rules;
  out.symbols = std::move(symbols);
  out.init.reserve(out.init.size() + facts.size());
  for (std::vector<Value>& f : facts) out.init.push_back(std::move(f));
  return out;
}

}  // namespace

std::optional<CompiledRules> with_instance_facts(const CompiledRules& rules, std::span<const std::string> files,
                                                 const LoadOptions& options, SourceManager& sources, Diagnostics& diags) {
  if (auto fast = direct(rules, files, options)) return fast;
  LoadOptions facts_only = options;
  facts_only.facts_inputs = files.size();
  ast::Program program = load(files, facts_only, sources, diags);
  if (diags.has_errors()) return std::nullopt;
  SymbolTable symbols = rules.symbols;
  auto facts = sema::check_facts(program, declared_shapes(rules), symbols, sources, diags);
  if (!facts) return std::nullopt;
  CompiledRules out = rules;
  out.symbols = std::move(symbols);
  for (sema::Fact& f : *facts) out.init.push_back(std::move(f.fields));
  return out;
}

}  // namespace fas
