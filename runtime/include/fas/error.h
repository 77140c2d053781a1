// The one error style of the public API: a call that cannot do what it is asked throws
// fas::Error, whose kind says what went wrong and whose message says where and why. Nothing a
// session held before the call is lost: a failed call changes nothing (docs/embedding.md).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace fas {

enum class ErrorKind : std::uint8_t {
  Load,      // a .fasb (file or bytes) that is truncated, corrupted, foreign or unreadable
  Compile,   // sources with errors (the diagnostics are in the message)
  Input,     // a host's fact, time or operation that the rule set cannot take
  Run,       // a rule's right-hand side that cannot be computed (rule() names it)
  Scenario,  // a simulated scenario the rule set cannot run
};

[[nodiscard]] const char* error_kind_name(ErrorKind k);

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message, std::string rule = {})
      : std::runtime_error(message), kind_(kind), rule_(std::move(rule)) {}
  [[nodiscard]] ErrorKind kind() const { return kind_; }
  // The rule whose firing failed (ErrorKind::Run); empty otherwise.
  [[nodiscard]] const std::string& rule() const { return rule_; }

 private:
  ErrorKind kind_;
  std::string rule_;
};

}  // namespace fas
