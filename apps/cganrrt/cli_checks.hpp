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

// Format only: the library checks the range, in the same words for every front end.
inline CLI::Validator number() { return number_check(-HUGE_VAL, HUGE_VAL, false, "a number"); }
inline CLI::Validator integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long v = 0;
        std::istringstream in(text);
        if (!(in >> v) || !in.eof()) return "expected an integer, got '" + text + "'";
        return {};
      },
      "an integer");
}

inline CLI::Validator positive() { return number_check(0, HUGE_VAL, true, "a number > 0"); }
inline CLI::Validator non_negative() { return number_check(0, HUGE_VAL, false, "a number >= 0"); }
inline CLI::Validator range(double lo, double hi) {
  std::ostringstream what;
  what << "a number from " << lo << " to " << hi;
  return number_check(lo, hi, false, what.str());
}

// A file name: not empty (`--json ""` would otherwise write nothing, silently).
inline CLI::Validator file_name() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return text.empty() ? "expected a file name, got an empty string" : std::string();
      },
      "FILE");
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

// An option that takes one of an enum's names and stores the enum.
template <class E>
CLI::Option* add_enum_option(CLI::App& cmd, const std::string& name, E& value,
                             const std::string& description) {
  return cmd
      .add_option_function<std::string>(
          name, [&value](const std::string& text) { value = *core::parse_enum<E>(text); },
          description + " (default: " + std::string(core::enum_name(value)) + ")")
      ->check(one_of<E>());
}

// An on|off option that stores a bool.
inline CLI::Option* add_switch_option(CLI::App& cmd, const std::string& name, bool& value,
                                      const std::string& description) {
  return cmd
      .add_option_function<std::string>(
          name, [&value](const std::string& text) { value = text == "on"; },
          description + " (default: " + (value ? "on" : "off") + ")")
      ->check(CLI::IsMember({"on", "off"}));
}

}  // namespace cganrrt::apps::cli
