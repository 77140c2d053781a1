// Helpers for unit tests: compile source text held in memory, or files in a temporary folder.
#pragma once

#include <filesystem>
#include <map>
#include <ranges>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <fmt/format.h>

#include "detail/compiled_rules.h"
#include "detail/search.h"
#include "front_end.h"
#include "ir/join_order.h"

// Lists of diagnostic kinds print as such when a check fails.
template <>
struct doctest::StringMaker<std::vector<std::string>> {
  static doctest::String convert(const std::vector<std::string>& v) {
    std::string s = "{";
    for (const auto& x : v) s += (s.size() > 1 ? ", " : "") + x;
    return (s + "}").c_str();
  }
};

// Times print as their exact decimal when a check fails.
template <>
struct doctest::StringMaker<fas::Time> {
  static doctest::String convert(fas::Time t) { return t.text().c_str(); }
};

namespace fas::test {

// A time given in units, for tests that compare with one (`CHECK(r.makespan == units(30))`).
inline Time units(double u) { return *Time::from_units(u); }

// A compilation of files written to a fresh temporary folder (removed on destruction). The
// inputs are `inputs`, else main.fas, else the only file.
using Files = std::map<std::string, std::string>;

class Compilation {
 public:
  explicit Compilation(Files files, std::vector<std::string> inputs = {});
  ~Compilation();
  Compilation(const Compilation&) = delete;
  Compilation& operator=(const Compilation&) = delete;

  SourceManager sources;
  Diagnostics diags;
  FrontEnd result;

  // The kinds of all diagnostics, in output order.
  [[nodiscard]] std::vector<std::string> kinds() const;
  [[nodiscard]] std::string rendered() const;

 private:
  std::filesystem::path dir_;
};

// One .fas file's text compiled alone.
std::vector<std::string> kinds_of(const std::string& fas_text);

// Files of the repository (paths below its root) compiled to a rule set; REQUIREs success.
CompiledRules compile_files(const std::vector<std::string>& files, const LoadOptions& options = {},
                            ir::JoinOrder join_order = ir::JoinOrder::Optimised);

// One .fas text compiled in memory to a rule set; on errors, nothing and the rendered messages.
std::optional<CompiledRules> compile_text(const std::string& fas_text, std::string* errors = nullptr,
                                          ir::JoinOrder join_order = ir::JoinOrder::Optimised);

// The search options of one of the 16 combinations of Sort, Cycle, Trans and Commute (bits 0-3
// of `combo`), with a 1 MiB transposition table.
inline SearchOptions enhancements(int combo) {
  SearchOptions o;
  o.sort = combo & 1;
  o.cycle = combo & 2;
  o.trans = combo & 4;
  o.commute = combo & 8;
  o.tt_mb = 1;
  return o;
}

// The seeds of a random test: its own n seeds, 1..n, in the suite; a campaign's, for a longer
// look for a disagreement, when the environment says so: FASC_TEST_SEEDS=K runs K times as many,
// FASC_TEST_SEED_BASE=B moves them to B+1.. (docs/reliability.md, "Differential campaigns"). A
// failure names its seed, so the two numbers reproduce it. A test's checks of its coverage (so
// many activations seen, so many cells solved) are its own seeds' and hold only in the suite.
struct Seeds {
  unsigned base = 0, scale = 1;
  static Seeds from_environment();
  [[nodiscard]] bool campaign() const { return base != 0 || scale != 1; }
  [[nodiscard]] unsigned count(unsigned n) const { return n * scale; }
  [[nodiscard]] unsigned seed(unsigned i) const { return base + i; }  // the i-th, from 1
  // The seeds of a test whose own are 1..n: `for (unsigned seed : seeds.of(200))`.
  [[nodiscard]] auto of(unsigned n) const { return std::views::iota(seed(1), seed(count(n)) + 1); }
};

}  // namespace fas::test
