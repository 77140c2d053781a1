#include <doctest/doctest.h>

#include "diag/render.h"

using namespace fas;

TEST_CASE("a diagnostic prints file:line:col, the message, its kind, the line and a caret") {
  SourceManager sources;
  SourceId id = sources.add("cell.fas", "states {\n  (Robot ?r Ready)\n}\n");
  Diagnostics diags;
  diags.report(DiagKind::UnusedState, Loc{id, 2, 3, 16}, "unused");
  CHECK(render_all(diags, sources) ==
        "cell.fas:2:3: warning: unused [unused-state]\n"
        "    2 |   (Robot ?r Ready)\n"
        "      |   ^" + std::string(15, '~') + "\n"
        "1 warning\n");
}

TEST_CASE("carets count code points, so a line with UTF-8 before the mark still lines up") {
  SourceManager sources;
  SourceId id = sources.add("u.fas", "// é\n(Größe ?x)\n");
  Diagnostics diags;
  diags.report(DiagKind::NoMatchingState, Loc{id, 2, 8, 2}, "m");
  std::string out = render_all(diags, sources);
  CHECK(out.find("    2 | (Größe ?x)\n      |        ^~\n") != std::string::npos);
}

TEST_CASE("diagnostics are sorted by file and position, and counted") {
  SourceManager sources;
  SourceId a = sources.add("a.fas", "x\ny\n");
  Diagnostics diags;
  diags.report(DiagKind::SyntaxError, Loc{a, 2, 1, 1}, "second");
  diags.report(DiagKind::SyntaxError, Loc{a, 1, 1, 1}, "first");
  diags.report_file(DiagKind::FileNotFound, "b.fas", "cannot read this file");
  auto sorted = diags.sorted();
  REQUIRE(sorted.size() == 3);
  CHECK(sorted[0].message == "cannot read this file");  // a whole-file diagnostic comes first
  CHECK(sorted[1].message == "first");
  CHECK(sorted[2].message == "second");
  CHECK(diags.error_count() == 3);
  CHECK(render_all(diags, sources).ends_with("3 errors\n"));
}

TEST_CASE("a caret at the end of a line points just past its last character") {
  SourceManager sources;
  SourceId id = sources.add("e.fas", "rule r {");
  Diagnostics diags;
  diags.report(DiagKind::SyntaxError, Loc{id, 1, 9, 1}, "unexpected end of file");
  CHECK(render_all(diags, sources).find("    1 | rule r {\n      |         ^\n") != std::string::npos);
}
