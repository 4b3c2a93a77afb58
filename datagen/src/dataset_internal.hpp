#pragma once

// What the files of the dataset writer share: the split sections of a config by name and the
// manifests' reading and writing.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/datagen/dataset.hpp"

namespace cganrrt::datagen::detail {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

template <class Splits>  // SplitsConfig, const or not
auto& split_config(Splits& s, Split split) {
  switch (split) {
    case Split::kTrain:
      return s.train;
    case Split::kVal:
      return s.val;
    case Split::kTestSeen:
      return s.test_seen;
    case Split::kTestUnseen:
      break;
  }
  return s.test_unseen;
}

inline std::string split_name(Split split) { return std::string(core::enum_name(split)); }

// Lines of a manifest that parse and whose image exists with the size the line records, by index.
// A torn last line (a killed run) or a line whose image is gone or of another size is dropped, so
// that sample is made again.
std::map<std::size_t, std::string> read_manifest(const std::filesystem::path& file,
                                                 const std::filesystem::path& dir);
// The lines in index order, written atomically.
void write_manifest(const std::filesystem::path& file,
                    const std::map<std::size_t, std::string>& lines);

}  // namespace cganrrt::datagen::detail
