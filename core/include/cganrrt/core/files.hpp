#pragma once

#include <string>
#include <string_view>

namespace cganrrt::core {

// Writes `bytes` to `path` atomically: a temporary file in the same directory, flushed, then
// renamed over `path`, so readers never see a half-written file. Throws InputError naming the path
// and the system error (and suggesting a fix) when the directory is missing or not writable.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Removes the temporary files that write_file_atomic leaves in `dir` when its process is killed
// mid-write (they are never read); quietly does nothing if `dir` does not exist.
void remove_stale_temporaries(const std::string& dir);

// Whole file as bytes; throws InputError naming the path if it cannot be read.
std::string read_file(const std::string& path);

// Throws InputError unless the directory that would hold `path` exists and is writable, so a run
// can fail before doing its work rather than after.
void check_writable(const std::string& path);

}  // namespace cganrrt::core
