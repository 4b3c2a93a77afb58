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
    // --help and --version are "errors" with exit code 0. A value that is not what its option
    // takes is bad input (1), as the library's own range checks are; a malformed command line
    // (an unknown option, a missing one) is a usage error (2). See docs/cli.md's exit codes.
    if (e.get_exit_code() == 0) return app.exit(e);
    spdlog::error("{} (see cganrrt --help)", e.what());
    const bool bad_value = dynamic_cast<const CLI::ValidationError*>(&e) != nullptr ||
                           dynamic_cast<const CLI::ConversionError*>(&e) != nullptr;
    return bad_value ? 1 : 2;
  } catch (const cganrrt::core::Error& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("internal error: {}", e.what());
    return 1;
  }
  return 0;
}
