#include "option_checks.h"

#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace fas::cli {

CLI::Validator integer_in(std::uint64_t lo, std::uint64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        std::uint64_t v = 0;
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi)
          return fmt::format("'{}' is not a whole number from {} to {}", s, lo, hi);
        return {};
      },
      fmt::format("INT in [{} - {}]", lo, hi));
}

CLI::Validator non_empty_path() {
  return CLI::Validator([](std::string& s) -> std::string { return s.empty() ? "an empty path" : ""; }, "PATH");
}

CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0;
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v) || v <= 0)
          return fmt::format("'{}' is not a number of seconds greater than 0", s);
        return {};
      },
      "SECONDS > 0");
}

}  // namespace fas::cli
