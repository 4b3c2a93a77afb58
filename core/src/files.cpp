#include "cganrrt/core/files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "cganrrt/core/error.hpp"

namespace cganrrt::core {
namespace fs = std::filesystem;

namespace {
std::string parent_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

std::string what_it_is(const fs::file_status& st) {
  switch (st.type()) {
    case fs::file_type::fifo:
      return "named pipe (FIFO)";
    case fs::file_type::block:
    case fs::file_type::character:
      return "device";
    case fs::file_type::socket:
      return "socket";
    default:
      return "special file";
  }
}

// The file a write to `path` replaces: `path`, or what a symbolic link there points to (through
// a chain of links, to a target that may not exist yet), so that the link stays a link.
fs::path write_target(const std::string& path) {
  fs::path p(path);
  std::error_code ec;
  for (int hops = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    if (hops == 40) throw InputError(path + ": cannot write: too many levels of symbolic links");
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) throw InputError(path + ": cannot read the symbolic link: " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p;
}

// A FIFO or a character device (a pipe, /dev/stdout, /dev/null): written into as it is, since
// it is a stream and not a file that a rename could replace.
bool is_stream(const fs::file_status& st) { return fs::is_fifo(st) || fs::is_character_file(st); }

// Where a write to `output` goes, once checked: into a stream as it is, or the regular file
// `path` to replace (through symbolic links). Throws InputError for a directory, a block device
// or a socket, which are never replaced, and for a directory that is missing or not writable.
struct OutputTarget {
  bool stream = false;
  std::string path;
};
OutputTarget checked_output(const std::string& output) {
  std::error_code ec;
  const fs::file_status st = fs::status(output, ec);
  if (is_stream(st)) {
    if (::access(output.c_str(), W_OK) != 0) {
      throw InputError(output + ": cannot write: " + std::strerror(errno));
    }
    return {true, output};
  }
  if (fs::is_directory(st)) throw InputError(output + ": cannot write: it is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    throw InputError(output + ": cannot write: it is a " + what_it_is(st) +
                     ", and cganrrt writes only regular files, pipes and character devices");
  }
  const std::string path = write_target(output).string();
  const std::string dir = parent_of(path);
  if (!fs::is_directory(dir, ec)) {
    throw InputError(output + ": cannot write: directory '" + dir +
                     "' does not exist (create it first)");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(output + ": cannot write: directory '" + dir + "' is not writable (" +
                     std::strerror(errno) + ")");
  }
  return {false, path};
}

void write_all(int fd, const std::string& path, std::string_view bytes) {
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path + ": write failed: " + std::strerror(errno));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace

void check_writable(const std::string& output) { checked_output(output); }

void check_distinct_paths(const std::vector<NamedPath>& inputs,
                          const std::vector<NamedPath>& outputs) {
  const auto same_file = [](const fs::path& a, const fs::path& b) {
    std::error_code ec;
    return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty() || out.path == "-") continue;
    const fs::path target = write_target(out.path);
    for (const NamedPath& in : inputs) {
      if (!in.path.empty() && same_file(target, in.path)) {
        throw InputError(out.option + " " + out.path + ": is the " + in.option +
                         " file; writing it would replace what this run reads (name another)");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const NamedPath& other = outputs[j];
      if (!other.path.empty() && other.path != "-" && same_file(target, write_target(other.path))) {
        throw InputError(out.option + " " + out.path + ": is also the " + other.option +
                         " file; one output would replace the other (name another)");
      }
    }
  }
}

namespace {
constexpr std::string_view kTemporaryMark = ".tmp-";
}  // namespace

void remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().filename().string().find(kTemporaryMark) != std::string::npos) {
      std::filesystem::remove(entry.path(), ec);
    }
  }
}

void write_file_atomic(const std::string& output, std::string_view bytes) {
  const OutputTarget target = checked_output(output);
  if (target.stream) {
    const int fd = ::open(output.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(output + ": cannot write: " + std::strerror(errno));
    try {
      write_all(fd, output, bytes);
    } catch (...) {
      ::close(fd);
      throw;
    }
    ::close(fd);
    return;
  }
  const std::string& path = target.path;
  std::string tmp = path + std::string(kTemporaryMark) + std::to_string(::getpid()) + "-" +
                    std::to_string(std::random_device{}() & 0xffffff);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(output + ": cannot write: " + std::strerror(errno));
  }
  try {
    write_all(fd, output, bytes);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw InputError(output + ": write failed: " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw InputError(output + ": cannot rename the finished file into place: " + why);
  }
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading (" + std::strerror(errno) + ")");
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read failed");
  return out.str();
}

}  // namespace cganrrt::core
