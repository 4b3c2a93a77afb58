#include "makemap_command.hpp"

#include <spdlog/spdlog.h>

#include <memory>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/datagen/families.hpp"

#include "cli_checks.hpp"

namespace cganrrt::apps {
namespace {

struct MakeMapOptions {
  std::string family = "rectangles";
  std::string config;
  std::uint64_t seed = 1;
  int size = 256;
  std::string out;
};

struct MakeMapFileConfig {
  datagen::FamiliesConfig families;
  template <class A>
  void serialize(A& a) {
    a.visit("families", families);
  }
};

void run_makemap(const MakeMapOptions& o) {
  const auto family = core::parse_enum<datagen::Family>(o.family);
  if (!family) {
    throw core::InputError("--family: expected one of " + core::enum_choices<datagen::Family>() +
                           ", got '" + o.family + "'");
  }
  MakeMapFileConfig config;
  if (!o.config.empty()) config = core::ConfigReader::read_file<MakeMapFileConfig>(o.config);
  config.families.validate(o.size, o.config.empty() ? "defaults" : o.config);
  core::Rng rng(o.seed);
  const core::OccupancyGrid map = datagen::generate_map(*family, config.families, o.size, rng);
  core::save_map_png(o.out, map);
  spdlog::info("wrote {} ({}x{}, {} family, seed {})", o.out, o.size, o.size, o.family, o.seed);
}

}  // namespace

void setup_makemap_command(CLI::App& app) {
  auto options = std::make_shared<MakeMapOptions>();
  CLI::App* cmd = app.add_subcommand("makemap", "Write one generated map as a PNG");
  cmd->add_option("--family", options->family, core::enum_choices<datagen::Family>())
      ->capture_default_str();
  cmd->add_option("--config", options->config, "YAML file with a families: section");
  cmd->add_option("--seed", options->seed, "Random seed")->capture_default_str();
  cmd->add_option("--size", options->size, "Map width and height in pixels")
      ->capture_default_str()
      ->check(cli::range(16, 4096));
  cmd->add_option("--out", options->out, "Output PNG")->required();
  cmd->callback([options] { run_makemap(*options); });
}

}  // namespace cganrrt::apps
