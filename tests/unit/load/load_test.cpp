#include <doctest/doctest.h>

#include "test_support.h"

using fas::test::Compilation;
using fas::test::Files;

TEST_CASE("imports are loaded once each, dependencies first") {
  Compilation c(Files{{"main.fas", "import \"a.fas\"; import \"b.fas\"; init { (A 1) (B 2) }"},
                 {"a.fas", "import \"common.fas\"; states { (A ?x) }"},
                 {"b.fas", "import \"common.fas\"; states { (B ?x) }"},
                 {"common.fas", "states { (C ?x) } init { (C 0) }"}});
  REQUIRE(c.kinds().empty());
  REQUIRE(c.result.ast.modules.size() == 4);
  auto name = [&](std::size_t i) { return c.sources.get(c.result.ast.modules[i].file).path; };
  CHECK(name(0).ends_with("common.fas"));
  CHECK(name(1).ends_with("a.fas"));
  CHECK(name(2).ends_with("b.fas"));
  CHECK(name(3).ends_with("main.fas"));
}

TEST_CASE("an import path is relative to the importing file") {
  Compilation c(Files{{"cell/main.fas", "import \"../products/p.aog\";"},
                 {"products/p.aog", "graph P { parts { A B } op o x P <- A B; }"}});
  CHECK(c.kinds().empty());
  REQUIRE(c.result.checked);
  CHECK(c.result.checked->graphs.size() == 1);
}

TEST_CASE("a bare name imports a stdlib module") {
  Compilation c(Files{{"main.fas", "import \"cell\";\ninit { (Robot Adept Ready) }"}});
  CHECK(c.kinds().empty());
  CHECK(c.sources.get(c.result.ast.modules[0].file).path == "<stdlib>/cell.fas");
  Compilation d(Files{{"main.fas", "import \"no_such_module\";"}});
  CHECK(d.kinds() == std::vector<std::string>{"import-not-found"});
}

TEST_CASE("an import cycle is reported once, with the chain") {
  Compilation c(Files{{"a.fas", "import \"b.fas\";"}, {"b.fas", "import \"c.fas\";"},
                 {"c.fas", "import \"a.fas\";"}});
  REQUIRE(c.kinds() == std::vector<std::string>{"import-cycle"});
  const auto& d = c.diags.all()[0];
  CHECK(d.message.find("a.fas -> ") != std::string::npos);
  CHECK(d.notes.size() == 2);
}

TEST_CASE("a file importing itself is a cycle") {
  Compilation c(Files{{"a.fas", "import \"a.fas\";"}});
  CHECK(c.kinds() == std::vector<std::string>{"import-cycle"});
}

TEST_CASE("inputs that cannot be read or are of no known kind are errors, the rest still checked") {
  Compilation c(Files{{"a.fas", "states { (A ?x) } init { (A 1) (B 1) }"}, {"notes.txt", "x"}},
                {"a.fas", "missing.fas", "notes.txt"});
  auto k = c.kinds();
  std::sort(k.begin(), k.end());
  CHECK(k == std::vector<std::string>{"file-not-found", "unknown-file-kind"});
}
