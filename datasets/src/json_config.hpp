#pragma once
// Strict reading of a probability-source config: unknown keys and wrong types are errors that
// name the source type and the key.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/error.hpp"
#include "urabench/core/param_range.hpp"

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

// A number within its declared range (core::read_in_range: integers never wrap, reals are finite).
template <class T>
void read_number(const nlohmann::json& config, const std::string& key, T& value, const core::ParamRange<T>& range,
                 const std::string& what) {
  if (!config.contains(key)) return;
  const auto& v = config.at(key);
  const bool integral = std::is_integral_v<T>;
  if (integral ? !v.is_number_integer() : !v.is_number()) {
    throw core::InputError(
        fmt::format("{}: '{}' expected {}, got {}", what, key, integral ? "an integer" : "a number", v.dump()));
  }
  value = core::read_in_range(v, range, fmt::format("{}: '{}'", what, key));
}

inline void read_string(const nlohmann::json& config, const std::string& key, std::string& value, const std::string& what) {
  if (!config.contains(key)) return;
  const auto& v = config.at(key);
  if (!v.is_string()) throw core::InputError(fmt::format("{}: '{}' expected a string, got {}", what, key, v.dump()));
  value = v.get<std::string>();
}

}  // namespace urabench::datasets::detail
