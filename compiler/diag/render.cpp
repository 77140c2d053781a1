#include "diag/render.h"


#include <fmt/format.h>

#include "detail/utf8.h"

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

// The source line and a caret line under [col, col+len), each code point one column: a tab
// prints as a space, a control byte or a byte that is not UTF-8 as '?', so that nothing raw
// reaches the terminal. A line longer than kWidth code points is cut to a window around the
// caret, marked with "...". One pass to count, one over the window: nothing per code point is
// kept (a file of 10,000 errors on one long line renders in linear time per error).
constexpr std::uint32_t kWidth = 120, kBefore = 40;
void append_excerpt(std::string& out, const SourceFile& file, const Loc& loc) {
  std::string_view line = file.line_text(loc.line);
  auto step = [&](std::size_t i) { return std::max<std::size_t>(1, utf8_sequence_length(line, i)); };
  std::uint32_t n = 0;
  for (std::size_t i = 0; i < line.size(); i += step(i)) ++n;
  std::uint32_t first = loc.col - 1;
  std::uint32_t last = first + std::max<std::uint32_t>(loc.len, 1);
  std::uint32_t from = 0, to = n;
  if (n > kWidth) {
    from = first > kBefore ? std::min(first - kBefore, n - kWidth) : 0;
    to = std::min(n, from + kWidth);
  }
  std::string shown = from > 0 ? "..." : "", marks(shown.size(), ' ');
  std::uint32_t cp = 0;
  for (std::size_t i = 0, len = 0; i < line.size() && cp < to; i += std::max<std::size_t>(1, len), ++cp) {
    len = utf8_sequence_length(line, i);
    if (cp < from) continue;
    auto c = static_cast<unsigned char>(line[i]);
    if (c == '\t') shown += ' ';
    else if (len == 0 || (len == 1 && (c < 0x20 || c == 0x7F))) shown += '?';
    else shown += line.substr(i, len);
    if (cp < first) marks += ' ';
    else if (cp < last) marks += cp == first ? '^' : '~';
  }
  if (to < n) shown += "...";
  if (to <= first) marks.append(first - std::min(to, first), ' ') += '^';  // at end of line
  std::string gutter = fmt::format("{:>5}", loc.line);
  out += fmt::format("{} | {}\n{} | {}\n", gutter, shown, std::string(gutter.size(), ' '), marks);
}

// A message as printed: control bytes escaped (a NUL in a quoted token would end the line).
std::string printable(std::string_view message) {
  std::string out;
  for (char ch : message) {
    auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7F) out += fmt::format("\\x{:02x}", c);
    else out += ch;
  }
  return out;
}

void append_message(std::string& out, const SourceManager& sources, const Loc& loc,
                    std::string_view file, Severity sev, std::string_view message,
                    std::string_view kind) {
  if (loc.valid()) {
    const SourceFile& f = sources.get(loc.file);
    out += fmt::format("{}:{}:{}: {}: {}", f.path, loc.line, loc.col, severity_word(sev), printable(message));
  } else if (!file.empty()) {
    out += fmt::format("{}: {}: {}", file, severity_word(sev), printable(message));
  } else if (sev == Severity::Note) {
    out += fmt::format("note: {}", printable(message));
  } else {
    out += fmt::format("fasc: {}: {}", severity_word(sev), printable(message));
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

std::string render_all(const Diagnostics& diags, const SourceManager& sources, int error_limit) {
  std::string out;
  int shown = 0;
  for (const Diagnostic& d : diags.sorted()) {
    if (error_limit > 0 && d.severity == Severity::Error && shown == error_limit) {
      out += fmt::format("fasc: note: {} more errors not shown (--error-limit {})\n", diags.error_count() - shown,
                         error_limit);
      break;
    }
    shown += d.severity == Severity::Error;
    out += render(d, sources);
  }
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
