#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace cganrrt::apps {

// A progress bar with rate and ETA on a terminal (stderr), or a plain log line every few seconds
// when stderr is not a terminal.
class Progress {
 public:
  explicit Progress(std::string what, std::string unit = "samples");
  // `done` of `total`. The rate is that of the items done after the first update, so items a
  // resumed run found done, or that ended before the first update, do not count.
  void update(std::size_t done, std::size_t total);
  void finish();

 private:
  std::string what_;
  std::string unit_;
  bool tty_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  bool drawn_ = false;
  bool counting_ = false;  // the first update has been seen
  std::size_t base_ = 0;   // its `done`
};

}  // namespace cganrrt::apps
