// Facts and actions as fasc prints them in text: `(load Adept pump1 Base)`, fields as a .fas file
// writes them; a list of actions space-separated, `-` for none. The JSON shape is json_shape.h.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "detail/symbol_table.h"
#include "detail/value.h"

namespace fas::cli {

std::string tuple_text(const SymbolTable& symbols, std::span<const Value> t);
// The same text appended to `out` (a trace's line, built without temporaries).
void append_tuple(std::string& out, const SymbolTable& symbols, std::span<const Value> t);
std::string actions_text(const SymbolTable& symbols, const std::vector<std::vector<Value>>& actions);

}  // namespace fas::cli
