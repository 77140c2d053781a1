// `fasc serve`'s protocol (docs/serve.md): one JSON object a line in, one a line out, on one
// Session. A line that cannot be done gets an error reply naming the line and the problem, and
// changes nothing; the session goes on.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fas/session.h"

namespace fas::cli {

inline constexpr int kServeProtocol = 1;
// The longest request line read (longer ones are refused whole).
inline constexpr std::size_t kMaxServeLine = std::size_t{1} << 20;

// What any one request may spend (`fasc serve --max-nodes`, `--max-tt-mb`): a controller's
// guard against a request that would search for hours or take the machine's memory.
struct ServeLimits {
  std::uint64_t max_nodes = 0;  // per search; 0: as the request says
  std::size_t max_tt_mb = 256;  // per search's transposition table
};

class ServeProtocol {
 public:
  ServeProtocol(RuleSet rules, SessionOptions options, ServeLimits limits = {});
  // The first line fasc writes: protocol and compiler versions, the rule set.
  [[nodiscard]] std::string hello() const;
  // The reply to request line `line_no` (1-based: the hello is not counted), without newline.
  // A line longer than kMaxServeLine is refused (the reader may pass it cut at kMaxServeLine + 1).
  std::string handle(std::string_view line, std::size_t line_no);

 private:
  Session session_;
  std::vector<Firing> fired_;  // what the callback saw during the request being handled
  Completion completion_;
  ServeLimits limits_;
};

}  // namespace fas::cli
