#pragma once
// Strict reading of a probability-source config: unknown keys and wrong types are errors that
// name the source type and the key.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/error.hpp"

namespace urabench::datasets::detail {

inline void require_known_keys(const nlohmann::json& config, const std::vector<std::string>& keys,
                               const std::string& what) {
  if (!config.is_object()) throw core::InputError(fmt::format("{}: expected a JSON object, got {}", what, config.dump()));
  for (const auto& [key, value] : config.items()) {
    if (key != "type" && std::find(keys.begin(), keys.end(), key) == keys.end()) {
      throw core::InputError(fmt::format("{}: unknown key '{}' (known: {})", what, key, fmt::join(keys, ", ")));
    }
  }
}

inline void read_number(const nlohmann::json& config, const std::string& key, double& value, const std::string& what) {
  if (!config.contains(key)) return;
  const auto& v = config.at(key);
  if (!v.is_number()) throw core::InputError(fmt::format("{}: '{}' expected a number, got {}", what, key, v.dump()));
  value = v.get<double>();
}

inline void read_int(const nlohmann::json& config, const std::string& key, int& value, const std::string& what) {
  if (!config.contains(key)) return;
  const auto& v = config.at(key);
  if (!v.is_number_integer()) throw core::InputError(fmt::format("{}: '{}' expected an integer, got {}", what, key, v.dump()));
  value = v.get<int>();
}

inline void read_string(const nlohmann::json& config, const std::string& key, std::string& value, const std::string& what) {
  if (!config.contains(key)) return;
  const auto& v = config.at(key);
  if (!v.is_string()) throw core::InputError(fmt::format("{}: '{}' expected a string, got {}", what, key, v.dump()));
  value = v.get<std::string>();
}

}  // namespace urabench::datasets::detail
