#pragma once
// The command line's own value checks, each message naming the allowed values as validation's
// do (CLI11 prefixes the option): CLI11's number checks let NaN through (every comparison with
// it is false), read "-1" into an unsigned option as 2^64 − 1, and word a bound as
// "not in range 0.000000 to 1.797e308".
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace platoon::cli {

// A finite number in [lo, hi] ((lo, hi] when lo_open), the range as `range` words it.
inline CLI::Validator finite_number(double lo, double hi, bool lo_open, const std::string& range) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        const bool inside = lo_open ? v > lo : v >= lo;
        if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || !inside ||
            !(v <= hi))
          return "must be a finite number in " + range + ", got '" + text + "'";
        return "";
      },
      "NUMBER in " + range);
}

// A whole number in [0, max] in decimal digits (a seed, a case index): no sign, no exponent.
inline CLI::Validator whole_number(std::uint64_t max, const std::string& range) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 20 &&
                            text.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        const unsigned long long v = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
        if (!digits || errno == ERANGE || v > max)
          return "must be a whole number in " + range + ", got '" + text + "'";
        return "";
      },
      "UINT");
}

// A path that is not empty (an empty --out would silently mean the default).
inline const CLI::Validator kNonEmptyPath(
    [](std::string& text) -> std::string {
      return text.empty() ? "must be a path, got an empty string" : "";
    },
    "PATH");

}  // namespace platoon::cli
