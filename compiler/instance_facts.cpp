#include "instance_facts.h"

#include "sema/check.h"

namespace fas {

std::optional<CompiledRules> with_instance_facts(const CompiledRules& rules, std::span<const std::string> files,
                                                 const LoadOptions& options, SourceManager& sources, Diagnostics& diags) {
  LoadOptions facts_only = options;
  facts_only.facts_inputs = files.size();
  ast::Program program = load(files, facts_only, sources, diags);
  if (diags.has_errors()) return std::nullopt;
  // The rule set's states as the checker declares them (lower.cpp makes the opposite step).
  std::vector<sema::Shape> shapes;
  for (const State& st : rules.states) {
    sema::Shape s;
    s.from_stdlib = true;  // never reported unused here
    for (const StateSlot& sl : st.slots)
      s.slots.push_back(sema::Slot{sl.is_const, sl.constant, static_cast<sema::Type>(sl.type), sl.name});
    shapes.push_back(std::move(s));
  }
  SymbolTable symbols = rules.symbols;
  auto facts = sema::check_facts(program, std::move(shapes), symbols, sources, diags);
  if (!facts) return std::nullopt;
  CompiledRules out = rules;
  out.symbols = std::move(symbols);
  for (sema::Fact& f : *facts) out.init.push_back(std::move(f.fields));
  return out;
}

}  // namespace fas
