// Symbols (and string constants) are interned once per rule set; facts hold their ids.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <boost/unordered_map.hpp>

#include "detail/id.h"

namespace fas {

using SymbolId = Id<struct SymbolTag>;

class SymbolTable {
 public:
  SymbolId intern(std::string_view text);
  // The id of `text` if it was interned, else an invalid id.
  [[nodiscard]] SymbolId find(std::string_view text) const;
  [[nodiscard]] std::string_view text(SymbolId id) const { return texts_[id.index()]; }
  [[nodiscard]] std::size_t size() const { return texts_.size(); }

 private:
  std::vector<std::string> texts_;
  boost::unordered_map<std::string, SymbolId> index_;
};

}  // namespace fas
