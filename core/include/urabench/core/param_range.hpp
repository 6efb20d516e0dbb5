#pragma once
// The values a numeric parameter may take, and the one checked read of a parameter from JSON (a
// config file, `--param key=value`, a probability-source table). Every planner, simulation and
// source parameter declares its range once: a planner's in its params struct's fields()
// (planners/params.hpp), with its name, default and doc, which `urabench planners` lists.
//
// Why a checked read: nlohmann's get<std::uint32_t>() wraps 4294967297 to 1 without a word, and a
// float such as 1e11 would be truncated into an int; an unbounded count is a loop that never ends.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "urabench/core/error.hpp"

namespace urabench::core {

template <class T>
struct ParamRange {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  T lo = std::numeric_limits<T>::lowest();
  T hi = std::numeric_limits<T>::max();
  bool lo_open = false, hi_open = false;  // (lo, ...] / [..., hi): the end itself is excluded

  // False for NaN and +/-Inf too: no parameter of urabench is meaningful at infinity.
  bool contains(T v) const {
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) return false;
    }
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  // "1..100000000" for integers, "[1, 1e+06]" or "(0, 1]" for real numbers.
  std::string describe() const {
    if constexpr (std::is_integral_v<T>) {
      return fmt::format("{}..{}", lo_open ? lo + 1 : lo, hi_open ? hi - 1 : hi);
    } else {
      return fmt::format("{}{}, {}{}", lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']');
    }
  }
};

// [lo, hi]
template <class T>
constexpr ParamRange<T> closed(T lo, T hi) {
  return {lo, hi, false, false};
}
// (lo, hi]: for step sizes, divisors and the like that must be positive.
template <class T>
constexpr ParamRange<T> above(T lo, T hi) {
  return {lo, hi, true, false};
}

// Reads `v` as a T within `range`. `where` names the parameter for the message, e.g.
// "urastar: parameter 'epsilon0'". Integers must be JSON integers that fit T (no wrap); real numbers
// any finite JSON number. Throws InputError: "<where> must be in 1..100000, got 4294967297",
// "<where>: expected an integer, got 1e+11".
template <class T>
T read_in_range(const nlohmann::json& v, const ParamRange<T>& range, const std::string& where) {
  T value{};
  if constexpr (std::is_integral_v<T>) {
    if (!v.is_number_integer()) throw InputError(fmt::format("{}: expected an integer, got {}", where, v.dump()));
    // Compare in the widest type first: the cast to T is what wraps.
    constexpr auto max = static_cast<std::uint64_t>(std::numeric_limits<T>::max());
    bool fits;
    if (v.is_number_unsigned()) {
      fits = v.get<std::uint64_t>() <= max;
    } else {
      const auto s = v.get<std::int64_t>();
      fits = s >= 0 ? static_cast<std::uint64_t>(s) <= max
                    : std::is_signed_v<T> && s >= static_cast<std::int64_t>(std::numeric_limits<T>::min());
    }
    if (!fits) throw InputError(fmt::format("{} must be in {}, got {}", where, range.describe(), v.dump()));
    value = v.get<T>();
  } else {
    if (!v.is_number()) throw InputError(fmt::format("{}: expected a number, got {}", where, v.dump()));
    value = static_cast<T>(v.get<double>());
  }
  if (!range.contains(value)) throw InputError(fmt::format("{} must be in {}, got {}", where, range.describe(), v.dump()));
  return value;
}

// The same check on a value already read (a default, or a field set by code), naming it alike.
template <class T>
void require_in_range(T value, const ParamRange<T>& range, const std::string& where) {
  if (!range.contains(value)) throw InputError(fmt::format("{} must be in {}, got {}", where, range.describe(), value));
}

}  // namespace urabench::core
