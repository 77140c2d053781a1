// libFuzzer target: `fasc serve`'s protocol (tools/fasc/serve_protocol.cpp) on any bytes, one
// request a line, on a small cell: two robots, parts, operations with delays, a goal. Error
// replies are the expected answer to bad lines; a crash, a leak, a sanitizer report or a reply
// that is not one JSON object is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "compile_rule_set.h"
#include "front_end.h"
#include "serve_protocol.h"
#include "sema/check.h"
#include "parse/parse.h"

namespace {

const char* kCell = R"(states { (Ready ?r) (Part ?p:int) (Done ?p:int) (Bin ?b ?n:int) (Label ?s:str) (W ?x:num) }
  init { (Ready A) (Ready B) (Bin left 2) }
  rule work { pre (Ready ?r) (Part ?p) delete (Ready ?r) (Part ?p) add (Ready ?r) (Done ?p)
              action (do ?r ?p) delay 2 + ?p % 3 }
  rule stow { pre (Done ?p) (Bin ?b ?n) delete (Done ?p) (Bin ?b ?n) add (Bin ?b ?n - 1) priority 2 }
  goal { not (Part ?_) })";

fas::RuleSet cell() {
  fas::SourceManager sources;
  fas::Diagnostics diags;
  fas::SourceId id = sources.add("cell.fas", kCell);
  fas::ast::Program program;
  program.modules.push_back(fas::ast::Module{id, fas::parse_fas(sources, id, diags)});
  auto checked = fas::sema::check(program, sources, diags);
  if (!checked || diags.has_errors()) std::abort();
  return fas::RuleSet(std::make_shared<const fas::CompiledRules>(fas::compile_rule_set(*checked)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fas::RuleSet rules = cell();
  if (size == 0) return 0;
  fas::SessionOptions options;
  options.completion = (data[0] & 1) ? fas::Completion::Reported : fas::Completion::Timed;
  // Searches bounded: a slow input is not a finding.
  fas::cli::ServeProtocol protocol(rules, options, fas::cli::ServeLimits{2000, 1});
  std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::size_t n = 0;
  while (!text.empty() && n < 256) {
    std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    std::string reply = protocol.handle(line, ++n);
    if (!nlohmann::json::accept(reply)) std::abort();
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return 0;
}
