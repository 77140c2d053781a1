#include "load/load.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "detail/artifact.h"  // fnv1a
#include "parse/parse.h"

namespace fas {

namespace fs = std::filesystem;

std::uint64_t file_hash(std::string_view bytes) { return fnv1a(bytes); }

std::optional<std::string> read_file(const std::filesystem::path& path, std::size_t limit, std::uintmax_t& too_large) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > limit) {
    too_large = size;
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  // Read into a string of the file's size when it is known (a 30 MB data file, read once and
  // not copied); a file whose size is not known ahead (a pipe) is read to its end.
  std::string text;
  if (!ec) {
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (in.bad()) return std::nullopt;
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (in.peek() == std::char_traits<char>::eof()) return text;
    in.clear();
  }
  std::ostringstream rest;
  rest << in.rdbuf();
  if (in.bad()) return std::nullopt;
  text += rest.str();
  if (text.size() > limit) {
    too_large = text.size();
    return std::nullopt;
  }
  return text;
}

namespace {

bool is_bare_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

class Loader {
 public:
  Loader(const LoadOptions& options, SourceManager& sources, Diagnostics& diags)
      : options_(options), sources_(sources), diags_(diags) {}

  void input(const std::string& arg, bool facts_only) {
    fs::path shown = fs::path(arg).lexically_normal();
    if (facts_only && shown.extension() != ".fas") {
      diags_.report_file(DiagKind::NotFacts, shown.string(), "a --facts file is a .fas file of init blocks");
      return;
    }
    facts_only_ = facts_only;
    visit(shown.string(), shown, false, std::nullopt);
    facts_only_ = false;
  }

  ast::Program take() { return std::move(program_); }

 private:
  enum class State { Loading, Done };

  struct Target {
    std::string shown;
    fs::path path;
    bool stdlib = false;
  };

  std::optional<Target> resolve(const SourceFile& from, const ast::Import& imp) {
    if (!options_.graph_override.empty() && imp.path.ends_with(".aog")) {
      fs::path p = fs::path(options_.graph_override).lexically_normal();
      return Target{p.string(), p, false};
    }
    if (is_bare_name(imp.path)) {
      for (const std::string& dir : options_.stdlib_dirs) {
        fs::path p = fs::path(dir) / (imp.path + ".fas");
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) return Target{"<stdlib>/" + imp.path + ".fas", p, true};
        if (options_.read) options_.read->absent.push_back(p.string());
      }
      diags_.report(DiagKind::ImportNotFound, imp.loc,
                    fmt::format("no stdlib module named '{}' (a file is imported by its path, "
                                "with its .fas or .aog ending)", imp.path));
      return std::nullopt;
    }
    // A path is relative to the importing file; a stdlib module's own imports stay in the stdlib.
    fs::path base = from.from_stdlib ? fs::path(stdlib_path_of(from)) : fs::path(from.path);
    fs::path p = fs::path(imp.path).is_absolute() ? fs::path(imp.path)
                                                  : (base.parent_path() / imp.path).lexically_normal();
    std::string shown = from.from_stdlib ? "<stdlib>/" + p.filename().string() : p.string();
    return Target{shown, p, from.from_stdlib};
  }

  std::string stdlib_path_of(const SourceFile& f) {
    auto it = real_paths_.find(f.path);
    return it == real_paths_.end() ? f.path : it->second;
  }

  void visit(const std::string& shown, const fs::path& path, bool stdlib,
             std::optional<Loc> from) {
    std::error_code ec;
    fs::path key = fs::weakly_canonical(path, ec);
    if (ec) key = path;
    if (auto it = state_.find(key); it != state_.end()) {
      if (it->second == State::Loading && from) {
        // The chain runs from the first import of `shown` on the stack to this one.
        std::size_t first = 0;
        while (first < stack_.size() && stack_[first].first != shown) ++first;
        std::string chain;
        for (std::size_t i = first; i < stack_.size(); ++i) chain += stack_[i].first + " -> ";
        Diagnostic& d = diags_.report(DiagKind::ImportCycle, *from,
                                      fmt::format("import cycle: {}{}", chain, shown));
        for (std::size_t i = first; i + 1 < stack_.size(); ++i)
          d.notes.push_back({stack_[i].second, fmt::format("'{}' imports '{}' here", stack_[i].first,
                                                           stack_[i + 1].first)});
      }
      return;
    }

    std::string ext = path.extension().string();
    if (ext != ".fas" && ext != ".aog") {
      if (from)
        diags_.report(DiagKind::UnknownFileKind, *from,
                      fmt::format("cannot import '{}': only .fas and .aog files can be imported", shown));
      else
        diags_.report_file(DiagKind::UnknownFileKind, shown,
                           "not a .fas rule file or an .aog graph file");
      return;
    }
    std::uintmax_t too_large = 0;
    std::optional<std::string> text = read_file(path, options_.max_source_bytes, too_large);
    if (too_large) {
      std::string why = fmt::format("'{}' has {} bytes: a source file may have at most {} bytes (--max-input)", shown,
                                    too_large, options_.max_source_bytes);
      if (from) diags_.report(DiagKind::InputTooLarge, *from, why);
      else diags_.report_file(DiagKind::InputTooLarge, shown, why);
      return;
    }
    if (!text) {
      if (from)
        diags_.report(DiagKind::ImportNotFound, *from, fmt::format("cannot read '{}'", shown));
      else
        diags_.report_file(DiagKind::FileNotFound, shown, "cannot read this file");
      return;
    }

    if (options_.read) options_.read->read.push_back({path.string(), text->size(), file_hash(*text)});
    SourceId id = sources_.add(shown, std::move(*text), stdlib);
    if (stdlib) real_paths_[shown] = path.string();
    state_[key] = State::Loading;
    ast::Module module{id, {}};
    if (ext == ".aog") {
      module.content = parse_aog(sources_, id, diags_);
    } else {
      ast::FasFile file = parse_fas(sources_, id, diags_);
      if (facts_only_ && !from) refuse_non_facts(file);
      for (const ast::Import& imp : file.imports) {
        auto target = resolve(sources_.get(id), imp);
        if (!target) continue;
        stack_.emplace_back(shown, imp.loc);
        visit(target->shown, target->path, target->stdlib, imp.loc);
        stack_.pop_back();
      }
      module.content = std::move(file);
    }
    state_[key] = State::Done;
    program_.modules.push_back(std::move(module));
  }

  // A --facts file gives instance facts; a declaration in it would change the rule set, which
  // a compiled rule set cannot take and a source one should not take from a data file.
  void refuse_non_facts(const ast::FasFile& f) {
    std::optional<std::pair<Loc, const char*>> first;
    auto see = [&](Loc loc, const char* what) {
      if (!first || std::pair(loc.line, loc.col) < std::pair(first->first.line, first->first.col)) first = {loc, what};
    };
    for (const auto& x : f.imports) see(x.loc, "an import");
    for (const auto& x : f.shapes) see(x.loc, "a state declaration");
    for (const auto& x : f.rules) see(x.loc, "a rule");
    for (const auto& x : f.goals) see(x.loc, "a goal");
    for (const auto& x : f.priorities) see(x.loc, "a priorities declaration");
    for (const auto& x : f.heuristics) see(x.loc, "a heuristic");
    if (first)
      diags_.report(DiagKind::NotFacts, first->first,
                    fmt::format("a --facts file holds init blocks only, and this is {}: put it in a rule file", first->second));
  }

  const LoadOptions& options_;
  bool facts_only_ = false;
  SourceManager& sources_;
  Diagnostics& diags_;
  ast::Program program_;
  std::map<fs::path, State> state_;
  std::map<std::string, std::string> real_paths_;
  std::vector<std::pair<std::string, Loc>> stack_;  // (file, the import in it being followed)
};

}  // namespace

ast::Program load(std::span<const std::string> inputs, const LoadOptions& options,
                  SourceManager& sources, Diagnostics& diags) {
  Loader loader(options, sources, diags);
  std::size_t facts_from = inputs.size() - std::min(inputs.size(), options.facts_inputs);
  for (std::size_t i = 0; i < inputs.size(); ++i) loader.input(inputs[i], i >= facts_from);
  return loader.take();
}

}  // namespace fas
