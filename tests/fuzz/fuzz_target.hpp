#pragma once

// Shared by the libFuzzer harnesses: run one input through a parser, where a cganrrt InputError or
// ConfigError is the expected answer to bad input and anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cganrrt/core/error.hpp"

namespace cganrrt::fuzz {

template <class F>
void expect_clean(F&& parse) {
  try {
    parse();
  } catch (const core::InputError&) {
  } catch (const core::ConfigError&) {
  }
}

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace cganrrt::fuzz
