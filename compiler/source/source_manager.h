// The text of every file a compilation reads, and the locations that point into it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "detail/id.h"

namespace fas {

using SourceId = Id<struct SourceTag>;

// A place in a source file: 1-based line and column (columns count code points, as ANTLR does),
// and the length of the marked text in code points (at least 1 when shown with a caret).
struct Loc {
  SourceId file;
  std::uint32_t line = 0;
  std::uint32_t col = 0;
  std::uint32_t len = 0;

  [[nodiscard]] bool valid() const { return file.valid() && line > 0; }
};

struct SourceFile {
  std::string path;          // as shown in diagnostics and dumps
  std::string text;
  std::vector<std::uint32_t> line_starts;  // byte offset of each line
  bool from_stdlib = false;

  [[nodiscard]] std::string_view line_text(std::uint32_t line) const;
};

class SourceManager {
 public:
  SourceId add(std::string path, std::string text, bool from_stdlib = false);
  [[nodiscard]] const SourceFile& get(SourceId id) const { return files_[id.index()]; }
  [[nodiscard]] std::size_t size() const { return files_.size(); }

 private:
  std::vector<SourceFile> files_;
};

}  // namespace fas
