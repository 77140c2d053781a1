#include "source/source_manager.h"

#include <cstring>

namespace fas {

std::string_view SourceFile::line_text(std::uint32_t line) const {
  if (line == 0 || line > line_starts.size()) return {};
  std::size_t begin = line_starts[line - 1];
  std::size_t end = line < line_starts.size() ? line_starts[line] : text.size();
  std::string_view s(text.data() + begin, end - begin);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

SourceId SourceManager::add(std::string path, std::string text, bool from_stdlib) {
  SourceFile f;
  f.path = std::move(path);
  f.text = std::move(text);
  f.from_stdlib = from_stdlib;
  f.line_starts.push_back(0);
  const char* begin = f.text.data();
  const char* end = begin + f.text.size();
  for (const char* p = begin; (p = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p))));) {
    if (++p == end) break;
    f.line_starts.push_back(static_cast<std::uint32_t>(p - begin));
  }
  files_.push_back(std::move(f));
  return SourceId::from_index(files_.size() - 1);
}

}  // namespace fas
