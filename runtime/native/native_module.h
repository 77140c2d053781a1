// A native module: a rule set's matcher generated as C++ and compiled (`fasc compile --native`,
// docs/native.md), loaded with dlopen or linked into the host. It carries the rule set itself
// (its .fasb bytes) and the hashes it was made for; nothing in it is called before every one of
// them is checked, so a stale or foreign module is refused with a message, never run.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "detail/working_memory.h"
#include "native/native_abi.h"

namespace fas {

// Facts' fields cross the seam as fasc_value: the same layout.
static_assert(sizeof(Value) == sizeof(fasc_value) && alignof(Value) == alignof(fasc_value) &&
              std::is_trivially_copyable_v<Value>, "a fact's fields cross the seam as fasc_value");
static_assert(static_cast<int>(ValueKind::Symbol) == 0 && static_cast<int>(ValueKind::Int) == 1 &&
              static_cast<int>(ValueKind::Decimal) == 2 && static_cast<int>(ValueKind::String) == 3);

class NativeModule : public std::enable_shared_from_this<NativeModule> {
 public:
  // Loads a module file (NAME.so). Throws fas::Error (ErrorKind::Load) saying what is wrong (the
  // message does not repeat the path).
  static std::shared_ptr<const NativeModule> load(const std::string& path);
  // A module whose generated sources are compiled into the host: the result of its entry point.
  // `where` names it in messages.
  static std::shared_ptr<const NativeModule> linked(const fasc_native_module* api, std::string where);

  [[nodiscard]] const fasc_native_module& api() const { return *api_; }
  [[nodiscard]] const std::string& where() const { return where_; }
  // The rule set the module carries, with this module attached.
  [[nodiscard]] std::shared_ptr<const CompiledRules> rules() const;
  // Throws fas::Error (ErrorKind::Load) unless `rs`'s network is the one this module matches.
  void check(const CompiledRules& rs) const;
  // A firing of `rule` evaluated by the generated code: `rows` holds the match's fields per level
  // (null at a `not`); `out` gets the fields of its adds, then of its actions (as many as its
  // templates have), and `delay` its computed delay's value. False when an expression cannot be
  // computed: the interpreter then reports which (engine/firing.cpp).
  bool evaluate(RuleId rule, std::span<const Value* const> rows, std::span<Value> out, Value& delay) const;
  // The same for activation `a` over `wm`'s facts (`out` as many as rhs_fields(its rule)).
  bool evaluate(const Activation& a, const WorkingMemory& wm, std::span<Value> out, Value& delay) const;

  NativeModule(const fasc_native_module* api, std::string where, void* handle);
  NativeModule(const NativeModule&) = delete;
  NativeModule& operator=(const NativeModule&) = delete;

 private:
  static std::shared_ptr<const NativeModule> checked(const fasc_native_module* api, std::string where, void* handle);
  const fasc_native_module* api_;
  std::string where_;
  // dlopen's, never closed: the code must outlive every environment matching through it (a
  // module is small, and loaded once a rule set).
  void* handle_;
};

// The fields of a rule's adds and actions, all told: what NativeModule::evaluate writes.
std::size_t rhs_fields(const Rule& rule);

// `rs` with `module` attached (after module->check(rs)): its environments match natively.
std::shared_ptr<const CompiledRules> with_native(CompiledRules rs, std::shared_ptr<const NativeModule> module);

// What the generated code is tied to: the network (alphas, nodes, expressions, the rules'
// levels and the symbols the network names), and the support headers it includes.
std::uint64_t native_network_hash(const CompiledRules& rs);
std::uint64_t native_support_hash();

// The support headers the generated sources include, by the names they are included as.
struct NativeSupportFile {
  std::string_view name;
  std::string_view text;
};
std::span<const NativeSupportFile> native_support_files();

}  // namespace fas
