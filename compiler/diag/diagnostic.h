// Diagnostics as data: passes add them to a Diagnostics list; only the driver prints them.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "source/source_manager.h"

namespace fas {

enum class Severity : unsigned char { Error, Warning, Note };

enum class DiagKind : unsigned short {
#define FASC_DIAG(e, name, sev) e,
#include "diag/diagnostic_kinds.def"
#undef FASC_DIAG
};

struct DiagKindInfo {
  DiagKind kind;
  std::string_view name;
  Severity severity;
};
std::span<const DiagKindInfo> all_diag_kinds();
const DiagKindInfo& info(DiagKind kind);

struct Note {
  Loc loc;  // may be invalid: a note with no place
  std::string message;
};

struct Diagnostic {
  DiagKind kind;
  Severity severity;
  Loc loc;  // invalid for a diagnostic about a file as a whole
  std::string file;  // the file named when loc is invalid (e.g. one that cannot be read)
  std::string message;
  std::vector<Note> notes;
};

class Diagnostics {
 public:
  Diagnostic& report(DiagKind kind, Loc loc, std::string message);
  Diagnostic& report_file(DiagKind kind, std::string file, std::string message);

  [[nodiscard]] bool has_errors() const { return errors_ > 0; }
  [[nodiscard]] int error_count() const { return errors_; }
  [[nodiscard]] int warning_count() const { return warnings_; }
  [[nodiscard]] const std::vector<Diagnostic>& all() const { return list_; }
  // In file order, then line and column, so a run's output does not depend on pass order.
  [[nodiscard]] std::vector<Diagnostic> sorted() const;

 private:
  std::vector<Diagnostic> list_;
  int errors_ = 0;
  int warnings_ = 0;
};

}  // namespace fas
