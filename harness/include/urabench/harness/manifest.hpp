#pragma once
// manifest.json: what produced a run (config, versions, machine, commit, seed), rewritten atomically.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace urabench::harness {

nlohmann::json build_manifest_base(const nlohmann::json& experiment, int threads);
void write_manifest(const std::filesystem::path& dir, const nlohmann::json& manifest);

}  // namespace urabench::harness
