// Every diagnostic kind has its failing golden case, and the case gives exactly that one
// diagnostic (DESIGN.md habit 7).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <set>
#include <sstream>

#include "diag/diagnostic.h"

namespace fs = std::filesystem;

namespace {
std::string stem_of(std::string_view kind) {
  std::string s(kind);
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

// The kinds of the diagnostic lines (`...: error: ... [kind]`) of a golden output.
std::vector<std::string> diagnostic_kinds(const std::string& text) {
  std::vector<std::string> kinds;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    bool diag = line.find(": error: ") != std::string_view::npos ||
                line.find(": warning: ") != std::string_view::npos;
    std::size_t open = line.rfind(" [");
    if (diag && open != std::string_view::npos && line.ends_with("]"))
      kinds.emplace_back(line.substr(open + 2, line.size() - open - 3));
    begin = end + 1;
  }
  return kinds;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("every diagnostic kind has a golden case giving exactly that diagnostic") {
  fs::path dir = fs::path(FASC_GOLDEN_DIR) / "diagnostics";
  std::set<std::string> names;
  for (const auto& k : fas::all_diag_kinds()) {
    CAPTURE(k.name);
    CHECK(names.insert(std::string(k.name)).second);  // names are unique
    std::string stem = std::string(k.severity == fas::Severity::Warning ? "warn_" : "fail_") + stem_of(k.name);
    fs::path out = dir / (stem + ".out");
    REQUIRE_MESSAGE(fs::exists(out), "missing golden case " << out.string());
    std::string text = read(out);
    std::vector<std::string> kinds = diagnostic_kinds(text);
    REQUIRE(kinds.size() == 1);
    CHECK(kinds[0] == k.name);
    CHECK(text.find(k.severity == fas::Severity::Error ? "[exit 1]" : "[exit 0]") != std::string::npos);
  }
}

TEST_CASE("every golden diagnostic case names a kind that exists") {
  std::set<std::string> stems;
  for (const auto& k : fas::all_diag_kinds())
    stems.insert(stem_of(k.name));
  for (const auto& e : fs::directory_iterator(fs::path(FASC_GOLDEN_DIR) / "diagnostics")) {
    if (e.path().extension() != ".out") continue;
    std::string stem = e.path().stem().string();
    CAPTURE(stem);
    CHECK(stems.count(stem.substr(stem.find('_') + 1)) == 1);
  }
}

TEST_CASE("docs/diagnostics.md names every kind") {
  std::string doc = read(fs::path(FASC_SOURCE_DIR) / "docs" / "diagnostics.md");
  for (const auto& k : fas::all_diag_kinds()) {
    CAPTURE(k.name);
    CHECK(doc.find("| `" + std::string(k.name) + "` |") != std::string::npos);
  }
}
