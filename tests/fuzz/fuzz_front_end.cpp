// libFuzzer target: the .fas and .aog front end (source checks, both parse paths, the checker,
// lowering and the network) on any bytes. The first byte picks the file kind. Diagnostics are
// the expected answer to bad input; a crash, a leak or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "compile_rule_set.h"
#include "diag/render.h"
#include "parse/parse.h"
#include "sema/check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  bool aog = data[0] & 1;
  std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  fas::SourceManager sources;
  fas::Diagnostics diags;
  fas::SourceId id = sources.add(aog ? "fuzz.aog" : "fuzz.fas", std::move(text));
  fas::ast::Program program;
  if (aog) program.modules.push_back(fas::ast::Module{id, fas::parse_aog(sources, id, diags)});
  else program.modules.push_back(fas::ast::Module{id, fas::parse_fas(sources, id, diags)});
  if (!diags.has_errors())
    if (auto checked = fas::sema::check(program, sources, diags)) (void)fas::compile_rule_set(*checked);
  (void)fas::render_all(diags, sources, 50);
  return 0;
}
