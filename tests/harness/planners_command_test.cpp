// `urabench planners [--json]`: every registered planner is listed once with its kind and summary,
// its parameters are exactly those it reports as parameters() (what a manifest records), each with
// the default a planner built without overrides has, and numeric ones with the range its reader
// refuses values outside of.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "urabench/core/error.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/planners/urastar.hpp"
#include "urabench/replanning/registry.hpp"

namespace {

using urabench::testing::run_urabench;

nlohmann::json catalogue() {
  const auto r = run_urabench("planners --json");
  EXPECT_EQ(r.status, 0) << r.out;
  return nlohmann::json::parse(r.out);
}

const nlohmann::json& entry(const nlohmann::json& all, const std::string& name) {
  for (const auto& p : all) {
    if (p.at("name") == name) return p;
  }
  ADD_FAILURE() << name << " is not listed";
  static const nlohmann::json none;
  return none;
}

TEST(PlannersCommand, ListsEveryPlannerOnceWithItsKind) {
  const nlohmann::json all = catalogue();
  std::set<std::string> names;
  for (const auto& p : all) {
    EXPECT_TRUE(names.insert(p.at("name")).second) << p.at("name") << " twice";
    EXPECT_FALSE(p.at("summary").get<std::string>().empty());
  }
  for (const auto& n : urabench::planners::static_planner_names()) EXPECT_EQ(entry(all, n).at("kind"), "static") << n;
  for (const auto& n : urabench::replanning::replanner_names()) EXPECT_EQ(entry(all, n).at("kind"), "replanner") << n;
  EXPECT_EQ(names.size(),
            urabench::planners::static_planner_names().size() + urabench::replanning::replanner_names().size());
}

TEST(PlannersCommand, DefaultsAreThePlannersOwnAndEveryListedKeyIsAccepted) {
  const nlohmann::json all = catalogue();
  // The URA* defaults from its parameter struct, not from the command's output path.
  const urabench::planners::UraStarParams ura;
  std::map<std::string, nlohmann::json> by_name;
  for (const auto& q : entry(all, "urastar").at("parameters")) by_name[q.at("name")] = q;
  ASSERT_TRUE(by_name.contains("epsilon0"));
  EXPECT_DOUBLE_EQ(by_name["epsilon0"].at("default").get<double>(), ura.epsilon0);
  EXPECT_TRUE(by_name["epsilon0"].contains("range"));
  for (const auto& p : all) {
    const std::string name = p.at("name");
    for (const auto& q : p.at("parameters")) {
      ASSERT_FALSE(q.at("default").is_null()) << name << "." << q.at("name") << " is read but not reported";
      // Setting a listed key to its listed default is accepted (the key is read, the value in range).
      const nlohmann::json one{{q.at("name").get<std::string>(), q.at("default")}};
      if (p.at("kind") == "static") {
        EXPECT_NO_THROW(urabench::planners::make_static_planner(name, one)) << name << " " << one.dump();
      } else {
        EXPECT_NO_THROW(urabench::replanning::make_replanner(name, one)) << name << " " << one.dump();
      }
    }
  }
}

// Each parameter comes from its fields() declaration: a doc for every one, and for a named choice
// its accepted names, each of which the planner accepts while a name not listed is refused.
TEST(PlannersCommand, EveryParameterHasADocAndChoicesListTheirNames) {
  const nlohmann::json all = catalogue();
  std::size_t choices = 0;
  for (const auto& p : all) {
    const std::string name = p.at("name");
    for (const auto& q : p.at("parameters")) {
      EXPECT_FALSE(q.at("doc").get<std::string>().empty()) << name << "." << q.at("name");
      if (!q.contains("values")) continue;
      ++choices;
      const std::string key = q.at("name");
      EXPECT_FALSE(q.contains("range")) << name << "." << key;
      const auto build = [&](const nlohmann::json& value) {
        const nlohmann::json one{{key, value}};
        if (p.at("kind") == "static") {
          (void)urabench::planners::make_static_planner(name, one);
        } else {
          (void)urabench::replanning::make_replanner(name, one);
        }
      };
      for (const auto& v : q.at("values")) EXPECT_NO_THROW(build(v)) << name << "." << key << " = " << v;
      EXPECT_THROW(build("not-a-listed-value"), urabench::core::InputError) << name << "." << key;
    }
  }
  EXPECT_GT(choices, 10u);
  std::map<std::string, nlohmann::json> ura;
  for (const auto& q : entry(all, "urastar").at("parameters")) ura[q.at("name")] = q;
  ASSERT_TRUE(ura.contains("tie_breaking"));
  EXPECT_EQ(ura["tie_breaking"].at("values"), (nlohmann::json{"h", "authors"}));
  EXPECT_EQ(ura["tie_breaking"].at("default"), "h");
}

TEST(PlannersCommand, TextListsNamesParametersAndRanges) {
  const auto r = run_urabench("planners");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("urastar (static):"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("urdstar (replanner):"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("epsilon0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" in "), std::string::npos) << r.out;
}

}  // namespace
