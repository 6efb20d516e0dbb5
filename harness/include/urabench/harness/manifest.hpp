#pragma once
// manifest.json: what produced a run (config, versions, machine, commit, seed). The runner adds the
// shard, status, source, planners with their effective parameters, and the experiment's identity
// (experiment_identity.hpp); RunDirectory::write_manifest writes it (atomically).
#include <filesystem>

#include <nlohmann/json.hpp>

namespace urabench::harness {

nlohmann::json build_manifest_base(const nlohmann::json& experiment, int threads);

}  // namespace urabench::harness
