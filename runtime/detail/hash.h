// Hashing of values and tuples, one definition for working memory, the network's join indexes
// and the search's state hash. avalanche() (MurmurHash3's finalizer: every input bit reaches
// every output bit, which sums of hashes, the search's multiset hash, need) is defined with the
// join keys in match/join_index.h, a header the native back end's generated code reads alone.
#pragma once

#include <bit>
#include <cstdint>
#include <span>

#include "detail/value.h"
#include "match/join_index.h"

namespace fas {

constexpr std::uint64_t hash_combine(std::uint64_t h, std::uint64_t x) {
  return avalanche(h ^ avalanche(x + 0x9E3779B97F4A7C15ull));
}

// The 64 bits a value's hash reads: a decimal's IEEE bits, else the integer or the id.
inline std::uint64_t value_bits(const Value& v) {
  return v.kind() == ValueKind::Decimal ? std::bit_cast<std::uint64_t>(v.as_decimal()) : static_cast<std::uint64_t>(v.as_int());
}

inline std::uint64_t hash_value(std::uint64_t h, const Value& v) {
  return hash_combine(hash_combine(h, static_cast<std::uint64_t>(v.kind())), value_bits(v));
}

// A fact's hash (working memory's index, the search's state hash): each field folded in by a
// multiply and a rotation, each step a bijection of the state given the field (so two tuples
// that differ in one field differ), one avalanche at the end. It was four avalanches a field
// (hash_value's), 3% of a search node.
// A second tuple hash, independent of it (other constants, another mixing): the search verifies
// that two states whose 64-bit hashes match are the same state with it.
// Each as its start, its step for a field (its bits and kind) and its end, one definition for
// hash_fields, hash_fields_alt and fact_hash, which takes both in one pass.
namespace tuple_hash {
inline std::uint64_t start(std::size_t n) { return 0x9E3779B97F4A7C15ull * (n + 1); }
inline std::uint64_t step(std::uint64_t h, std::uint64_t bits, std::uint64_t kind) {
  h ^= bits + kind * 0xC2B2AE3D27D4EB4Full;
  return std::rotl(h * 0x9FB21C651E98DF25ull, 29);
}
inline std::uint64_t end(std::uint64_t h) { return avalanche(h); }
inline std::uint64_t alt_start(std::size_t n) { return 0x243F6A8885A308D3ull ^ n; }
inline std::uint64_t alt_step(std::uint64_t h, std::uint64_t bits, std::uint64_t kind) {
  h += bits * 0xD6E8FEB86659FD93ull;
  return std::rotl(h ^ (kind * 0x452821E638D01377ull), 31) * 0xBF58476D1CE4E5B9ull;
}
inline std::uint64_t alt_end(std::uint64_t h) { return avalanche(h ^ 0x13198A2E03707344ull); }
}  // namespace tuple_hash

inline std::uint64_t hash_fields(std::span<const Value> fields) {
  std::uint64_t h = tuple_hash::start(fields.size());
  for (const Value& v : fields) h = tuple_hash::step(h, value_bits(v), static_cast<std::uint64_t>(v.kind()));
  return tuple_hash::end(h);
}

inline std::uint64_t hash_fields_alt(std::span<const Value> fields) {
  std::uint64_t h = tuple_hash::alt_start(fields.size());
  for (const Value& v : fields) h = tuple_hash::alt_step(h, value_bits(v), static_cast<std::uint64_t>(v.kind()));
  return tuple_hash::alt_end(h);
}

// A fact's two hashes, computed once when it is made: working memory keeps them with the fact and
// the environment's delayed list and undo trail carry them, so a fact moving between the lists,
// or erased and restored by the search, is never hashed again.
struct FactHash {
  std::uint64_t main = 0, alt = 0;
};
// The two in one pass over the fields (each field's bits and kind read once).
inline FactHash fact_hash(std::span<const Value> fields) {
  std::uint64_t h = tuple_hash::start(fields.size()), a = tuple_hash::alt_start(fields.size());
  for (const Value& v : fields) {
    std::uint64_t bits = value_bits(v), kind = static_cast<std::uint64_t>(v.kind());
    h = tuple_hash::step(h, bits, kind);
    a = tuple_hash::alt_step(a, bits, kind);
  }
  return {tuple_hash::end(h), tuple_hash::alt_end(a)};
}

}  // namespace fas
