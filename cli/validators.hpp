#pragma once
// The command line's own value checks, each message naming the allowed values as validation's
// do (CLI11 prefixes the option): CLI11's number checks let NaN through (every comparison with
// it is false), read "-1" into an unsigned option as 2^64 − 1, and word a bound as
// "not in range 0.000000 to 1.797e308".
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace platoon::cli {

// A finite number > 0 (--realtime's speed factor).
inline const CLI::Validator kFinitePositive(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || !(v > 0))
        return "must be a finite number > 0, got '" + text + "'";
      return "";
    },
    "NUMBER > 0");

// A whole number ≥ 0 in decimal digits (a seed, a case index): no sign, no exponent.
inline const CLI::Validator kWholeNumber(
    [](std::string& text) -> std::string {
      const bool digits = !text.empty() && text.size() <= 20 &&
                          text.find_first_not_of("0123456789") == std::string::npos;
      errno = 0;
      if (digits) (void)std::strtoull(text.c_str(), nullptr, 10);
      if (!digits || errno == ERANGE)
        return "must be a whole number in [0, 2^64 - 1], got '" + text + "'";
      return "";
    },
    "UINT");

// A path that is not empty (an empty --out would silently mean the default).
inline const CLI::Validator kNonEmptyPath(
    [](std::string& text) -> std::string {
      return text.empty() ? "must be a path, got an empty string" : "";
    },
    "PATH");

}  // namespace platoon::cli
