// UTF-8 as RFC 3629 defines it: no overlong forms, no surrogates, nothing past U+10FFFF. Source
// files and every string of a compiled rule set must be valid (they reach terminals and JSON).
#pragma once

#include <cstddef>
#include <string_view>

namespace fas {

// The length of the sequence starting at `s[i]`, or 0 when it is not a valid one.
std::size_t utf8_sequence_length(std::string_view s, std::size_t i);
bool valid_utf8(std::string_view s);

}  // namespace fas
