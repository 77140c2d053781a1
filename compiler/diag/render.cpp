#include "diag/render.h"

#include <fmt/format.h>

namespace fas {

namespace {

std::string_view severity_word(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

bool is_continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

// The source line with tabs as single spaces, and a caret line under [col, col+len).
void append_excerpt(std::string& out, const SourceFile& file, const Loc& loc) {
  std::string_view line = file.line_text(loc.line);
  std::string shown;
  std::string marks;
  std::uint32_t cp = 0;  // code point index, 0-based
  std::uint32_t first = loc.col - 1;
  std::uint32_t last = first + std::max<std::uint32_t>(loc.len, 1);
  for (char ch : line) {
    unsigned char c = static_cast<unsigned char>(ch);
    shown += ch == '\t' ? ' ' : ch;
    if (is_continuation(c)) continue;
    if (cp < first) marks += ' ';
    else if (cp < last) marks += cp == first ? '^' : '~';
    ++cp;
  }
  if (cp <= first) marks.append(first - std::min(cp, first), ' ') += '^';  // at end of line
  std::string gutter = fmt::format("{:>5}", loc.line);
  out += fmt::format("{} | {}\n{} | {}\n", gutter, shown, std::string(gutter.size(), ' '), marks);
}

void append_message(std::string& out, const SourceManager& sources, const Loc& loc,
                    std::string_view file, Severity sev, std::string_view message,
                    std::string_view kind) {
  if (loc.valid()) {
    const SourceFile& f = sources.get(loc.file);
    out += fmt::format("{}:{}:{}: {}: {}", f.path, loc.line, loc.col, severity_word(sev), message);
  } else if (!file.empty()) {
    out += fmt::format("{}: {}: {}", file, severity_word(sev), message);
  } else if (sev == Severity::Note) {
    out += fmt::format("note: {}", message);
  } else {
    out += fmt::format("fasc: {}: {}", severity_word(sev), message);
  }
  if (!kind.empty()) out += fmt::format(" [{}]", kind);
  out += '\n';
  if (loc.valid()) append_excerpt(out, sources.get(loc.file), loc);
}

}  // namespace

std::string render(const Diagnostic& d, const SourceManager& sources) {
  std::string out;
  append_message(out, sources, d.loc, d.file, d.severity, d.message, info(d.kind).name);
  for (const Note& n : d.notes) append_message(out, sources, n.loc, {}, Severity::Note, n.message, {});
  return out;
}

std::string render_all(const Diagnostics& diags, const SourceManager& sources) {
  std::string out;
  for (const Diagnostic& d : diags.sorted()) out += render(d, sources);
  int e = diags.error_count(), w = diags.warning_count();
  if (e || w) {
    std::string count;
    if (e) count += fmt::format("{} error{}", e, e == 1 ? "" : "s");
    if (e && w) count += ", ";
    if (w) count += fmt::format("{} warning{}", w, w == 1 ? "" : "s");
    out += count + '\n';
  }
  return out;
}

}  // namespace fas
