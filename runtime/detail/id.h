// Typed indices into flat vectors: a FactId cannot be passed where a RuleId is meant.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <limits>

namespace fas {

template <class Tag, class Rep = std::uint32_t>
struct Id {
  static constexpr Rep kInvalid = std::numeric_limits<Rep>::max();
  Rep value = kInvalid;

  constexpr Id() = default;
  constexpr explicit Id(Rep v) : value(v) {}
  template <class Int>
  static constexpr Id from_index(Int i) { return Id(static_cast<Rep>(i)); }

  [[nodiscard]] constexpr bool valid() const { return value != kInvalid; }
  [[nodiscard]] constexpr std::size_t index() const { return value; }
  constexpr auto operator<=>(const Id&) const = default;
};

}  // namespace fas

template <class Tag, class Rep>
struct std::hash<fas::Id<Tag, Rep>> {
  std::size_t operator()(fas::Id<Tag, Rep> id) const noexcept { return std::hash<Rep>{}(id.value); }
};
