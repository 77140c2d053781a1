// Which facts no rule can change: those of a shape (name and arity) that no rule adds or
// deletes, as the graphs' facts and a cell's constants. `fasc run --final-facts` leaves them
// out (they are as the rule set began), `--all-facts` keeps them.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "detail/compiled_rules.h"

namespace fas {

class StaticFacts {
 public:
  explicit StaticFacts(const CompiledRules& rs);
  [[nodiscard]] bool is_static(std::span<const Value> fact) const;

 private:
  bool any_ = false;  // a rule adds or deletes facts of a shape it does not name: nothing is static
  std::vector<std::pair<Value, std::size_t>> changed_;  // name and arity
};

}  // namespace fas
