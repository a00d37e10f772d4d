#pragma once

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace slipstream {

/// CLI11's PositiveNumber / NonNegativeNumber print their range as "0.000000 to 1.797...e308" in
/// full digits; these say the rule in words ("--margin: must be >= 0, got -1").
namespace detail {
inline CLI::Validator NumberAtLeast(bool strict, const char* rule) {
  return CLI::Validator(
      [strict, rule](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value))
          return fmt::format("'{}' is not a number", text);
        if (!std::isfinite(value) || (strict ? !(value > 0.0) : !(value >= 0.0))) {
          return fmt::format("must be a finite number {}, got {}", rule, text);
        }
        return {};
      },
      strict ? "POSITIVE" : "NONNEGATIVE");
}
}  // namespace detail

inline CLI::Validator PositiveNumber() { return detail::NumberAtLeast(true, "> 0"); }
inline CLI::Validator NonNegativeNumber() { return detail::NumberAtLeast(false, ">= 0"); }

}  // namespace slipstream
