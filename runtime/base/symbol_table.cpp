#include "detail/symbol_table.h"

namespace fas {

SymbolId SymbolTable::intern(std::string_view text) {
  auto it = index_.find(std::string(text));
  if (it != index_.end()) return it->second;
  SymbolId id = SymbolId::from_index(texts_.size());
  texts_.emplace_back(text);
  index_.emplace(texts_.back(), id);
  return id;
}

SymbolId SymbolTable::find(std::string_view text) const {
  auto it = index_.find(std::string(text));
  return it == index_.end() ? SymbolId() : it->second;
}

}  // namespace fas
