// libFuzzer target: experiment files (harness::load_experiment, TOML or JSON by the first byte),
// then what `urabench run` checks before any work: planner names and parameters, and the
// probability source. Everything must end in success or core::InputError.
#include <cstdint>

#include "input_file.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/harness/case_runners.hpp"
#include "urabench/harness/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool json = size > 0 && (data[0] == '{' || data[0] == '[');
  const auto path = urabench::fuzz::write_input(data, size, json ? ".json" : ".toml");
  try {
    const urabench::harness::Experiment e = urabench::harness::load_experiment(path);
    (void)urabench::harness::make_blueprints(e);
    (void)urabench::datasets::make_probability_source(e.source);
  } catch (const urabench::core::InputError&) {
  }
  return 0;
}
