// Memory under churn, through the internal chain session (the matcher without the public
// API's conversions): a host that loads a compiled rule set and asserts and retracts the same
// facts over and over, as a cell controller does with sensor facts. Each cycle asserts a batch
// of facts that join with the initial ones (making tokens, activations and a `not` match), then
// retracts the batch.
// Prints one JSON line: cycles, seconds, peak resident memory (VmHWM) and the resident
// memory at the end, both in KiB. bench/run compares 10 thousand cycles with 10 million.
//
//   fasc_churn RULES.fasb CYCLES
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "detail/artifact.h"
#include "engine/chain_session.h"

namespace {

// A field of /proc/self/status in KiB: VmHWM (the peak resident memory) or VmRSS (now).
// getrusage's ru_maxrss would not do: after exec it keeps the peak of the process that forked.
long status_kib(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(field + ":", 0) == 0) return std::atol(line.c_str() + field.size() + 1);
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fasc_churn RULES.fasb CYCLES\n");
    return 2;
  }
  long long cycles = std::atoll(argv[2]);
  try {
    auto rules = std::make_shared<const fas::CompiledRules>(fas::load_rule_set_file(argv[1]));
    fas::ChainSession session(rules);
    // The cell's facts (examples/cell-throughput): parts parked at robot 1's sites, which the
    // mounting rules join with the robot's other parts.
    auto sym = [&](const char* s) {
      auto id = rules->symbols.find(s);
      if (!id.valid()) throw std::runtime_error(std::string("the rule set has no symbol ") + s);
      return fas::Value::symbol(id);
    };
    std::vector<std::vector<fas::Value>> batch = {
        {sym("site"), fas::Value::integer(1), fas::Value::integer(900), sym("base"), fas::Value::integer(9001)},
        {sym("site"), fas::Value::integer(1), fas::Value::integer(901), sym("cylinder"), fas::Value::integer(9002)},
        {sym("site"), fas::Value::integer(1), fas::Value::integer(902), sym("piston"), fas::Value::integer(9003)},
        {sym("site"), fas::Value::integer(1), fas::Value::integer(903), sym("cap"), fas::Value::integer(9004)},
        {sym("fault"), fas::Value::integer(1)},
    };
    std::vector<fas::FactId> ids(batch.size());
    auto t0 = std::chrono::steady_clock::now();
    for (long long c = 0; c < cycles; ++c) {
      for (std::size_t i = 0; i < batch.size(); ++i) ids[i] = session.assert_fact(batch[i]).id;
      for (std::size_t i = 0; i < batch.size(); ++i) session.retract_fact(ids[i]);
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("{\"cycles\": %lld, \"seconds\": %.3f, \"peak_kib\": %ld, \"resident_kib\": %ld, "
                "\"facts\": %zu, \"activations\": %zu}\n",
                cycles, seconds, status_kib("VmHWM"), status_kib("VmRSS"), session.facts().size(),
                session.agenda().size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fasc_churn: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
