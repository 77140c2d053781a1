// fasc fmt FILE...: rewrites .fas and .aog files in the canonical layout (compiler/format),
// comments kept; --check only says which files would change (exit 1), --stdout prints the result
// (for an editor's format-on-save). A file that does not parse is reported and left as it is.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.h"
#include "format/format.h"
#include "output_file.h"
#include "parse/parse.h"
#include "rule_set_input.h"
#include "source/source_manager.h"

namespace fas::cli {

namespace {

struct FmtArgs {
  std::vector<std::string> files;
  bool check = false;
  bool to_stdout = false;
};

int run_fmt(const FmtArgs& a, const GlobalOptions& global) {
  int status = kExitOk;
  for (const std::string& path : a.files) {
    bool fas = path.ends_with(".fas"), aog = path.ends_with(".aog");
    if (!fas && !aog) {
      std::cerr << fmt::format("{}: error: not a .fas rule file or an .aog graph file\n", path);
      status = kExitInputError;
      continue;
    }
    std::optional<std::string> text = read_input_file(path, global);
    if (!text) {
      status = kExitInputError;
      continue;
    }
    // Only a file that parses is formatted: its tokens are then known to be the language's.
    SourceManager sources;
    Diagnostics diags;
    SourceId id = sources.add(path, *text, false);
    if (fas) (void)parse_fas_with_grammar(sources, id, diags);
    else (void)parse_aog(sources, id, diags);
    if (diags.has_errors()) {
      report(diags, sources, global);
      status = kExitInputError;
      continue;
    }
    SourceKind kind = fas ? SourceKind::Fas : SourceKind::Aog;
    std::string out = format_source(*text, kind);
    if (!same_tokens(*text, out, kind)) {  // never write a file whose tokens would change
      std::cerr << fmt::format("{}: error: the formatter would change its tokens (a fasc bug; the file is left as it is)\n", path);
      status = kExitInputError;
      continue;
    }
    if (a.to_stdout) {
      std::cout << out;
      continue;
    }
    if (out == *text) continue;
    if (a.check) {
      std::cout << fmt::format("{}: not formatted\n", path);
      if (status == kExitOk) status = kExitInputError;
      continue;
    }
    if (std::string err = write_file_atomically(path, out); !err.empty()) {
      std::cerr << "fasc: error: " << err << "\n";
      return kExitOutput;
    }
    std::cout << fmt::format("formatted {}\n", path);
  }
  return status;
}

}  // namespace

Command add_fmt(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<FmtArgs>();
  CLI::App* sub = app.add_subcommand("fmt", "rewrite .fas and .aog files in the canonical layout, comments kept");
  sub->add_option("files", args->files, "the .fas and .aog files (each alone: imports are not followed)")->required()->type_name("FILE");
  auto* check = sub->add_flag("--check", args->check, "change nothing; list the files that would change and exit 1 if any would");
  sub->add_flag("--stdout", args->to_stdout, "print the formatted text instead of rewriting the files")->excludes(check);
  return {sub, [args, &global] { return run_fmt(*args, global); }};
}

}  // namespace fas::cli
