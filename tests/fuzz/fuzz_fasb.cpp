// libFuzzer target: the .fasb loader on any bytes. With the first byte odd, the checksum is
// recomputed over the rest, so that mutations get past it to the validator (every count, id
// and reference); with it even, the bytes are loaded as they are. A rule set that loads is run
// a few chain steps: what the validator lets through must be safe to run.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "detail/artifact.h"
#include "engine/chain_session.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  if ((data[0] & 1) && bytes.size() >= 8) {
    bytes.resize(bytes.size() - 8);
    std::uint64_t h = fas::fnv1a(bytes);
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<char>((h >> (8 * i)) & 0xFF));
  }
  try {
    auto rs = std::make_shared<const fas::CompiledRules>(fas::load_rule_set(bytes));
    fas::ChainSession s(rs);
    for (int i = 0; i < 16 && s.step(); ++i) {
    }
  } catch (const fas::ArtifactError&) {
  } catch (const fas::RunError&) {
  }
  return 0;
}
