// fasc fmt's layout on every shipped .fas and .aog file (examples, stdlib, the golden cases):
// formatting twice gives what formatting once gives, the tokens (comments included) stay the
// same, and the result still parses. Plus the layout's rules on small cases.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <doctest/doctest.h>

#include "format/format.h"
#include "parse/parse.h"
#include "source/source_manager.h"

using namespace fas;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool parses(const std::string& text, SourceKind kind) {
  SourceManager sources;
  Diagnostics diags;
  SourceId id = sources.add("x", text, false);
  if (kind == SourceKind::Fas) (void)parse_fas_with_grammar(sources, id, diags);
  else (void)parse_aog(sources, id, diags);
  return !diags.has_errors();
}

}  // namespace

TEST_CASE("every shipped file formats to a fixed point with the same tokens, and still parses") {
  int formatted = 0, changed = 0;
  for (const char* dir : {"examples", "stdlib", "tests/golden", "bench"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(FASC_SOURCE_DIR) / dir)) {
      std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".fas" && ext != ".aog")) continue;
      SourceKind kind = ext == ".fas" ? SourceKind::Fas : SourceKind::Aog;
      std::string text = read(e.path());
      if (text.size() > (std::size_t{4} << 20) || !parses(text, kind)) continue;  // the failing golden cases
      INFO(e.path().string());
      std::string once = format_source(text, kind);
      CHECK(same_tokens(text, once, kind));
      CHECK(format_source(once, kind) == once);
      CHECK(parses(once, kind));
      ++formatted;
      changed += once != text;
    }
  }
  CHECK(formatted > 40);
  MESSAGE(formatted << " files formatted, " << changed << " changed");
}

TEST_CASE("the layout: declarations and sections start lines, one-line blocks stay, comments stay put") {
  std::string in =
      "import \"cell\";   // the states\n"
      "states {(A ?x:int)   (B ?y)}\n\n\n"
      "rule r {pre (A ?x) ?x>0 // needs an A\n"
      "  delete (A ?x) add (B ( ?x + 1 )) delay   uniform( 1 ,3 )\n"
      "      priority -2 }\n"
      "// the goal\n"
      "goal (B ?_)\n";
  std::string want =
      "import \"cell\";  // the states\n"
      "states { (A ?x:int) (B ?y) }\n"
      "\n"
      "rule r {\n"
      "  pre (A ?x) ?x > 0  // needs an A\n"
      "  delete (A ?x)\n"
      "  add (B (?x + 1))\n"
      "  delay uniform(1, 3)\n"
      "  priority -2\n"
      "}\n"
      "// the goal\n"
      "goal (B ?_)\n";
  CHECK(format_source(in, SourceKind::Fas) == want);
  CHECK(format_source(want, SourceKind::Fas) == want);
}

TEST_CASE("a sign stays glued, a subtraction keeps its spaces, a negative number stays one token") {
  std::string in = "init { (A -1) (B 2) }\nrule r { pre (B ?k) delete (B ?k) add (B ?k - 1) (C (- ?k)) delay 1 }\n";
  std::string out = format_source(in, SourceKind::Fas);
  CHECK(same_tokens(in, out, SourceKind::Fas));
  CHECK(out.find("(A -1)") != std::string::npos);
  CHECK(out.find("(B ?k - 1)") != std::string::npos);
  CHECK(out.find("(C (-?k))") != std::string::npos);
}

TEST_CASE("graphs: each statement on its line, the keywords as names left alone") {
  std::string in = "graph G { parts { time op } op o1 join G <- time op weight 2 time 1.5; }\n";
  std::string want =
      "graph G {\n"
      "  parts { time op }\n"
      "  op o1 join G <- time op weight 2 time 1.5;\n"
      "}\n";
  // Written on one line, the graph's block stays on one line; split, it takes the layout above.
  CHECK(format_source(in, SourceKind::Aog) == in);
  std::string split = "graph G {\n parts { time op } op o1 join G <- time op weight 2 time 1.5; }\n";
  CHECK(format_source(split, SourceKind::Aog) == want);
}
