#include "report.hpp"

#include <cmath>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"

namespace cganrrt::apps {

std::filesystem::path prepare_output_dir(const std::string& dir, const std::string& first_file) {
  const std::filesystem::path out(dir);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw core::InputError(dir + ": cannot create: " + ec.message());
  core::check_writable((out / first_file).string());
  return out;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  core::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace cganrrt::apps
