#include <doctest/doctest.h>

#include "detail/artifact.h"
#include "detail/network_dump.h"
#include "engine/chain_session.h"
#include "test_support.h"

using namespace fas;

namespace {

CompiledRules sample() {
  std::string errors;
  auto rs = test::compile_text(R"(states { (Robot ?r Ready) (Robot ?r Site ?s:int ?k ?p) (Time ?r ?op ?d:num)
                                           (Fault ?r) (Log ?m:str) (Done ?p) }
    init { (Robot A Ready) (Robot A Site 1 Base 7) (Time A op 2.5) (Log "start") }
    priorities 5;
    rule r { pre (Robot ?r Ready) (Robot ?r Site ?s Base ?p) not (Fault ?r) ?s >= 1
             delete (Robot ?r Site ?s Base ?p) add (Done ?p * 2) (Log "did")
             action (Go ?r ?s) delay (Time ?r op) priority 4 }
    rule tick { pre (Done ?p) unconditional every uniform(1, 3) plan 2 }
    goal (Done ?x))", &errors);
  INFO(errors);
  REQUIRE(rs);
  return std::move(*rs);
}

std::string trace(const CompiledRules& rs) {
  ChainSession s(std::make_shared<const CompiledRules>(rs));
  std::string out;
  for (int i = 0; i < 10; ++i) {
    auto f = s.step();
    if (!f) break;
    out += fmt::format("{} {}\n", f->time.text(), s.rules().rule(f->rule).name);
  }
  return out;
}

std::string expect_refused(std::string_view bytes) {
  try {
    load_rule_set(bytes);
  } catch (const ArtifactError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a saved rule set loads back the same: network, rules, facts, and its runs") {
  CompiledRules rs = sample();
  ArtifactInfo info{kFasbVersion, "fasc test", 42};
  std::string bytes = save_rule_set(rs, info);
  ArtifactInfo read;
  CompiledRules back = load_rule_set(bytes, &read);
  CHECK(read.compiler_version == "fasc test");
  CHECK(read.source_hash == 42);
  CHECK(dump_network(back) == dump_network(rs));
  CHECK(back.rules.size() == rs.rules.size());
  CHECK(back.init == rs.init);
  CHECK(back.priority_levels == 5);
  CHECK(back.states.size() == rs.states.size());
  CHECK(trace(back) == trace(rs));
  CHECK(save_rule_set(back, info) == bytes);  // deterministic, and nothing lost
}

TEST_CASE("every truncation of a .fasb is refused with a message") {
  std::string bytes = save_rule_set(sample(), {});
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    CAPTURE(n);
    CHECK_FALSE(expect_refused(std::string_view(bytes).substr(0, n)).empty());
  }
}

TEST_CASE("every single corrupted byte is refused") {
  std::string bytes = save_rule_set(sample(), {});
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x5A);
    CAPTURE(i);
    CHECK_FALSE(expect_refused(bad).empty());
  }
}

TEST_CASE("another format version is refused by name") {
  std::string bytes = save_rule_set(sample(), {});
  bytes[8] = 9;  // the version follows the 8-byte magic
  CHECK(expect_refused(bytes).find("format version 9") != std::string::npos);
}

TEST_CASE("a file with a valid checksum but references out of range is refused, not run") {
  auto refused = [](auto&& mutate) {
    CompiledRules rs = sample();
    mutate(rs);
    return expect_refused(save_rule_set(rs, {}));
  };
  CHECK(refused([](CompiledRules& rs) { rs.nodes[1].alpha = AlphaId(999); }).find("alpha") != std::string::npos);
  CHECK_FALSE(refused([](CompiledRules& rs) { rs.nodes[2].tests.push_back(JoinTest{Slot{0, 40}, 0}); }).empty());
  CHECK_FALSE(refused([](CompiledRules& rs) { rs.exprs.push_back(Expr{ExprOp::Add, Value::integer(0), {}, ExprId(5000), ExprId(0)}); rs.rules[0].adds[0].fields[0] = ExprId::from_index(rs.exprs.size() - 1); }).empty());
  CHECK_FALSE(refused([](CompiledRules& rs) { rs.rules[0].deletes.push_back(3); }).empty());  // the `not` level (the delay lookup is level 2)
  CHECK_FALSE(refused([](CompiledRules& rs) { rs.init.push_back({Value::symbol(SymbolId(100000))}); }).empty());
  CHECK_FALSE(refused([](CompiledRules& rs) { rs.nodes[1].children.push_back(fas::NodeId(1)); }).empty());
  CHECK_FALSE(refused([](CompiledRules& rs) { rs.rules[0].terminal = fas::NodeId(1); }).empty());
}
