#pragma once

// Number checks for command-line options whose failures read as one short sentence
// ("--iterations: expected a number > 0, got '-5'"), unlike CLI11's built-in range validators.
#include <CLI/CLI.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "cganrrt/core/enum.hpp"

namespace cganrrt::apps::cli {

// lo <= value <= hi (lo < value when lo_open).
inline CLI::Validator number_check(double lo, double hi, bool lo_open, const std::string& what) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        std::istringstream in(text);
        if (!(in >> v) || !in.eof() || !std::isfinite(v) || (lo_open ? v <= lo : v < lo) ||
            v > hi) {
          return "expected " + what + ", got '" + text + "'";
        }
        return {};
      },
      what);
}

inline CLI::Validator positive() { return number_check(0, HUGE_VAL, true, "a number > 0"); }
inline CLI::Validator non_negative() { return number_check(0, HUGE_VAL, false, "a number >= 0"); }
inline CLI::Validator range(double lo, double hi) {
  std::ostringstream what;
  what << "a number from " << lo << " to " << hi;
  return number_check(lo, hi, false, what.str());
}

// One of an enum's names (core::enum_names).
template <class E>
CLI::Validator one_of() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (core::parse_enum<E>(text)) return {};
        return "expected one of " + core::enum_choices<E>() + ", got '" + text + "'";
      },
      core::enum_choices<E>());
}

}  // namespace cganrrt::apps::cli
