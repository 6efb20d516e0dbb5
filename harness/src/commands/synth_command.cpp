// `urabench synth`: writes synthetic scenes in the generic layout (images/, masks/) so any tool, and
// urabench's own generic loader, can read them.
#include <fmt/format.h>

#include <memory>

#include "urabench/datasets/synthetic.hpp"
#include "urabench/harness/cli_parse.hpp"
#include "urabench/harness/commands.hpp"

namespace urabench::harness {
namespace {

struct SynthOptions {
  std::string out;
  int count = datasets::kDefaultSyntheticCount;
  int size = datasets::kSyntheticSceneSide;
  int height = 0;
  std::uint64_t seed = 0;
};

}  // namespace

void add_synth_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SynthOptions>();
  CLI::App* cmd = app.add_subcommand("synth", "Write synthetic aerial scenes and masks (images/, masks/)");
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->add_option("--count", o->count, "number of scenes")->default_val(o->count);
  cmd->add_option("--size", o->size, "scene width in pixels (and height unless --height)")->default_val(o->size);
  cmd->add_option("--height", o->height, "scene height in pixels (default: --size)");
  cmd->add_option("--seed", o->seed, "seed of the first scene; scene i uses seed+i and is named synthetic-<seed+i>")
      ->default_val(o->seed)
      ->check(CLI::Validator(check_seed_text, "SEED"));
  cmd->callback([o, &exit_code] {
    datasets::write_synthetic_dataset(o->out, o->count, o->size, o->height > 0 ? o->height : o->size, o->seed);
    fmt::print("wrote {} scenes to {} (images/, masks/)\n", o->count, o->out);
    exit_code = 0;
  });
}

}  // namespace urabench::harness
