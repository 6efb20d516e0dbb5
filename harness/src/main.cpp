// urabench: the command-line entry point. Each subcommand lives in its own file under commands/.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "urabench/core/error.hpp"
#include "urabench/harness/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"urabench: uncertainty-aware path planning benchmark (URA*, URD* and baselines)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "urabench 0.1.0");
  int exit_code = 0;
  urabench::harness::add_plan_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const urabench::core::InputError& e) {
    fmt::print(stderr, "urabench: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "urabench: internal error: {}\n", e.what());
    return 3;
  }
  return exit_code;
}
