#pragma once
// Reads planner parameter overrides from JSON (the config file or the command line), refusing
// unknown keys and wrong types with a message that names the planner and the key.
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/error.hpp"
#include "urabench/core/param_range.hpp"

namespace urabench::planners {

// Numbers are read through core::read_in_range: integers never wrap, and a parameter read with a
// range (declared once, at its read in the planner's `with`) is refused outside it, naming the
// planner, the parameter, the value and the range.
// What `urabench planners` shows of a parameter: its key and, for a number, its declared range.
struct ParamDeclaration {
  std::string key;
  std::string range;  // e.g. "[1, 1e+06]", "1..100000"; empty for booleans and strings
};

// While one lives on a thread, every ParamReader on that thread records the keys it reads (once
// each, in reading order) with their ranges: building a planner with no overrides inside one lists
// what the planner accepts, from the reader itself, so the list cannot drift from what is read.
// Captures nest; a reader inside a dlopen'ed module (ompl-rrtstar) records into the module's own
// copy and is not seen.
class ParamDeclarationCapture {
 public:
  ParamDeclarationCapture();
  ~ParamDeclarationCapture();
  ParamDeclarationCapture(const ParamDeclarationCapture&) = delete;
  ParamDeclarationCapture& operator=(const ParamDeclarationCapture&) = delete;
  const std::vector<ParamDeclaration>& declarations() const { return declared_; }
  // Records into the innermost capture of this thread, if any.
  static void record(const std::string& key, std::string range);

 private:
  std::vector<ParamDeclaration> declared_;
  ParamDeclarationCapture* outer_;
};

class ParamReader {
 public:
  ParamReader(const nlohmann::json& overrides, std::string planner);

  // Booleans, strings, and numbers whose only bound is their type's.
  template <class T>
  ParamReader& read(const std::string& key, T& value) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      return read(key, value, core::ParamRange<T>{});
    } else {
      known_.insert(key);
      ParamDeclarationCapture::record(key, "");
      if (!overrides_.contains(key)) return *this;
      const auto& v = overrides_.at(key);
      if constexpr (std::is_same_v<T, bool>) {
        if (!v.is_boolean()) fail(key, "expected true or false", v);
      } else if constexpr (std::is_same_v<T, std::string>) {
        if (!v.is_string()) fail(key, "expected a string", v);
      }
      value = v.get<T>();
      return *this;
    }
  }

  // A number within `range`; the default (not overridden) value is checked too, so a default
  // outside its own declared range is caught by the first test that builds the planner.
  template <class T>
  ParamReader& read(const std::string& key, T& value, const core::ParamRange<T>& range) {
    known_.insert(key);
    ParamDeclarationCapture::record(key, range.describe());
    const std::string where = planner_ + ": parameter '" + key + "'";
    if (overrides_.contains(key)) {
      value = core::read_in_range(overrides_.at(key), range, where);
    } else {
      core::require_in_range(value, range, where);
    }
    return *this;
  }

  // Throws unless every override key was read.
  void finish() const;

 private:
  nlohmann::json overrides_;
  std::string planner_;
  std::set<std::string> known_;

  [[noreturn]] void fail(const std::string& key, const char* expected, const nlohmann::json& v) const {
    throw core::InputError(planner_ + ": parameter '" + key + "': " + expected + ", got " + v.dump());
  }
};

// The number of ARA* passes of the schedule epsilon0, epsilon0 - step, ..., 1 (URA*, URD*'s tree)
// is at most this: it bounds the search loop up front, so that epsilon0 = 1e308 or
// epsilon_step = 1e-300 is refused instead of running until memory runs out. The paper's schedule
// (6.2, step 0.8) has 8 passes.
inline constexpr double kMaxAraPasses = 1000;
// Throws core::InputError naming the planner, both values and the pass count above kMaxAraPasses.
void check_ara_passes(double epsilon0, double epsilon_step, const std::string& planner);

}  // namespace urabench::planners
