#include "report.hpp"

#include <cmath>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"

namespace cganrrt::apps {

OutputDir::OutputDir(const std::string& dir, const std::string& first_file) : path_(dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::path p = fs::absolute(path_, ec); !p.empty() && !fs::exists(p, ec);
       p = p.parent_path()) {
    created_.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(path_, ec);
  if (ec) throw core::InputError(dir + ": cannot create: " + ec.message());
  core::check_writable((path_ / first_file).string());
}

OutputDir::~OutputDir() {
  std::error_code ec;
  for (const std::filesystem::path& p : created_) {
    if (!std::filesystem::is_empty(p, ec) || ec) break;
    std::filesystem::remove(p, ec);
  }
}

void write_json(const std::string& path, const nlohmann::json& j) {
  core::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace cganrrt::apps
