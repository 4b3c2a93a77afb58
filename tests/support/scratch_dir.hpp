#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace cganrrt::testing {

// A fresh directory per test under GoogleTest's temporary directory, removed afterwards.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix)
      : root_(std::filesystem::path(::testing::TempDir()) /
              (prefix + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& root() const { return root_; }
  std::string path(const std::string& name) const { return (root_ / name).string(); }

 private:
  std::filesystem::path root_;
};

}  // namespace cganrrt::testing
