#include "test_support.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <random>

#include "compile_rule_set.h"
#include "diag/render.h"
#include "parse/parse.h"
#include "sema/check.h"

namespace fas::test {

namespace fs = std::filesystem;

Compilation::Compilation(Files files, std::vector<std::string> inputs) {
  std::random_device rd;
  dir_ = fs::temp_directory_path() / ("fasc-test-" + std::to_string(rd()) + std::to_string(rd()));
  fs::create_directories(dir_);
  for (auto& [name, text] : files) {
    fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
  }
  if (inputs.empty()) inputs.push_back(files.count("main.fas") ? "main.fas" : files.begin()->first);
  for (auto& in : inputs) in = (dir_ / in).string();
  LoadOptions options;
  options.stdlib_dirs.push_back((fs::path(FASC_SOURCE_DIR) / "stdlib").string());
  result = run_front_end(inputs, options, sources, diags);
}

Compilation::~Compilation() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

std::vector<std::string> Compilation::kinds() const {
  std::vector<std::string> out;
  for (const Diagnostic& d : diags.sorted()) out.emplace_back(info(d.kind).name);
  return out;
}

std::string Compilation::rendered() const { return render_all(diags, sources); }

std::vector<std::string> kinds_of(const std::string& fas_text) {
  Compilation c(Files{{"main.fas", fas_text}});
  return c.kinds();
}

CompiledRules compile_files(const std::vector<std::string>& files, const LoadOptions& options, ir::JoinOrder join_order) {
  std::vector<std::string> paths;
  for (const std::string& f : files) paths.push_back((fs::path(FASC_SOURCE_DIR) / f).string());
  SourceManager sources;
  Diagnostics diags;
  LoadOptions with_stdlib = options;  // the source tree's stdlib, as fasc finds it
  with_stdlib.stdlib_dirs.push_back((fs::path(FASC_SOURCE_DIR) / "stdlib").string());
  FrontEnd fe = run_front_end(paths, with_stdlib, sources, diags);
  INFO(render_all(diags, sources));
  REQUIRE(fe.checked);
  return compile_rule_set(*fe.checked, join_order);
}

std::optional<CompiledRules> compile_text(const std::string& fas_text, std::string* errors, ir::JoinOrder join_order) {
  SourceManager sources;
  Diagnostics diags;
  SourceId id = sources.add("test.fas", fas_text);
  ast::Program program;
  program.modules.push_back(ast::Module{id, parse_fas(sources, id, diags)});
  std::optional<sema::Program> checked;
  if (!diags.has_errors()) checked = sema::check(program, sources, diags);
  if (!checked) {
    if (errors) *errors = render_all(diags, sources);
    return std::nullopt;
  }
  return compile_rule_set(*checked, join_order);
}

Seeds Seeds::from_environment() {
  auto number = [](const char* name, unsigned fallback, unsigned least, unsigned most) {
    const char* text = std::getenv(name);
    if (!text || !*text) return fallback;
    char* end = nullptr;
    errno = 0;
    unsigned long n = std::strtoul(text, &end, 10);
    bool ok = *end == '\0' && errno == 0 && text[0] != '-' && n >= least && n <= most;
    std::string why = fmt::format("{} must be a whole number from {} to {}, not '{}'", name, least, most, text);
    REQUIRE_MESSAGE(ok, why);
    return static_cast<unsigned>(n);
  };
  Seeds s;
  // Bounds that keep a seed in 32 bits: a test's own seeds are at most a thousand.
  s.scale = number("FASC_TEST_SEEDS", 1, 1, 1'000'000);
  s.base = number("FASC_TEST_SEED_BASE", 0, 0, 1'000'000'000);
  if (s.campaign()) MESSAGE("campaign: " << s.scale << " times the seeds, from " << s.base + 1);
  return s;
}

}  // namespace fas::test
