// Hashing of values and tuples, one definition for working memory, the network's join indexes
// and the search's state hash. avalanche() is MurmurHash3's finalizer: every input bit reaches
// every output bit, which sums of hashes (the search's multiset hash) need.
#pragma once

#include <bit>
#include <cstdint>
#include <span>

#include "detail/value.h"

namespace fas {

constexpr std::uint64_t avalanche(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xFF51AFD7ED558CCDull;
  x ^= x >> 33;
  x *= 0xC4CEB9FE1A85EC53ull;
  return x ^ (x >> 33);
}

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
inline std::uint64_t hash_fields(std::span<const Value> fields) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull * (fields.size() + 1);
  for (const Value& v : fields) {
    h ^= value_bits(v) + static_cast<std::uint64_t>(v.kind()) * 0xC2B2AE3D27D4EB4Full;
    h = std::rotl(h * 0x9FB21C651E98DF25ull, 29);
  }
  return avalanche(h);
}

// A second tuple hash, independent of hash_fields (other constants, another mixing): the search
// verifies that two states whose 64-bit hashes match are the same state with it.
inline std::uint64_t hash_fields_alt(std::span<const Value> fields) {
  std::uint64_t h = 0x243F6A8885A308D3ull ^ fields.size();
  for (const Value& v : fields) {
    h += value_bits(v) * 0xD6E8FEB86659FD93ull;
    h = std::rotl(h ^ (static_cast<std::uint64_t>(v.kind()) * 0x452821E638D01377ull), 31) * 0xBF58476D1CE4E5B9ull;
  }
  return avalanche(h ^ 0x13198A2E03707344ull);
}

// A fact's two hashes, computed once when it is made: working memory keeps them with the fact and
// the environment's delayed list and undo trail carry them, so a fact moving between the lists,
// or erased and restored by the search, is never hashed again.
struct FactHash {
  std::uint64_t main = 0, alt = 0;
};
inline FactHash fact_hash(std::span<const Value> fields) { return {hash_fields(fields), hash_fields_alt(fields)}; }

}  // namespace fas
