#include "instance_facts.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>

#include "detail/artifact.h"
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
  FactValues(const std::vector<sema::Shape>& shapes, SymbolTable& symbols, FactList& out)
      : index_(shapes, symbols), symbols_(symbols), out_(out) {}

  void reserve(std::size_t tuples, std::size_t words) override {
    out_.reserve(out_.size() + tuples, out_.values() + words);
  }

  bool fact(std::span<const ast::Literal> fields) override {
    if (fields.empty()) return false;
    infos_.clear();
    for (const ast::Literal& lit : fields) infos_.push_back(sema::FieldInfo::constant(value(lit), Loc{}));
    if (!index_.first(infos_)) return false;
    values_.clear();
    for (const sema::FieldInfo& i : infos_) values_.push_back(i.value);
    out_.push_back(values_);
    return true;
  }

 private:
  // A literal's value; a symbol's or a string's id from a small cache of recent texts (a data
  // file names the same few symbols a million times), else from the symbol table.
  Value value(const ast::Literal& lit) {
    if (lit.kind != ast::LitKind::Symbol && lit.kind != ast::LitKind::String) return sema::literal_value(lit, symbols_);
    std::uint64_t h = fnv1a(lit.text);
    Recent& r = recent_[(h ^ (h >> 29)) % recent_.size()];
    if (!r.id.valid() || r.text != lit.text) {
      r.text = lit.text;
      r.id = symbols_.intern(lit.text);
    }
    return lit.kind == ast::LitKind::Symbol ? Value::symbol(r.id) : Value::string(r.id);
  }

  struct Recent {
    std::string text;
    SymbolId id;
  };
  std::array<Recent, 64> recent_{};
  sema::ShapeIndex index_;
  SymbolTable& symbols_;
  FactList& out_;
  std::vector<sema::FieldInfo> infos_;
  std::vector<Value> values_;
};

// The fast path: every file read and scanned straight to values, with no syntax tree and no
// diagnostic. Nothing when any part of any file is outside it (a file that cannot be read, a
// source-check finding, anything but init blocks of ground facts, a fact no state admits): the
// full path then reads them all again and reports. It takes the files as load() does: each
// .fas file once, however often it is named.
std::optional<CompiledRules> direct(const CompiledRules& rules, std::span<const std::string> files,
                                    const LoadOptions& options) {
  SymbolTable symbols = rules.symbols;
  FactList facts = rules.init;  // the files' facts after the rule set's own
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
    // What check_source finds in a file the scanner takes is a byte that is not UTF-8 (in a
    // string or a comment: the scanner declines one anywhere else): nesting is init { ( -1 ) }
    // at most, and an unclosed comment the scanner declines. ASCII is UTF-8, so only a file with
    // other bytes is checked.
    const std::string& all = sources.get(id).text;
    bool ascii = std::all_of(all.begin(), all.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
    if (!ascii && (!parse::check_source(sources, id, parse::kFasLexicon, diags) || !diags.all().empty())) return std::nullopt;
    if (!parse::scan_fact_literals(sources.get(id), values)) return std::nullopt;
  }
  CompiledRules out = rules;
  out.symbols = std::move(symbols);
  out.init = std::move(facts);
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
