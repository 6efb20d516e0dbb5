// urabench: the command-line entry point. Each subcommand lives in its own file under commands/.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "urabench/core/error.hpp"
#include "urabench/harness/commands.hpp"
#ifdef URABENCH_HAVE_TORCH
#include "urabench/segmentation/model_source.hpp"
#endif

int main(int argc, char** argv) {
  CLI::App app{"urabench: uncertainty-aware path planning benchmark (URA*, URD* and baselines)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "urabench 0.1.0");
  int exit_code = 0;
  urabench::harness::add_plan_command(app, exit_code);
  urabench::harness::add_run_command(app, exit_code);
  urabench::harness::add_synth_command(app, exit_code);
  urabench::harness::add_problems_command(app, exit_code);
  urabench::harness::add_figures_command(app, exit_code);
  urabench::harness::add_compare_command(app, exit_code);
  urabench::harness::add_merge_command(app, exit_code);
#ifdef URABENCH_HAVE_TORCH
  urabench::segmentation::register_model_probability_source();
  urabench::harness::add_segment_command(app, exit_code);
#else
  app.add_subcommand("segment", "Segmentation (unavailable: this build has no LibTorch)")
      ->prefix_command()
      ->callback([&exit_code] {
        fmt::print(stderr, "urabench: this build has no segmentation (reconfigure with -DURABENCH_WITH_TORCH=ON "
                           "and LibTorch installed)\n");
        exit_code = 2;
      });
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const urabench::core::InputError& e) {
    fmt::print(stderr, "urabench: error: {}\n", e.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that the file system refuses (a symbolic-link loop, no permission) is
    // bad input, not a bug; the message names the path. Readers name most of these themselves.
    fmt::print(stderr, "urabench: error: {}: {}\n", e.path1().string(), e.code().message());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "urabench: internal error: {}\n", e.what());
    return 3;
  }
  return exit_code;
}
