#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cganrrt::core {

// Writes `bytes` to `path` atomically: a temporary file in the same directory, flushed, then
// renamed over `path`, so readers never see a half-written file. A symbolic link at `path` stays
// one: the file it points to is written. A pipe or a character device (/dev/stdout, /dev/null)
// is written into as it is. Throws InputError naming the path and the system error (and
// suggesting a fix) when the directory is missing or not writable, and for a directory, a block
// device or a socket, which are never replaced.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Removes the temporary files that write_file_atomic leaves in `dir` when its process is killed
// mid-write (they are never read); quietly does nothing if `dir` does not exist.
void remove_stale_temporaries(const std::string& dir);

// Whole file as bytes; throws InputError naming the path if it cannot be read.
std::string read_file(const std::string& path);

// Throws InputError unless write_file_atomic(path) would succeed as far as can be told without
// writing: the directory that would hold it exists and is writable, and it is not a directory,
// block device or socket. A run calls it before its work rather than fail after.
void check_writable(const std::string& path);

// A file a command reads or writes, with the option that named it (for messages).
struct NamedPath {
  std::string option;
  std::string path;
};
// Throws InputError when an output names an input or another output, after symbolic links and
// `..` are resolved: the run would replace what it reads, or one output another. Empty paths and
// "-" (standard output) are skipped.
void check_distinct_paths(const std::vector<NamedPath>& inputs,
                          const std::vector<NamedPath>& outputs);

}  // namespace cganrrt::core
