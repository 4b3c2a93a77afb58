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
}  // namespace

void check_writable(const std::string& path) {
  const std::string dir = parent_of(path);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": cannot write: it is a directory");
  if (!fs::is_directory(dir, ec)) {
    throw InputError(path + ": cannot write: directory '" + dir +
                     "' does not exist (create it first)");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(path + ": cannot write: directory '" + dir + "' is not writable (" +
                     std::strerror(errno) + ")");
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

void write_file_atomic(const std::string& path, std::string_view bytes) {
  check_writable(path);
  std::string tmp = path + std::string(kTemporaryMark) + std::to_string(::getpid()) + "-" +
                    std::to_string(std::random_device{}() & 0xffffff);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(path + ": cannot write: " + std::strerror(errno));
  }
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw InputError(path + ": write failed: " + why);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw InputError(path + ": write failed: " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw InputError(path + ": cannot rename the finished file into place: " + why);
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
