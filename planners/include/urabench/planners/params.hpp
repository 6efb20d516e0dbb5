#pragma once
// Planner parameters: each declared once in its params struct's fields() (below), and read from
// JSON overrides (the config file or the command line) by ParamReader, refusing unknown keys and
// wrong types with a message that names the planner and the key.
#include <functional>
#include <memory>
#include <stdexcept>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/error.hpp"
#include "urabench/core/param_range.hpp"

namespace urabench::planners {

// Numbers are read through core::read_in_range: integers never wrap, and a parameter read with a
// range is refused outside it, naming the planner, the parameter, the value and the range.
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

// ---- Parameter declarations ------------------------------------------------------------------
// Each params struct declares every parameter once, in the manner of OMPL's
// ompl::base::ParamSet::declareParam, as a member template
//
//   template <class V> void fields(V& v) {
//     v.param("weight", weight, core::closed(1.0, 1e9), "one-line doc");    // a number in a range
//     v.param("corner_cutting", corner_cutting, "one-line doc");            // bool, string, any number
//     v.choice("tie_breaking", authors_ties, {{"h", false}, {"authors", true}}, "doc");  // named values
//     v.named("heuristic", heuristic, to_string, parse, "doc");            // an enum with its own names
//   }
//
// and three visitors walk it: read_params (the struct's `with`: overrides on top of the defaults,
// unknown keys refused), write_params (its `to_json`, the planner's parameters() that a manifest
// records and params_hash hashes) and describe_params (what `urabench planners` lists: default,
// range or values, doc). Key, member, range and doc are spelled once, so the three cannot drift.

// One named value of a choice parameter.
template <class T>
struct Named {
  const char* name;
  T value;
};
template <class T>
using Choices = std::vector<Named<T>>;

// What `urabench planners` shows of one parameter.
struct ParamDoc {
  std::string name;
  nlohmann::json default_value;
  std::string range;                // numbers: e.g. "[1, 1e+06]", "1..100000"; else empty
  std::vector<std::string> values;  // choices: the accepted names; else empty
  std::string doc;
};

namespace detail {

// "a" or "b" / "a", "b" or "c"
inline std::string quoted_alternatives(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += "\"" + names[i] + "\"";
  }
  return out;
}

template <class T>
std::string name_of(const std::string& key, const T& value, const Choices<T>& choices) {
  for (const auto& c : choices) {
    if (c.value == value) return c.name;
  }
  throw std::logic_error("parameter '" + key + "' holds a value that no choice names");
}

// Reads overrides through a ParamReader; the names of choices and enums are turned into values
// after ParamReader::finish (unknown keys are reported before a bad value), in declaration order.
class ReadVisitor {
 public:
  ReadVisitor(ParamReader& reader, std::string planner) : reader_(reader), planner_(std::move(planner)) {}

  template <class T>
  void param(const char* key, T& member, const char* /*doc*/) {
    reader_.read(key, member);
  }
  template <class T>
  void param(const char* key, T& member, const core::ParamRange<T>& range, const char* /*doc*/) {
    reader_.read(key, member, range);
  }
  template <class T>
  void choice(const char* key, T& member, const Choices<T>& choices, const char* /*doc*/) {
    auto name = std::make_shared<std::string>(name_of(key, member, choices));
    reader_.read(key, *name);
    deferred_.push_back([this, key, &member, choices, name] {
      std::vector<std::string> names;
      for (const auto& c : choices) {
        if (*name == c.name) {
          member = c.value;
          return;
        }
        names.emplace_back(c.name);
      }
      throw core::InputError(planner_ + ": " + key + " must be " + quoted_alternatives(names) + ", got \"" + *name +
                             "\"");
    });
  }
  template <class T, class ToString, class Parse>
  void named(const char* key, T& member, ToString to_string, Parse parse, const char* /*doc*/) {
    auto name = std::make_shared<std::string>(to_string(member));
    reader_.read(key, *name);
    deferred_.push_back([this, &member, parse, name] {
      try {
        member = parse(*name);
      } catch (const core::InputError& e) {
        throw core::InputError(planner_ + ": " + e.what());
      }
    });
  }
  void apply() {
    for (auto& f : deferred_) f();
  }

 private:
  ParamReader& reader_;
  std::string planner_;
  std::vector<std::function<void()>> deferred_;
};

class WriteVisitor {
 public:
  template <class T>
  void param(const char* key, const T& member, const char* /*doc*/) {
    out[key] = member;
  }
  template <class T>
  void param(const char* key, const T& member, const core::ParamRange<T>& /*range*/, const char* /*doc*/) {
    out[key] = member;
  }
  template <class T>
  void choice(const char* key, const T& member, const Choices<T>& choices, const char* /*doc*/) {
    out[key] = name_of(key, member, choices);
  }
  template <class T, class ToString, class Parse>
  void named(const char* key, const T& member, ToString to_string, Parse /*parse*/, const char* /*doc*/) {
    out[key] = to_string(member);
  }
  nlohmann::json out = nlohmann::json::object();
};

class DescribeVisitor {
 public:
  template <class T>
  void param(const char* key, const T& member, const char* doc) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      param(key, member, core::ParamRange<T>{}, doc);  // as ParamReader::read checks it
    } else {
      out.push_back({key, member, "", {}, doc});
    }
  }
  template <class T>
  void param(const char* key, const T& member, const core::ParamRange<T>& range, const char* doc) {
    out.push_back({key, member, range.describe(), {}, doc});
  }
  template <class T>
  void choice(const char* key, const T& member, const Choices<T>& choices, const char* doc) {
    std::vector<std::string> names;
    for (const auto& c : choices) names.emplace_back(c.name);
    out.push_back({key, name_of(key, member, choices), "", std::move(names), doc});
  }
  template <class T, class ToString, class Parse>
  void named(const char* key, const T& member, ToString to_string, Parse /*parse*/, const char* doc) {
    out.push_back({key, to_string(member), "", {}, doc});
  }
  std::vector<ParamDoc> out;
};

}  // namespace detail

// `base` with the overrides applied; core::InputError for an unknown key, a wrong type, a number
// outside its range or a name that is not one of a choice's. Cross-field checks are the caller's.
template <class Params>
Params read_params(Params base, const nlohmann::json& overrides, const std::string& planner) {
  ParamReader reader(overrides, planner);
  detail::ReadVisitor v(reader, planner);
  base.fields(v);
  reader.finish();
  v.apply();
  return base;
}

// The parameters as JSON: what parameters() reports and params_hash hashes.
template <class Params>
nlohmann::json write_params(const Params& p) {
  Params copy = p;  // fields() is one non-const template for all three visitors
  detail::WriteVisitor v;
  copy.fields(v);
  return std::move(v.out);
}

// Every declared parameter with `p`'s value as its default.
template <class Params>
std::vector<ParamDoc> describe_params(const Params& p) {
  Params copy = p;
  detail::DescribeVisitor v;
  copy.fields(v);
  return std::move(v.out);
}

// The number of ARA* passes of the schedule epsilon0, epsilon0 - step, ..., 1 (URA*, URD*'s tree)
// is at most this: it bounds the search loop up front, so that epsilon0 = 1e308 or
// epsilon_step = 1e-300 is refused instead of running until memory runs out. The paper's schedule
// (6.2, step 0.8) has 8 passes.
inline constexpr double kMaxAraPasses = 1000;
// Throws core::InputError naming the planner, both values and the pass count above kMaxAraPasses.
void check_ara_passes(double epsilon0, double epsilon_step, const std::string& planner);

}  // namespace urabench::planners
