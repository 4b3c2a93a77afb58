#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "bench_command.hpp"
#include "calibrate_command.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/memory.hpp"
#include "datagen_command.hpp"
#include "eval_command.hpp"
#include "makemap_command.hpp"
#include "plan_command.hpp"
#include "train_command.hpp"

int main(int argc, char** argv) {
  cganrrt::core::keep_large_buffers_mapped();
  spdlog::set_default_logger(spdlog::stderr_color_mt("cganrrt"));
  spdlog::set_pattern("%^[%l]%$ %v");
  CLI::App app{"cganrrt: learned sampling-based path planning (CGAN-RRT*)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "cganrrt 0.1.0");
  cganrrt::apps::setup_plan_command(app);
  cganrrt::apps::setup_makemap_command(app);
  cganrrt::apps::setup_datagen_command(app);
  cganrrt::apps::setup_eval_command(app);
  cganrrt::apps::setup_bench_command(app);
  cganrrt::apps::setup_train_command(app);
  cganrrt::apps::setup_calibrate_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; real usage errors get one line.
    if (e.get_exit_code() == 0) return app.exit(e);
    spdlog::error("{} (see cganrrt --help)", e.what());
    return 2;
  } catch (const cganrrt::core::Error& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("internal error: {}", e.what());
    return 1;
  }
  return 0;
}
