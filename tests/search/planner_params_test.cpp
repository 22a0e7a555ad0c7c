// The parameter table: defaults agree with BowParams, ranges and types are enforced with
// messages naming params.<key>, and other planners' keys are ignored.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "io/problem.hpp"
#include "planners/planner_catalog.hpp"
#include "search/planner_params.hpp"
#include "util/input_error.hpp"

namespace bowc {
namespace {

BowParams parse(const nlohmann::json& j) { return parse_bow_params(params_from_json(j)); }

TEST(PlannerParams, DefaultsComeFromBowParams) {
  const BowParams d;
  const BowParams parsed = parse(nlohmann::json::object());
  EXPECT_EQ(parsed.window_s, d.window_s);
  EXPECT_EQ(parsed.acquisition_candidates, d.acquisition_candidates);
  for (const auto& spec : bow_param_table().specs()) {
    EXPECT_GE(spec.default_value, spec.min) << spec.name;
    EXPECT_LE(spec.default_value, spec.max) << spec.name;
  }
}

TEST(PlannerParams, CommitIsAThirdOfTheWindowUnlessSet) {
  EXPECT_DOUBLE_EQ(parse(nlohmann::json::object()).commit(), 1.0);
  EXPECT_DOUBLE_EQ(parse({{"window_s", 5.0}}).commit(), 5.0 / 3.0);
  EXPECT_DOUBLE_EQ(parse({{"window_s", 5.0}, {"commit_s", 0.7}}).commit(), 0.7);
  EXPECT_DOUBLE_EQ(BowParams{}.commit(), 1.0);  // code that builds BowParams directly agrees
}

TEST(PlannerParams, RangesTypesAndUnknownKeys) {
  const auto p = parse({{"window_s", 5.0}, {"workers", 4}, {"deterministic", true}, {"sst_selection_radius", 2}});
  EXPECT_EQ(p.window_s, 5.0);
  EXPECT_EQ(p.workers, 4);
  EXPECT_TRUE(p.deterministic);
  auto message = [](const nlohmann::json& j) {
    try {
      parse(j);
    } catch (const InputError& e) {
      return e.field() + ": " + e.what();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({{"workers", 1000}}), "params.workers: params.workers must be between 0 and 64 (got 1000)");
  EXPECT_EQ(message({{"workers", 2.5}}), "params.workers: params.workers must be an integer (got 2.5)");
  EXPECT_EQ(message({{"deterministic", 1}}), "params.deterministic: params.deterministic must be true or false (got 1)");
  EXPECT_EQ(message({{"window_s", "long"}}), "params.window_s: params.window_s must be a number, or true or false (got \"long\")");
  EXPECT_EQ(message({{"car_turn_round", "maybe"}}),
            "params.car_turn_round: params.car_turn_round must be a number, or true or false (got \"maybe\")");
  EXPECT_EQ(message({{"window_s", 1.0}, {"commit_s", 2.0}}), "params.commit_s: params.commit_s must not exceed params.window_s");
  EXPECT_EQ(message(nlohmann::json::array()), "params: params must be an object (got an array of 0)");
}

// The README's parameter list is prose, not generated: every parameter of every planner's
// table must at least be named there, so that adding one without documenting it fails.
TEST(PlannerParams, TheReadmeNamesEveryParameter) {
  std::ifstream in(std::string(BOWC_SOURCE_DIR) + "/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(readme.empty());
  for (const auto& planner : planner_catalog())
    for (const auto& spec : planner.params)
      EXPECT_NE(readme.find("`" + spec.name + "`"), std::string::npos) << planner.name << "'s " << spec.name << " is not in the README";
}

}  // namespace
}  // namespace bowc
