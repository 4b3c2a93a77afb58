#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "cganrrt/core/error.hpp"
#include "datagen_command.hpp"
#include "makemap_command.hpp"
#include "plan_command.hpp"

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("cganrrt"));
  spdlog::set_pattern("%^[%l]%$ %v");
  CLI::App app{"cganrrt: learned sampling-based path planning (CGAN-RRT*)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "cganrrt 0.1.0");
  cganrrt::apps::setup_plan_command(app);
  cganrrt::apps::setup_makemap_command(app);
  cganrrt::apps::setup_datagen_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const cganrrt::core::Error& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("internal error: {}", e.what());
    return 1;
  }
  return 0;
}
