// urabench: the command-line entry point. Each subcommand lives in its own file under commands/.
// LibTorch is not linked: `segment` and the `model` source live in the LibTorch module, loaded
// only by a process that runs `segment` or makes a `model` source (core/module.hpp).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string_view>
#include <filesystem>

#include "urabench/core/error.hpp"
#include "urabench/harness/commands.hpp"
#ifdef URABENCH_HAVE_TORCH
#include "modules/torch_module.hpp"
#include "urabench/core/module.hpp"
#include "urabench/datasets/probability_source.hpp"
#endif

namespace {

constexpr const char* kSegmentSummary = "Segmentation (U-Net, DeepLabV3+, ensemble): train, predict, eval";

#ifdef URABENCH_HAVE_TORCH
namespace torch_module = urabench::harness::torch_module;

// The subcommand argv names: the first argument that is not an option (the top-level options,
// --help and --version, take no value).
std::string_view subcommand_of(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') return argv[i];
  }
  return {};
}

// `segment`: the real command (from the module) when argv runs it, so that its own --help and
// options work; otherwise a placeholder that only lists it in `urabench --help`.
void add_segment(CLI::App& app, int& exit_code, int argc, char** argv) {
  if (subcommand_of(argc, argv) == "segment") {
    auto* add = urabench::core::module_function<torch_module::AddSegmentCommand>(torch_module::kName,
                                                                                torch_module::kAddSegmentCommand);
    add(app, exit_code);
    return;
  }
  app.add_subcommand("segment", kSegmentSummary)->prefix_command()->callback([] {
    throw std::logic_error("the segment placeholder ran: argv named no segment command");
  });
}

// `model` sources are made by the module, loaded by the first one made.
void register_model_source() {
  urabench::datasets::register_probability_source("model", [](const nlohmann::json& config) {
    static auto* const make = urabench::core::module_function<torch_module::MakeModelSource>(
        torch_module::kName, torch_module::kMakeModelSource);
    return std::unique_ptr<urabench::datasets::ProbabilitySource>(make(config));
  });
}
#endif

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"urabench: uncertainty-aware path planning benchmark (URA*, URD* and baselines)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "urabench 0.1.0");
  int exit_code = 0;
  try {
    urabench::harness::add_plan_command(app, exit_code);
    urabench::harness::add_run_command(app, exit_code);
    urabench::harness::add_synth_command(app, exit_code);
    urabench::harness::add_problems_command(app, exit_code);
    urabench::harness::add_figures_command(app, exit_code);
    urabench::harness::add_compare_command(app, exit_code);
    urabench::harness::add_merge_command(app, exit_code);
    urabench::harness::add_planners_command(app, exit_code);
#ifdef URABENCH_HAVE_TORCH
    register_model_source();
    add_segment(app, exit_code, argc, argv);
#else
    (void)kSegmentSummary;
    app.add_subcommand("segment", "Segmentation (unavailable: this build has no LibTorch)")
        ->prefix_command()
        ->callback([&exit_code] {
          fmt::print(stderr, "urabench: this build has no segmentation (reconfigure with -DURABENCH_WITH_TORCH=ON "
                             "and LibTorch installed)\n");
          exit_code = 2;
        });
#endif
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
