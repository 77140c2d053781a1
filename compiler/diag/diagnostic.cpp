#include "diag/diagnostic.h"

#include <algorithm>
#include <array>
#include <tuple>

namespace fas {

namespace {
constexpr std::array kKinds = {
#define FASC_DIAG(e, name, sev) DiagKindInfo{DiagKind::e, name, Severity::sev},
#include "diag/diagnostic_kinds.def"
#undef FASC_DIAG
};
}  // namespace

std::span<const DiagKindInfo> all_diag_kinds() { return kKinds; }
const DiagKindInfo& info(DiagKind kind) { return kKinds[static_cast<std::size_t>(kind)]; }

Diagnostic& Diagnostics::report(DiagKind kind, Loc loc, std::string message) {
  Severity sev = info(kind).severity;
  (sev == Severity::Error ? errors_ : warnings_)++;
  list_.push_back(Diagnostic{kind, sev, loc, {}, std::move(message), {}});
  return list_.back();
}

Diagnostic& Diagnostics::report_file(DiagKind kind, std::string file, std::string message) {
  Diagnostic& d = report(kind, Loc{}, std::move(message));
  d.file = std::move(file);
  return d;
}

std::vector<Diagnostic> Diagnostics::sorted() const {
  std::vector<Diagnostic> out = list_;
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    auto key = [](const Diagnostic& d) {
      return std::tuple(d.loc.file.valid() ? d.loc.file.value : 0u, d.loc.line, d.loc.col);
    };
    return key(a) < key(b);
  });
  return out;
}

}  // namespace fas
