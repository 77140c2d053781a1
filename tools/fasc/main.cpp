// fasc: the rule compiler and engine for flexible assembly systems.
#include <cstdio>
#include <cstdlib>
#include <new>
#include <filesystem>
#include <iostream>

#include "command.h"
#include "huge_pages.h"
#include "option_checks.h"
#include "diag/render.h"
#include "fas/version.h"

#ifndef FASC_STDLIB_DIR
#define FASC_STDLIB_DIR ""
#endif

namespace fas::cli {

LoadOptions GlobalOptions::load_options() const {
  LoadOptions o;
  o.stdlib_dirs = stdlib_dirs;
  o.max_source_bytes = max_input;
  if (const char* env = std::getenv("FASC_STDLIB"); env && *env) o.stdlib_dirs.emplace_back(env);
  // Installed next to the binary (prefix/share/fasc/stdlib), else the source tree it was built from.
  std::error_code ec;
  auto exe = std::filesystem::canonical("/proc/self/exe", ec);
  if (!ec) o.stdlib_dirs.push_back((exe.parent_path().parent_path() / "share/fasc/stdlib").string());
  if (*FASC_STDLIB_DIR) o.stdlib_dirs.emplace_back(FASC_STDLIB_DIR);
  return o;
}

int report(const Diagnostics& diags, const SourceManager& sources, const GlobalOptions& global) {
  std::cerr << render_all(diags, sources, global.error_limit);
  return diags.has_errors() ? kExitInputError : kExitOk;
}

// A command's output reached stdout whole, or the status says it did not (`> /dev/full`).
int finish(int status) {
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "fasc: error: cannot write the output to stdout\n";
    return status == kExitOk ? kExitOutput : status;
  }
  return status;
}

}  // namespace fas::cli

int main(int argc, char** argv) {
  using namespace fas::cli;
  use_huge_pages(argc, argv);
  CLI::App app{"fasc: a rule language and engine for scheduling flexible assembly systems"};
  app.set_version_flag("--version", std::string("fasc ") + fas::kVersion);
  app.require_subcommand(1);
  app.fallthrough();
  GlobalOptions global;
  // The global options that take a value: huge_pages.cpp's subcommand_of skips them too.
  app.add_option("--stdlib", global.stdlib_dirs,
                 "a folder of stdlib modules, searched before the built-in one (repeatable)")
      ->type_name("DIR")
      ->allow_extra_args(false);  // one DIR each time: `check --stdlib DIR FILE` keeps FILE
  app.add_option("--max-input", global.max_input, "the largest source file read (bytes, or 64k, 16M, 1G; default 256M)")
      ->transform(CLI::AsSizeValue(false))
      ->type_name("SIZE");
  app.add_option("--error-limit", global.error_limit, "print at most this many errors (0: all; default 50)")
      ->check(integer_in(0, INT32_MAX))
      ->type_name("N");

  std::vector<Command> commands{add_check(app, global), add_compile(app, global), add_run(app, global), add_graph(app, global),
                                add_simulate(app, global), add_serve(app, global), add_explain(app, global), add_replay(app, global), add_fmt(app, global)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    for (const Command& c : commands)
      if (c.app->parsed()) return finish(c.run());
  } catch (const std::bad_alloc&) {
    // Whatever ran out (a transposition table, a network's memories, ulimit -v): nothing half
    // written stays behind, since every file is written whole or not at all.
    std::cout.flush();
    std::cerr << "fasc: out of memory (exit " << kExitOutOfMemory << "); a smaller --tt-mb or input may fit\n";
    return kExitOutOfMemory;
  }
  return kExitUsage;
}
