// fasc serve RULES...: the scheduler as a process in a host's control loop, JSON lines on stdin
// and stdout (docs/serve.md).
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>


#include "command.h"
#include "detail/search.h"
#include "option_checks.h"
#include "fas/version.h"
#include "rule_set_input.h"
#include "serve_protocol.h"

namespace fas::cli {

namespace {

struct ServeArgs {
  RuleSetInputs in;
  std::string completion = "timed";
  ServeLimits limits;
};

// One line of stdin, without its newline; false at the end of input. A line longer than `limit`
// is read to its end and kept cut at limit + 1 bytes, which the protocol refuses.
bool read_line(std::FILE* in, std::string& line, std::size_t limit) {
  line.clear();
  int c;
  bool any = false;
  while ((c = std::getc(in)) != EOF) {
    any = true;
    if (c == '\n') return true;
    if (line.size() <= limit) line += static_cast<char>(c);
  }
  return any;
}

}  // namespace

Command add_serve(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ServeArgs>();
  CLI::App* sub = app.add_subcommand("serve", "run a session for a host: JSON lines on stdin and stdout (docs/serve.md)");
  args->in.add_options(*sub, "the .fas files (with their imports), or one compiled .fasb or native module (.so)");
  sub->add_option("--completion", args->completion,
                  "timed (default): an operation's adds come at its planned end; reported: when the host says it finished")
      ->check(CLI::IsMember({"timed", "reported"}))
      ->type_name("MODE");
  sub->add_option("--max-nodes", args->limits.max_nodes, "the most nodes any request's search may expand (default: as it asks)")
      ->check(integer_in(1, UINT64_MAX))
      ->type_name("N");
  sub->add_option("--max-tt-mb", args->limits.max_tt_mb, "the largest transposition table a request may ask for, MiB (default 256)")
      ->check(integer_in(0, kMaxTranspositionMb))
      ->type_name("MB");
  return {sub, [args, &global] {
            int status = kExitOk;
            auto rs = load_rule_set_input(args->in, global, status);
            if (!rs) return status;
            SessionOptions options;
            options.completion = args->completion == "reported" ? Completion::Reported : Completion::Timed;
            // A host that stops reading ends the session with exit 8 (a write error), not a signal.
            std::signal(SIGPIPE, SIG_IGN);
            ServeProtocol protocol(RuleSet(rs, std::string("fasc ") + kVersion), options, args->limits);
            std::cout << protocol.hello() << std::endl;
            if (!std::cout) return kExitOutput;
            std::string line;
            std::size_t n = 0;
            while (read_line(stdin, line, kMaxServeLine)) {
              if (!line.empty() && line.back() == '\r') line.pop_back();
              std::cout << protocol.handle(line, ++n) << std::endl;
              if (!std::cout) return kExitOutput;
            }
            return kExitOk;
          }};
}

}  // namespace fas::cli
