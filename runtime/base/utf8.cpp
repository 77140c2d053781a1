#include "detail/utf8.h"

namespace fas {

std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  auto at = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  unsigned char c = at(0);
  if (c < 0x80) return 1;
  std::size_t n = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
  if (n == 0 || s.size() - i < n) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((at(k) & 0xC0) != 0x80) return 0;
  if (c == 0xE0 && at(1) < 0xA0) return 0;   // overlong
  if (c == 0xED && at(1) >= 0xA0) return 0;  // a surrogate
  if (c == 0xF0 && at(1) < 0x90) return 0;   // overlong
  if (c == 0xF4 && at(1) >= 0x90) return 0;  // past U+10FFFF
  return n;
}

bool valid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    std::size_t n = utf8_sequence_length(s, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

}  // namespace fas
