// Instance facts for a compiled rule set (compiler/instance_facts.cpp): the fast path, which reads
// the files straight to values, must give the facts a source compilation of the same files gives,
// in its order; a file it does not take must get the full path's diagnostics.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "compile_rule_set.h"
#include "instance_facts.h"
#include "test_support.h"

using namespace fas;
namespace fs = std::filesystem;

namespace {

const char* kRules = R"(
states {
  (robot ?r:int ready)
  (site ?r:int ?s:int ?kind ?p:num)
  (label ?s:str)
  (any ?x ?y)
}
init { (robot 1 ready) }
rule ship {
  pre (robot ?r ready) (site ?r ?s done ?p)
  delete (site ?r ?s done ?p)
  action (shipped ?r ?p)
}
)";

struct Dir {
  fs::path path;
  Dir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("fasc-instance-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~Dir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

std::vector<std::string> texts(const CompiledRules& rs) {
  std::vector<std::string> out;
  for (const auto& f : rs.init) {
    std::string s;
    for (const Value& v : f) s += (s.empty() ? "" : " ") + v.to_string(rs.symbols) + ":" + std::to_string(static_cast<int>(v.kind()));
    out.push_back(s);
  }
  return out;
}

struct Loaded {
  SourceManager sources;
  Diagnostics diags;
  std::optional<CompiledRules> rules;
  [[nodiscard]] std::vector<std::string> kinds() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags.sorted()) out.emplace_back(info(d.kind).name);
    return out;
  }
};

// The rules compiled from source together with data files (name, text), in that order: the
// facts the fast path must give.
CompiledRules compiled_together(const std::vector<std::pair<std::string, std::string>>& data) {
  test::Files files = {{"rules.fas", kRules}};
  std::vector<std::string> names = {"rules.fas"};
  for (const auto& [name, text] : data) {
    files.emplace(name, text);
    names.push_back(name);
  }
  test::Compilation source(files, names);
  INFO(source.rendered());
  REQUIRE(source.result.checked);
  return compile_rule_set(*source.result.checked);
}

void load_facts(Loaded& out, const CompiledRules& rules, const std::vector<std::string>& files) {
  out.rules = with_instance_facts(rules, files, LoadOptions{}, out.sources, out.diags);
}

}  // namespace

TEST_CASE("instance facts read without a tree are the facts a source compilation reads") {
  const std::string a =
      "// kits\ninit {\n  (site 1 4 base 1)\n  (site 1 5 cylinder 2.5)\n  (label \"caf\xc3\xa9\")\n}\n"
      "/* more */ init { (any x -3) (any \"s\\\"q\" 1.5e3) (robot 2 ready) }\n";
  const std::string b = "init { (site 2 1 base 7) (any new_symbol 0.125) (site 1 4 base 1) }";
  CompiledRules want = compiled_together({{"a.fas", a}, {"b.fas", b}});

  auto rules = test::compile_text(kRules);
  REQUIRE(rules);
  Dir dir;
  std::string fa = dir.write("a.fas", a), fb = dir.write("b.fas", b);
  Loaded got;
  // a.fas twice, the second time by another spelling of its path: read once, as load() reads it.
  load_facts(got, *rules, {fa, fb, (dir.path / "." / "a.fas").string()});
  REQUIRE(got.rules);
  CHECK(got.diags.all().empty());
  CHECK(texts(*got.rules) == texts(want));
  CHECK(got.rules->init.size() == 1 + 6 + 3);
  // New symbols are interned after the rule set's own, which keep their ids.
  for (std::size_t i = 0; i < rules->symbols.size(); ++i)
    CHECK(got.rules->symbols.text(SymbolId::from_index(i)) == rules->symbols.text(SymbolId::from_index(i)));
}

TEST_CASE("instance facts naming many symbols, again and again, get each its own id") {
  // More texts than the fast path's cache of recent symbols holds, as symbols and as strings,
  // in an order that brings each back after others took its place.
  std::string data = "init {\n";
  for (int i = 0; i < 600; ++i) {
    int k = (i * 37) % 150;
    data += "  (any s" + std::to_string(k) + " \"s" + std::to_string((k * 7) % 150) + "\")\n";
  }
  data += "}\n";
  CompiledRules want = compiled_together({{"d.fas", data}});
  auto rules = test::compile_text(kRules);
  REQUIRE(rules);
  Dir dir;
  Loaded got;
  load_facts(got, *rules, {dir.write("d.fas", data)});
  REQUIRE(got.rules);
  CHECK(texts(*got.rules) == texts(want));
  CHECK(got.rules->symbols.size() == want.symbols.size());
}

TEST_CASE("instance facts the fast path does not take get the full path's diagnostics") {
  auto rules = test::compile_text(kRules);
  REQUIRE(rules);
  Dir dir;
  struct Case {
    std::string text;
    std::vector<std::string> kinds;
  };
  const std::vector<Case> cases = {
      {"init {\n  (site 1 4 base 1)\n  (site 1 4 base)\n}\n", {"arity-mismatch"}},
      {"init { (robot x ready) }", {"type-mismatch"}},
      {"init { (robt 1 ready) }", {"no-matching-state"}},
      {"init { (site 1 4 base ?p) }", {"non-ground-fact"}},
      {"init { () }", {"empty-tuple"}},
      {"init { (robot 1 ready) }\nrule r { pre (robot 1 ready) delete (robot 1 ready) }", {"not-facts"}},
      {"init { (robot 1 ready) ", {"syntax-error"}},
      {"init { (label \"\xff\") }", {"invalid-encoding"}},
      {"init { (robot 1 ready) } /* no end", {"unterminated-comment"}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    std::string f = dir.write("bad.fas", c.text);
    Loaded got;
    load_facts(got, *rules, {dir.write("good.fas", "init { (robot 3 ready) }"), f});
    CHECK_FALSE(got.rules);
    CHECK(got.kinds() == c.kinds);
  }
  Loaded missing;
  load_facts(missing, *rules, {(dir.path / "missing.fas").string()});
  CHECK_FALSE(missing.rules);
  CHECK(missing.kinds() == std::vector<std::string>{"file-not-found"});
  Loaded not_fas;
  load_facts(not_fas, *rules, {dir.write("data.txt", "init { (robot 3 ready) }")});
  CHECK_FALSE(not_fas.rules);
  CHECK(not_fas.kinds() == std::vector<std::string>{"not-facts"});
}
