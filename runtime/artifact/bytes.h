// Little-endian encoding for .fasb: a writer that appends to a string and a reader that checks
// every read against the bytes left (and every count against what those bytes could hold).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "detail/artifact.h"
#include "detail/utf8.h"

namespace fas::artifact {

class Writer {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v) { raw(v); }
  void u32(std::uint32_t v) { raw(v); }
  void u64(std::uint64_t v) { raw(v); }
  void i64(std::int64_t v) { raw(static_cast<std::uint64_t>(v)); }
  void f64(double v) { raw(std::bit_cast<std::uint64_t>(v)); }
  void str(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_.append(s);
  }
  void bytes(std::string_view s) { out_.append(s); }
  [[nodiscard]] std::string& data() { return out_; }

 private:
  template <class T>
  void raw(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  }
  std::string out_;
};

class Reader {
 public:
  Reader(std::string_view in, std::string what) : in_(in), what_(std::move(what)) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(take(1)[0]); }
  std::uint16_t u16() { return raw<std::uint16_t>(); }
  std::uint32_t u32() { return raw<std::uint32_t>(); }
  std::uint64_t u64() { return raw<std::uint64_t>(); }
  std::int64_t i64() { return static_cast<std::int64_t>(raw<std::uint64_t>()); }
  double f64() { return std::bit_cast<double>(raw<std::uint64_t>()); }
  // Every string of a rule set is UTF-8 (it reaches terminals and JSON).
  std::string str() {
    std::string_view s = take(u32());
    if (!valid_utf8(s)) fail("a string is not UTF-8");
    return std::string(s);
  }
  std::string_view take(std::size_t n) {
    if (n > in_.size() - pos_) fail("it ends early");
    std::string_view s = in_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  // A count of items of at least `min_size` bytes each: more than the bytes left can hold is
  // corruption, caught before anything is allocated for them.
  std::uint32_t count(std::size_t min_size) { return bounded(u32(), min_size); }
  // The same for a count read already, that sizes something other than its own list.
  std::uint32_t bounded(std::uint32_t n, std::size_t min_size) {
    if (static_cast<std::uint64_t>(n) * min_size > in_.size() - pos_) fail(fmt::format("a count of {} is too large", n));
    return n;
  }
  [[nodiscard]] bool done() const { return pos_ == in_.size(); }
  [[noreturn]] void fail(const std::string& why) const {
    throw ArtifactError(fmt::format("{}: {} (at byte {})", what_, why, pos_));
  }

 private:
  template <class T>
  T raw() {
    std::string_view s = take(sizeof(T));
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<T>(static_cast<unsigned char>(s[i])) << (8 * i);
    return v;
  }
  std::string_view in_;
  std::size_t pos_ = 0;
  std::string what_;
};

}  // namespace fas::artifact
