// Strict validation: each bad input is refused with a message that names the field.
#include <fstream>

#include <gtest/gtest.h>

#include "io/json_text.hpp"
#include "io/problem.hpp"
#include "support/problem_builder.hpp"
#include "support/test_paths.hpp"
#include "util/input_error.hpp"

namespace bowc {
namespace {

// Runs f, expecting an InputError whose message contains `needle` and whose field is `field`.
template <class F>
void expect_error(F&& f, const std::string& field, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one about " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << "message: " << e.what();
  }
}

TEST(ProblemValidation, AcceptsAWellFormedProblem) {
  const Problem p = test::make_problem({});
  EXPECT_EQ(p.model->name(), "unicycle");
  EXPECT_NEAR(p.start_clearance, 20.0 - 0.3, 1e-9);
  EXPECT_EQ(p.start_state().size(), 5);
}

TEST(ProblemValidation, NonFiniteNumbersNameTheirField) {
  const auto j = parse_json_text(R"({"start": [0, 0, NaN]})", "test");
  expect_error([&] { test::make_problem(j); }, "start[2]", "start[2] must be a finite number (got NaN)");
  const auto k = parse_json_text(R"({"goal": [Infinity, 0]})", "test");
  expect_error([&] { test::make_problem(k); }, "goal[0]", "must be a finite number");
  // 1e999 does not fit a double: refused at parse time, with the number quoted.
  expect_error([&] { parse_json_text(R"({"robot_radius": 1e999})", "test"); }, "", "number overflow parsing '1e999'");
}

TEST(ProblemValidation, MalformedJsonSaysWhere) {
  try {
    parse_json_text("{\"start\": [0, 0,\n  ]}", "p.json");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("malformed JSON in p.json"), std::string::npos) << m;
    EXPECT_NE(m.find("line 2"), std::string::npos) << m;
  }
  // A NaN inside a string is just text.
  EXPECT_EQ(parse_json_text(R"({"name": "NaN"})", "t")["name"], "NaN");
}

// Found by fuzz_trajectory: a key holding a NUL, echoed into the message, cut what() short
// (here to nothing). Control characters are written out instead.
TEST(ProblemValidation, ControlCharactersInEchoedKeysDoNotCutTheMessage) {
  std::string text = std::string("{\"a") + '\0' + "b\": " + std::string(100, '[');
  try {
    parse_json_text(text, "p.json");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("a\\u0000b[0][0][0][0][0]: JSON nested deeper than 64 levels in p.json", 0), 0u) << m;
  }
}

TEST(ProblemValidation, StartAndGoalMustBeFreeAndOnTheMap) {
  const nlohmann::json wall = {{"obstacles", {{{"type", "rect"}, {"min", {-1.0, -1.0}}, {"max", {0.12, 1.0}}}}}};
  expect_error([&] { test::make_problem({{"map", wall}}); }, "start", "start is inside an obstacle (clearance -0.42 m");
  expect_error([&] { test::make_problem({{"goal", {25, 0}}}); }, "goal", "goal is off the map");
  expect_error([&] { test::make_problem({{"map", wall}, {"start", {5, 5, 0}}, {"goal", {0, 0.5}}}); }, "goal",
               "goal is inside an obstacle");
}

TEST(ProblemValidation, ModelsAndLimits) {
  expect_error([&] { test::make_problem({{"model", "tank"}}); }, "model",
               "unknown model 'tank': expected unicycle, bicycle, quadrotor, unicycle1_v0, unicycle1_v1, unicycle1_v2, unicycle2_v0, car1_v0 or quad2d_v0");
  expect_error([&] { test::make_problem({{"model", "quadrotor"}, {"start", {0, 0, 1, 0}}}); }, "model",
               "moves in 3-D but the map is 2-D");
  expect_error([&] { test::make_problem({{"limits", {{"car", {{"v_max", 1}}}}}}); }, "limits.car", "unknown model 'car'");
  expect_error([&] { test::make_problem({{"limits", {{"unicycle", {{"v_max", "fast"}}}}}}); }, "limits.unicycle.v_max",
               "must be a finite number");
  const Problem p = test::make_problem({{"model", "bicycle"}, {"limits", {{"bicycle", {{"wheelbase", 0.5}}}}}});
  EXPECT_DOUBLE_EQ(p.model->limit("wheelbase"), 0.5);
}

TEST(ProblemValidation, ShapesAndRanges) {
  expect_error([&] { test::make_problem({{"start", {0, 0}}}); }, "start", "start must be an array of 3 numbers");
  expect_error([&] { test::make_problem({{"robot_radius", -1}}); }, "robot_radius", "must be positive");
  expect_error([&] { test::make_problem({{"time_limit_s", 31536000}}); }, "time_limit_s", "above the cap");
  expect_error([&] { test::make_problem({{"seed", -3}}); }, "seed", "non-negative integer");
  expect_error([&] { test::make_problem({{"params", 3}}); }, "params", "must be an object");
  expect_error([&] { test::make_problem({{"map", 3}}); }, "map", "must be a file path or a map object");
}

TEST(ProblemValidation, MissingMapFileAndImage) {
  const auto dir = test::temp_dir("problem");
  {
    std::ofstream(dir / "m.yaml") << "image: nothere.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.2\n";
  }
  WorldCache cache;
  nlohmann::json j = {{"map", "m.yaml"}, {"model", "unicycle"}, {"robot_radius", 0.2}, {"start", {1, 1, 0}},
                      {"goal", {2, 2}}, {"goal_radius", 0.3}};
  try {
    parse_problem(j, dir, {}, cache);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nothere.png"), std::string::npos) << e.what();
  }
  j["map"] = "absent.json";
  EXPECT_THROW(parse_problem(j, dir, {}, cache), InputError);
  std::filesystem::remove_all(dir);
}

TEST(ProblemValidation, EveryShippedDefaultProblemIsValid) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::maps_dir())) {
    const auto name = e.path().filename().string();
    if (name.size() < 13 || name.substr(name.size() - 13) != ".problem.json") continue;
    EXPECT_NO_THROW(load_problems(e.path(), {})) << name;
    ++n;
  }
  EXPECT_GE(n, 11) << "maps/ should ship at least the 11 maps of the foundation issue";
}

TEST(ProblemValidation, PaperProblemsAreValidWithEveryGroundModel) {
  auto dir = test::paper_maps_dir();
  if (!dir) GTEST_SKIP() << "../shared/paper-maps is absent";
  const auto loaded = load_problems(*dir / "problems.json", {});
  EXPECT_TRUE(loaded.is_set);
  EXPECT_EQ(loaded.problems.size(), 14u);  // 7 problems x {unicycle, bicycle}
  for (const auto& p : loaded.problems) EXPECT_GE(p.start_clearance, 0.0) << p.name;
}

}  // namespace
}  // namespace bowc
