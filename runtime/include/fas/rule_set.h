// A compiled rule set, loaded once and shared: immutable, so any number of sessions in any
// number of threads may use one RuleSet at once. Copies are cheap (they share the tables).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

struct fasc_native_module;  // a native module's entry (fasc_native_abi.h, beside its generated sources)

namespace fas {

struct CompiledRules;  // the tables; the runtime's own type

class RuleSet {
 public:
  // A .fasb file (written by `fasc compile`). Throws fas::Error (ErrorKind::Load) saying what is
  // wrong with it: missing, not a regular file, truncated, corrupted, or from another format.
  static RuleSet load_file(const std::string& path);
  // The bytes of a .fasb (the code `fasc compile --emit cpp` writes calls this on its own).
  static RuleSet load_memory(std::string_view bytes);
  // A native module (NAME.so, written by `fasc compile --native -o NAME.so`): the rule set it
  // carries, matched by its generated code (the same runs as the interpreter's, faster). Throws
  // fas::Error (ErrorKind::Load) for a module that is missing, not a fasc module, or stale (made
  // by another version of fasc).
  static RuleSet load_native(const std::string& path);
  // A native module whose sources (`fasc compile --emit native DIR`) are compiled into the host
  // with -DFASC_NATIVE_LINKED: pass its entry, NAME_native(). Throws as load_native does.
  static RuleSet from_native(const fasc_native_module* module);
  // This rule set with a native module attached (one generated for the same rules; throws
  // fas::Error (ErrorKind::Load) if it was generated for others).
  [[nodiscard]] RuleSet with_native(const std::string& module_path) const;
  // Whether its sessions match through a native module.
  [[nodiscard]] bool native() const;

  [[nodiscard]] const std::string& compiler_version() const { return compiler_version_; }
  [[nodiscard]] std::uint64_t source_hash() const { return source_hash_; }
  // The rules' names, in declaration order.
  [[nodiscard]] std::vector<std::string> rule_names() const;
  // Whether the rule set has a goal (what decide() and plan() minimise the time to).
  [[nodiscard]] bool has_goal() const;

  // For the runtime and the compiler (fas/compile.h): the tables behind this rule set.
  explicit RuleSet(std::shared_ptr<const CompiledRules> tables, std::string compiler_version = {},
                   std::uint64_t source_hash = 0);
  [[nodiscard]] const CompiledRules& tables() const { return *tables_; }
  [[nodiscard]] const std::shared_ptr<const CompiledRules>& shared_tables() const { return tables_; }

 private:
  std::shared_ptr<const CompiledRules> tables_;
  std::string compiler_version_;
  std::uint64_t source_hash_ = 0;
};

}  // namespace fas
