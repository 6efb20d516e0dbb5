#pragma once
// Reads planner parameter overrides from JSON (the config file or the command line), refusing
// unknown keys and wrong types with a message that names the planner and the key.
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "urabench/core/error.hpp"

namespace urabench::planners {

class ParamReader {
 public:
  ParamReader(const nlohmann::json& overrides, std::string planner);

  template <class T>
  ParamReader& read(const std::string& key, T& value) {
    known_.insert(key);
    if (!overrides_.contains(key)) return *this;
    const auto& v = overrides_.at(key);
    try {
      if constexpr (std::is_same_v<T, bool>) {
        if (!v.is_boolean()) throw std::invalid_argument("expected true or false");
      } else if constexpr (std::is_integral_v<T>) {
        if (!v.is_number_integer()) throw std::invalid_argument("expected an integer");
        if constexpr (std::is_unsigned_v<T>) {
          if (v.get<long long>() < 0) throw std::invalid_argument("expected a non-negative integer");
        }
      } else if constexpr (std::is_floating_point_v<T>) {
        if (!v.is_number()) throw std::invalid_argument("expected a number");
      } else if constexpr (std::is_same_v<T, std::string>) {
        if (!v.is_string()) throw std::invalid_argument("expected a string");
      }
      value = v.get<T>();
    } catch (const std::exception& e) {
      throw core::InputError(planner_ + ": parameter '" + key + "': " + e.what() + ", got " + v.dump());
    }
    return *this;
  }

  // Throws unless every override key was read.
  void finish() const;

 private:
  nlohmann::json overrides_;
  std::string planner_;
  std::set<std::string> known_;
};

}  // namespace urabench::planners
