// The planning server against a real process on loopback: every endpoint, a table of bad
// input, concurrency and capacity, asynchronous runs read over WebSocket (order of events,
// the final trajectory's feasibility), late clients, pause/step, cancel and SIGTERM.
#include <cmath>
#include <fstream>
#include <future>
#include <map>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "api_server.hpp"
#include "io/json_text.hpp"
#include "io/problem.hpp"
#include "core/trajectory.hpp"
#include "io/trajectory_json.hpp"
#include "metrics/feasibility.hpp"
#include "support/server_process.hpp"
#include "support/test_paths.hpp"
#include "world/world_test_support.hpp"

namespace bowc {
namespace {

using test::http;
using test::read_stream;
using test::ServerProcess;

std::string small_problem(const std::string& planner = "bowconnect", double limit = 10.0, int seed = 1) {
  return test::wall_problem(planner, limit, seed);
}

// The same on a built-in map (by name).
std::string bugtrap_problem_text(const std::string& planner = "bowconnect") {
  return nlohmann::json({{"map", "bugtrap"}, {"model", "unicycle"}, {"robot_radius", 0.3}, {"start", {10.5, 10.0, 0.0}},
                         {"goal", {17.5, 10.0}}, {"goal_radius", 0.3}, {"time_limit_s", 20.0}, {"planner", planner}})
      .dump();
}

// The goal walled in: no planner can solve it, so runs last their whole time limit.
std::string unsolvable_problem(double limit, bool deterministic = false) {
  return test::walled_off_problem(limit, deterministic).dump();
}

// The problem a request describes, loaded here, to check answers with our own checker.
Problem problem_of(const std::string& body) {
  nlohmann::json j = nlohmann::json::parse(body);
  if (j["map"].is_string()) j["map"] = j["map"].get<std::string>() + ".map.json";
  WorldCache cache;
  return parse_problem(j, test::maps_dir(), {}, cache);
}

void expect_feasible(const nlohmann::json& traj, const std::string& body = small_problem()) {
  const Problem p = problem_of(body);
  const Trajectory t = trajectory_from_json(traj, *p.model);
  const auto rep = check_feasibility(p, t);
  EXPECT_TRUE(rep.ok) << (rep.reasons.empty() ? "" : rep.reasons.front());
}

class Api : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new ServerProcess({"--max-plans", "32", "--http-threads", "40"}); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  static int port() { return server_->http_port(); }
  static inline ServerProcess* server_ = nullptr;
};

TEST_F(Api, InformationEndpoints) {
  auto h = http(port(), "GET", "/api/health");
  ASSERT_EQ(h.status, 200);
  EXPECT_EQ(h.json()["status"], "ok");

  auto c = http(port(), "GET", "/api/config");
  ASSERT_EQ(c.status, 200);
  EXPECT_EQ(c.json()["ws_url"], "ws://127.0.0.1:" + std::to_string(server_->ws_port()));

  auto maps = http(port(), "GET", "/api/maps").json();
  ASSERT_TRUE(maps.is_array());
  bool has_bugtrap = false;
  for (const auto& m : maps) has_bugtrap |= m["name"] == "bugtrap";
  EXPECT_TRUE(has_bugtrap);

  auto m = http(port(), "GET", "/api/maps/quad-1");
  ASSERT_EQ(m.status, 200);
  EXPECT_EQ(m.json()["dimension"], 3);
  EXPECT_EQ(m.json()["problem"]["map"], "quad-1");
  auto img = http(port(), "GET", "/api/maps/bugtrap/image.png");
  ASSERT_EQ(img.status, 200);
  EXPECT_EQ(img.content_type, "image/png");
  EXPECT_EQ(img.body.substr(1, 3), "PNG");

  auto models = http(port(), "GET", "/api/models").json();
  ASSERT_EQ(models.size(), 9u);  // ours, then Dynobench's systems
  EXPECT_EQ(models[0]["state_names"].size(), 5u);
  int offered = 0;
  for (const auto& model : models) offered += model["default_for_maps"].get<bool>();
  EXPECT_EQ(offered, 3);  // the studio offers our own three on our maps
  for (const auto& model : models) EXPECT_DOUBLE_EQ(model["dt"].get<double>(), model["name"] == "quad2d_v0" ? 0.01 : 0.1);
  for (const auto& model : models) {
    EXPECT_EQ(model["control_units"].size(), model["control_names"].size()) << model["name"];
    for (std::size_t i = 0; i < model["control_names"].size(); ++i)
      EXPECT_LT(model["control_lower"][i].get<double>(), model["control_upper"][i].get<double>()) << model["name"];
  }

  auto planners = http(port(), "GET", "/api/planners").json();
  std::vector<std::string> names;
  for (const auto& p : planners) names.push_back(p["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"bowconnect", "bow", "rrt", "sst", "est", "kpiece", "pdst"}));
  EXPECT_TRUE(planners[0]["supports_pause"].get<bool>());
  EXPECT_FALSE(planners[0]["params"].empty());
  // A parameter's applies_to names capabilities the models report; the car parameters apply
  // to the bicycle, not the unicycle.
  int conditional = 0;
  for (const auto& p : planners)
    for (const auto& spec : p["params"])
      for (const auto& [capability, value] : spec["applies_to"].items()) {
        ++conditional;
        for (const auto& model : models) EXPECT_TRUE(model["capabilities"].contains(capability)) << spec["name"] << ": " << capability;
      }
  EXPECT_GE(conditional, 6);
  // Each parameter's type is its member's: a checkbox for a boolean, whole numbers for an integer.
  std::map<std::string, nlohmann::json> spec_of;
  for (const auto& spec : planners[0]["params"]) spec_of[spec["name"]] = spec;
  EXPECT_EQ(spec_of["guidance"]["type"], "boolean");
  EXPECT_EQ(spec_of["guidance"]["default"], true);
  EXPECT_EQ(spec_of["workers"]["type"], "integer");
  EXPECT_TRUE(spec_of["workers"]["default"].is_number_integer());
  EXPECT_EQ(spec_of["window_s"]["type"], "number");
  // aim_room is for robots that move along their heading: shown for the unicycle, not the quadrotor.
  EXPECT_EQ(spec_of["aim_room"]["applies_to"], nlohmann::json({{"holonomic", false}}));
  EXPECT_EQ(models[0]["name"], "unicycle");
  EXPECT_TRUE(models[0]["capabilities"]["turns_in_place"].get<bool>());
  EXPECT_FALSE(models[1]["capabilities"]["turns_in_place"].get<bool>());
}

// openapi.json lists exactly the routes the server has.
TEST_F(Api, OpenApiDescribesEveryRouteAndNoOther) {
  auto r = http(port(), "GET", "/api/openapi.json");
  ASSERT_EQ(r.status, 200);
  const auto spec = r.json();
  EXPECT_EQ(spec["openapi"].get<std::string>().substr(0, 2), "3.");
  std::set<std::pair<std::string, std::string>> documented, served;
  for (const auto& [path, ops] : spec["paths"].items())
    for (const auto& [method, op] : ops.items()) documented.insert({method, path});
  for (const auto& route : server::api_routes()) served.insert({route.method, route.path});
  EXPECT_EQ(documented, served);
  // And each is really routed: no generic "no such endpoint" for any of them.
  for (const auto& [method, path] : served) {
    std::string p = path;
    for (auto [from, to] : {std::pair<std::string, std::string>{"{name}", "bugtrap"}, {"{id}", "0123abcd"}, {"{index}", "0"}})
      if (auto k = p.find(from); k != std::string::npos) p.replace(k, from.size(), to);
    const auto reply = http(port(), method == "get" ? "GET" : method == "delete" ? "DELETE" : "POST", p, "{}");
    ASSERT_NE(reply.status, 0) << path;
    if (reply.status == 404) {
      EXPECT_NE(reply.json()["error"]["code"], "not_found") << method << " " << path << " as " << p;
    }
  }
}

// The studio's 3-D view draws mesh obstacles from these: each named mesh of a built-in map
// (STL in quad-1, OBJ in quad-3) as triangles inside the map's bounds; nothing else.
TEST_F(Api, MeshObstaclesOfBuiltInMapsAsTriangles) {
  int meshes = 0;
  for (const std::string name : {"quad-1", "quad-3"}) {
    const auto map = read_json_file(test::maps_dir() / (name + ".map.json"));
    const auto& lo = map["bounds"]["min"];
    const auto& hi = map["bounds"]["max"];
    for (std::size_t i = 0; i < map["obstacles"].size(); ++i) {
      const auto r = http(port(), "GET", "/api/maps/" + name + "/obstacles/" + std::to_string(i) + "/mesh");
      if (map["obstacles"][i]["type"] != "mesh") {
        EXPECT_EQ(r.status, 404) << name << " " << i;
        EXPECT_EQ(r.json()["error"]["code"], "not_a_mesh");
        continue;
      }
      ++meshes;
      ASSERT_EQ(r.status, 200) << r.body;
      const auto j = r.json();
      EXPECT_EQ(j["path"], map["obstacles"][i]["path"]);
      const auto& xyz = j["positions"];
      ASSERT_GT(j["triangles"].get<int>(), 3);
      ASSERT_EQ(xyz.size(), 9 * j["triangles"].get<std::size_t>());
      for (std::size_t k = 0; k < xyz.size(); ++k) {
        EXPECT_GE(xyz[k].get<double>(), lo[k % 3].get<double>() - 1e-9);
        EXPECT_LE(xyz[k].get<double>(), hi[k % 3].get<double>() + 1e-9);
      }
    }
  }
  EXPECT_EQ(meshes, 3);
  EXPECT_EQ(http(port(), "GET", "/api/maps/quad-3/obstacles/100000/mesh").json()["error"]["code"], "not_a_mesh");
  EXPECT_EQ(http(port(), "GET", "/api/maps/bugtrap/obstacles/0/mesh").json()["error"]["code"], "not_a_mesh");
  EXPECT_EQ(http(port(), "GET", "/api/maps/nowhere/obstacles/0/mesh").json()["error"]["code"], "unknown_map");
  EXPECT_EQ(http(port(), "GET", "/api/maps/quad-1/obstacles/..%2F..%2Fetc/mesh").status, 404);
}

TEST_F(Api, SyncPlanReturnsAFeasibleTrajectory) {
  // A built-in map by name.
  auto r = http(port(), "POST", "/api/plan", bugtrap_problem_text());
  ASSERT_EQ(r.status, 200) << r.body;
  const auto j = r.json();
  ASSERT_TRUE(j["solved"].get<bool>()) << j.value("message", "");
  EXPECT_TRUE(j.contains("metrics"));
  EXPECT_TRUE(j["stats"].contains("workers"));
  expect_feasible(j, bugtrap_problem_text());
  // The baselines too, on an inline map. OMPL's samplers draw from a process-wide generator
  // that a request's seed does not reach, and under CI's load KPIECE has used up its 10 s
  // once: up to three seeds each, and every answer that says solved must be feasible.
  for (const std::string planner : {"rrt", "kpiece"}) {
    bool solved = false;
    for (int seed = 1; seed <= 3 && !solved; ++seed) {
      auto b = http(port(), "POST", "/api/plan", small_problem(planner, 10.0, seed));
      ASSERT_EQ(b.status, 200);
      solved = b.json()["solved"].get<bool>();
      if (solved) expect_feasible(b.json());
    }
    EXPECT_TRUE(solved) << planner << " solved none of three seeds";
  }
}

struct BadCase {
  std::string name, body;
  int status;
  std::string field;  // expected error.field ("" = any)
};

TEST_F(Api, BadInputGetsAClearErrorNeverA500) {
  const nlohmann::json good = nlohmann::json::parse(bugtrap_problem_text());
  auto with = [&](const std::string& key, const nlohmann::json& v) {
    nlohmann::json j = good;
    j[key] = v;
    return j.dump();
  };
  const std::vector<BadCase> cases = {
      {"malformed JSON", "{\"map\": ", 400, ""},
      {"not an object", "[1, 2]", 400, ""},
      {"wrong type", with("robot_radius", "big"), 400, "robot_radius"},
      {"NaN", R"({"map": "bugtrap", "model": "unicycle", "robot_radius": NaN, "start": [10.5, 10, 0], "goal": [17.5, 10], "goal_radius": 0.3})", 400, "robot_radius"},
      {"huge number", R"({"map": "bugtrap", "model": "unicycle", "robot_radius": 1e999, "start": [10.5, 10, 0], "goal": [17.5, 10], "goal_radius": 0.3})", 400, ""},
      {"unknown planner", with("planner", "astar"), 422, "planner"},
      {"start in collision", with("start", {5.25, 13.0, 0.0}), 422, "start"},
      {"goal off the map", with("goal", {50.0, 10.0}), 422, "goal"},
      {"time limit of a year", with("time_limit_s", 3.15e7), 422, "time_limit_s"},
      {"too many workers", with("params", {{"workers", 64}}), 422, "params.workers"},
      {"bad parameter", with("params", {{"window_s", -1}}), 422, "params.window_s"},
      {"misspelt parameter", with("params", {{"windw_s", 2}}), 422, "params.windw_s"},
      {"parameter of the wrong type", with("params", {{"window_s", "long"}}), 400, "params.window_s"},
      {"missing map", with("map", "atlantis"), 404, "map"},
      {"path traversal", with("map", "../maps/bugtrap"), 404, "map"},
      {"absolute path", with("map", "/etc/passwd"), 404, "map"},
      {"huge inline map", with("map", {{"dimension", 2}, {"bounds", {{"min", {0, 0}}, {"max", {1000, 1000}}}}, {"sdf_resolution", 0.01}, {"obstacles", nlohmann::json::array()}}), 422, "map.sdf_resolution"},
      {"inline occupancy file", with("map", {{"dimension", 2}, {"bounds", {{"min", {0, 0}}, {"max", {20, 20}}}}, {"occupancy", "../../etc/x.yaml"}}), 422, "map.occupancy"},
      {"huge inline occupancy", with("map", {{"dimension", 2}, {"bounds", {{"min", {0, 0}}, {"max", {20, 20}}}}, {"occupancy", {{"resolution", 0.001}, {"origin", {0, 0}}, {"width", 20000}, {"height", 20000}, {"runs", {400000000}}}}}), 422, "map.occupancy"},
      {"bad inline occupancy", with("map", {{"dimension", 2}, {"bounds", {{"min", {0, 0}}, {"max", {20, 20}}}}, {"occupancy", {{"resolution", 0.5}, {"origin", {0, 0}}, {"width", 40}, {"height", 40}, {"runs", {1500}}}}}), 422, "map.occupancy.runs"},
      {"inline mesh", with("map", {{"dimension", 3}, {"bounds", {{"min", {0, 0, 0}}, {"max", {10, 10, 4}}}}, {"obstacles", {{{"type", "mesh"}, {"path", "/etc/passwd"}}}}}), 422, "map.obstacles[0]"},
  };
  for (const auto& c : cases) {
    const auto r = http(port(), "POST", "/api/plan", c.body);
    EXPECT_EQ(r.status, c.status) << c.name << ": " << r.body;
    ASSERT_FALSE(r.body.empty()) << c.name;
    const auto e = r.json();
    ASSERT_TRUE(e.contains("error")) << c.name;
    EXPECT_FALSE(e["error"]["message"].get<std::string>().empty()) << c.name;
    if (!c.field.empty()) {
      EXPECT_EQ(e["error"]["field"], c.field) << c.name << ": " << r.body;
    }
  }
  // A body over the cap is 413; unknown runs 404; the server is still fine afterwards.
  EXPECT_EQ(http(port(), "POST", "/api/plan", std::string(9 * 1024 * 1024, ' ')).status, 413);
  EXPECT_EQ(http(port(), "GET", "/api/runs/deadbeef").status, 404);
  EXPECT_EQ(http(port(), "GET", "/api/maps/..%2F..%2Fetc").status, 404);
  EXPECT_EQ(http(port(), "GET", "/api/health").status, 200);
}

// The studio's uploaded and painted maps: cells inline (inline_occupancy.hpp). A wall of
// cells across x = 0 with one gap at y in [2, 4]: the path must go through the gap.
TEST_F(Api, InlineOccupancyCellsArePlannedAround) {
  const int n = 60;  // 0.2 m cells over [-6, 6]^2
  std::vector<int> occupied(n * n, 0);
  for (int row = 0; row < n; ++row) {
    const double y = 6.0 - (row + 0.5) * 0.2;  // row 0 is the top
    if (y > 2.0 && y < 4.0) continue;
    for (int col = 28; col < 32; ++col) occupied[row * n + col] = 1;
  }
  nlohmann::json runs = nlohmann::json::array();
  int current = 0, count = 0;
  for (int o : occupied) {
    if (o == current) { ++count; continue; }
    runs.push_back(count);
    current = o;
    count = 1;
  }
  runs.push_back(count);
  nlohmann::json problem = nlohmann::json::parse(small_problem());
  problem["map"] = {{"dimension", 2},
                    {"bounds", {{"min", {-6, -6}}, {"max", {6, 6}}}},
                    {"occupancy", {{"resolution", 0.2}, {"origin", {-6, -6}}, {"width", n}, {"height", n}, {"runs", runs}}}};
  const auto r = http(port(), "POST", "/api/plan", problem.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  const auto j = r.json();
  ASSERT_TRUE(j["solved"].get<bool>()) << j.value("message", "");
  expect_feasible(j, problem.dump());
  bool through_gap = false;
  for (const auto& st : j["states"])
    if (std::abs(st[0].get<double>()) < 0.2) through_gap = through_gap || (st[1].get<double>() > 2.0 && st[1].get<double>() < 4.0);
  EXPECT_TRUE(through_gap);
}

// ROS maps in the maps folder are editable in the studio through their cells: the route
// gives the map as an inline one, and planning in that inline map is planning in the file
// (same deterministic answer).
TEST(ApiOccupancy, BuiltInRosMapsAsInlineCells) {
  namespace fs = std::filesystem;
  const fs::path dir = test::temp_dir("apiocc");
  const int w = 60, h = 40;  // 0.2 m cells: 12 x 8 m, a wall with a door
  std::vector<std::uint8_t> px(w * h, 255);
  for (int r = 0; r < h; ++r)
    if (r < 14 || r > 22) px[r * w + 30] = px[r * w + 31] = 0;
  test::write_pgm(dir / "room.pgm", w, h, px);
  test::write_ros_yaml(dir / "room.yaml", "room.pgm", 0.2, 0.0, 0.0);
  test::write_json(dir / "combo.map.json", {{"bounds", {{"min", {0.5, 0.5}}, {"max", {11.5, 7.5}}}},
                                            {"obstacles", {{{"type", "circle"}, {"center", {3, 6}}, {"radius", 0.5}}}},
                                            {"occupancy", "room.yaml"}});
  test::write_json(dir / "plain.map.json", {{"bounds", {{"min", {0, 0}}, {"max", {5, 5}}}}, {"obstacles", nlohmann::json::array()}});
  ServerProcess server({"--maps", dir.string()});
  const int port = server.http_port();
  const auto room = http(port, "GET", "/api/maps/room/occupancy");
  ASSERT_EQ(room.status, 200) << room.body;
  const auto r = room.json();
  EXPECT_EQ(r["bounds"]["min"], nlohmann::json({0.0, 0.0}));
  EXPECT_NEAR(r["bounds"]["max"][0].get<double>(), 12.0, 1e-12);
  EXPECT_NEAR(r["bounds"]["max"][1].get<double>(), 8.0, 1e-12);
  EXPECT_EQ(r["occupancy"]["width"], w);
  long long cells = 0, occupied = 0;
  for (std::size_t k = 0; k < r["occupancy"]["runs"].size(); ++k) {
    cells += r["occupancy"]["runs"][k].get<long long>();
    if (k % 2) occupied += r["occupancy"]["runs"][k].get<long long>();
  }
  EXPECT_EQ(cells, w * h);
  EXPECT_EQ(occupied, 2 * (h - 9));
  // The map's details carry its extent too (the studio sizes its view by it).
  EXPECT_NEAR(http(port, "GET", "/api/maps/room").json()["bounds"]["max"][0].get<double>(), 12.0, 1e-12);
  const auto combo = http(port, "GET", "/api/maps/combo/occupancy").json();
  EXPECT_EQ(combo["obstacles"].size(), 1u);
  EXPECT_EQ(combo["occupancy"]["runs"], r["occupancy"]["runs"]);
  EXPECT_EQ(http(port, "GET", "/api/maps/plain/occupancy").json()["error"]["code"], "no_occupancy");
  EXPECT_EQ(http(port, "GET", "/api/maps/nowhere/occupancy").json()["error"]["code"], "unknown_map");

  nlohmann::json problem = {{"model", "unicycle"}, {"robot_radius", 0.3}, {"start", {2, 4, 0}}, {"goal", {10, 4}},
                            {"goal_radius", 0.4}, {"time_limit_s", 10.0}, {"seed", 3}, {"params", {{"deterministic", true}}}};
  problem["map"] = "room";
  const auto by_name = http(port, "POST", "/api/plan", problem.dump());
  nlohmann::json inline_map = r;
  inline_map.erase("map");
  problem["map"] = inline_map;
  const auto by_cells = http(port, "POST", "/api/plan", problem.dump());
  ASSERT_EQ(by_name.status, 200) << by_name.body;
  ASSERT_EQ(by_cells.status, 200) << by_cells.body;
  ASSERT_TRUE(by_name.json()["solved"].get<bool>());
  EXPECT_EQ(by_cells.json()["states"], by_name.json()["states"]);
  expect_feasible(by_cells.json(), problem.dump());
}

TEST_F(Api, ThirtyTwoConcurrentPlans) {
  std::vector<std::future<test::HttpReply>> replies;
  for (int i = 0; i < 32; ++i)
    replies.push_back(std::async(std::launch::async, [i] {
      return http(port(), "POST", "/api/plan", small_problem(i % 2 ? "bow" : "bowconnect", 10.0, i + 1));
    }));
  int solved = 0;
  for (auto& f : replies) {
    const auto r = f.get();
    ASSERT_EQ(r.status, 200) << r.body;
    if (r.json()["solved"].get<bool>()) {
      ++solved;
      expect_feasible(r.json());
    }
  }
  EXPECT_EQ(solved, 32);
}

TEST_F(Api, RunStreamsItsEventsInOrderAndEndsWithAFeasibleTrajectory) {
  auto c = http(port(), "POST", "/api/runs", small_problem());
  ASSERT_EQ(c.status, 201) << c.body;
  const std::string id = c.json()["id"];
  const auto s = read_stream(server_->ws_port(), "/runs/" + id);
  ASSERT_TRUE(s.upgraded);
  EXPECT_EQ(s.close_code, 1000);
  ASSERT_GE(s.messages.size(), 3u);
  EXPECT_EQ(s.messages.front()["type"], "run");
  EXPECT_EQ(s.messages.back()["type"], "done");
  std::set<std::string> types;
  double last_t = -1;
  int solution_at = -1;
  for (std::size_t i = 0; i < s.messages.size(); ++i) {
    const auto& m = s.messages[i];
    types.insert(m["type"]);
    EXPECT_GE(m["t"].get<double>(), last_t);
    last_t = m["t"];
    if (m["type"] == "solution") solution_at = static_cast<int>(i);
  }
  EXPECT_TRUE(types.count("tree") && types.count("window")) << "no tree or window events";
  EXPECT_GT(solution_at, 0);
  // Frames are numbered by their first message, contiguously.
  std::size_t next = 0;
  for (const auto& f : s.frames) {
    EXPECT_EQ(f["first"].get<std::size_t>(), next);
    next += f["messages"].size();
  }
  const auto& done = s.messages.back();
  ASSERT_TRUE(done["solved"].get<bool>()) << done.dump().substr(0, 300);
  expect_feasible(done["trajectory"]);
  // Windows carry their candidates and the GP maps (12 x 12 by default).
  int windows = 0, with_grid = 0;
  for (const auto& m : s.messages)
    if (m["type"] == "window") {
      ++windows;
      EXPECT_FALSE(m["candidates"].empty());
      if (m.contains("grid")) {
        ++with_grid;
        EXPECT_EQ(m["grid"]["reward_mean"].size(), 144u);
        EXPECT_EQ(m["grid"]["acquisition"].size(), 144u);
      }
    }
  EXPECT_GT(windows, 0);
  EXPECT_EQ(with_grid, windows);
  // The status endpoint has the result; the tree endpoint every edge.
  const auto st = http(port(), "GET", "/api/runs/" + id).json();
  EXPECT_EQ(st["status"], "done");
  expect_feasible(st["trajectory"]);
  const auto tree = http(port(), "GET", "/api/runs/" + id + "/tree").json();
  EXPECT_FALSE(tree["workers"].empty());

  // A late client gets the whole history, the same as the first.
  const auto late = read_stream(server_->ws_port(), "/runs/" + id);
  EXPECT_EQ(late.messages.size(), s.messages.size());
  // An unknown run's stream says so and closes.
  const auto none = read_stream(server_->ws_port(), "/runs/ffff");
  ASSERT_EQ(none.messages.size(), 1u);
  EXPECT_EQ(none.messages[0]["type"], "error");
}

TEST_F(Api, PausedRunStepsOneWindowPerWorkerThenResumes) {
  nlohmann::json j = nlohmann::json::parse(small_problem("bowconnect", 5.0, 3));
  j["params"] = {{"deterministic", true}, {"workers", 2}};
  j["paused"] = true;
  auto c = http(port(), "POST", "/api/runs", j.dump());
  ASSERT_EQ(c.status, 201) << c.body;
  const std::string id = c.json()["id"];
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  auto st = http(port(), "GET", "/api/runs/" + id).json();
  EXPECT_EQ(st["status"], "paused");
  const std::size_t before = st["events"];
  EXPECT_EQ(http(port(), "POST", "/api/runs/" + id + "/step").status, 200);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  st = http(port(), "GET", "/api/runs/" + id).json();
  EXPECT_EQ(st["status"], "paused");
  EXPECT_GT(st["events"].get<std::size_t>(), before);  // the two windows (and their edges) happened
  EXPECT_EQ(http(port(), "POST", "/api/runs/" + id + "/resume").status, 200);
  for (int i = 0; i < 100 && st["status"] != "done"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    st = http(port(), "GET", "/api/runs/" + id).json();
  }
  EXPECT_EQ(st["status"], "done");
  ASSERT_TRUE(st["solved"].get<bool>());
  expect_feasible(st["trajectory"]);
  EXPECT_EQ(http(port(), "POST", "/api/runs/" + id + "/pause").status, 409);  // finished
  // The ~0.5 s spent paused is not planning time; the wall time includes it.
  EXPECT_GE(st["paused_s"].get<double>(), 0.45);
  EXPECT_GE(st["wall_time_s"].get<double>(), st["planning_time_s"].get<double>() + 0.45);
  EXPECT_LT(st["planning_time_s"].get<double>(), st["wall_time_s"].get<double>() - 0.45 + 0.05);
  const auto s = read_stream(server_->ws_port(), "/runs/" + id);
  ASSERT_FALSE(s.messages.empty());
  const auto& done = s.messages.back();
  ASSERT_EQ(done["type"], "done");
  EXPECT_EQ(done["planning_time_s"], st["planning_time_s"]);
  EXPECT_EQ(done["wall_time_s"], st["wall_time_s"]);
  EXPECT_GE(done["paused_s"].get<double>(), 0.45);
}

// Teaching from a terminal: `curl -X POST .../step` sends no body and no Content-Length. It is
// answered at once; an unknown run of any spelling is 404; POST .../cancel cancels.
TEST_F(Api, RunControlsFromPlainCurl) {
  nlohmann::json j = nlohmann::json::parse(unsolvable_problem(30.0));
  j["paused"] = true;
  auto c = http(port(), "POST", "/api/runs", j.dump());
  ASSERT_EQ(c.status, 201) << c.body;
  const std::string id = c.json()["id"];
  auto bare = [&](const std::string& path) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = test::raw_http(port(), "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nUser-Agent: curl/7.88.1\r\n"
                                          "Accept: */*\r\nConnection: close\r\n\r\n", 10.0);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0) << path;
    return r;
  };
  EXPECT_EQ(bare("/api/runs/" + id + "/step").status, 200);
  EXPECT_EQ(bare("/api/runs/" + id + "/resume").status, 200);
  EXPECT_EQ(bare("/api/runs/" + id + "/pause").status, 200);
  for (const std::string unknown : {"ffff0000", "nosuch", "RUN-1"}) {
    const auto r = bare("/api/runs/" + unknown + "/step");
    EXPECT_EQ(r.status, 404) << unknown;
    EXPECT_EQ(r.json()["error"]["code"], "unknown_run") << unknown << ": " << r.body;
    EXPECT_EQ(http(port(), "GET", "/api/runs/" + unknown).json()["error"]["code"], "unknown_run") << unknown;
  }
  EXPECT_EQ(bare("/api/runs/" + id + "/cancel").status, 200);
  nlohmann::json st = nlohmann::json::object();
  for (int i = 0; i < 100 && st.value("status", "") != "cancelled"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    st = http(port(), "GET", "/api/runs/" + id).json();
  }
  EXPECT_EQ(st["status"], "cancelled");
  EXPECT_EQ(bare("/api/runs/" + id + "/cancel").status, 200);  // cancelling twice is no error
}

// A student's first request: a built-in map's name and little else. What is left out comes
// from the map's own problem (GET /api/maps/{name}), its time limit included; an unsolved
// answer has the same metrics keys, null.
TEST_F(Api, ABuiltInMapsOwnProblemFillsWhatARequestLeavesOut) {
  const nlohmann::json own = http(port(), "GET", "/api/maps/bugtrap").json()["problem"];
  auto r = http(port(), "POST", "/api/runs", R"({"map": "bugtrap", "paused": true})");
  ASSERT_EQ(r.status, 201) << r.body;
  EXPECT_EQ(r.json()["model"], own["model"]);
  EXPECT_EQ(r.json()["time_limit_s"], own["time_limit_s"]);
  http(port(), "DELETE", "/api/runs/" + r.json()["id"].get<std::string>());
  r = http(port(), "POST", "/api/plan", R"({"map": "bugtrap", "model": "bicycle", "planner": "bow"})");
  ASSERT_EQ(r.status, 200) << r.body;
  ASSERT_TRUE(r.json()["solved"].get<bool>()) << r.body.substr(0, 300);
  EXPECT_EQ(r.json()["model"], "bicycle");
  nlohmann::json filled = own;
  filled["model"] = "bicycle";
  expect_feasible(r.json(), filled.dump());
  // The request's own fields win; an inline map has no default problem, and the message for
  // a missing model names the choices, not a command-line flag.
  r = http(port(), "POST", "/api/runs", R"({"map": "bugtrap", "time_limit_s": 0.7, "paused": true})");
  ASSERT_EQ(r.status, 201) << r.body;
  EXPECT_EQ(r.json()["time_limit_s"], 0.7);
  http(port(), "DELETE", "/api/runs/" + r.json()["id"].get<std::string>());
  nlohmann::json inline_map = nlohmann::json::parse(unsolvable_problem(1.0));
  inline_map.erase("model");
  r = http(port(), "POST", "/api/plan", inline_map.dump());
  EXPECT_EQ(r.status, 422);
  EXPECT_EQ(r.json()["error"]["field"], "model");
  EXPECT_EQ(r.json()["error"]["message"].get<std::string>().find("--"), std::string::npos) << r.body;
  r = http(port(), "POST", "/api/plan", unsolvable_problem(0.3));
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_FALSE(r.json()["solved"].get<bool>());
  for (const char* key : {"length_m", "duration_s", "avg_speed", "avg_jerk", "min_clearance_m"})
    EXPECT_TRUE(r.json()["metrics"].contains(key) && r.json()["metrics"][key].is_null()) << key << ": " << r.body.substr(0, 300);
}

// A goal no path reaches (walled in) is said: at the start of a run's stream, before planning,
// and with a plan's answer.
TEST_F(Api, AGoalNoPathReachesIsSaid) {
  auto r = http(port(), "POST", "/api/runs", unsolvable_problem(0.5));
  ASSERT_EQ(r.status, 201) << r.body;
  const auto s = read_stream(server_->ws_port(), "/runs/" + r.json()["id"].get<std::string>());
  ASSERT_GE(s.messages.size(), 2u);
  EXPECT_EQ(s.messages[0]["type"], "run");
  EXPECT_EQ(s.messages[1]["type"], "notice");
  EXPECT_EQ(s.messages[1]["code"], "goal_unreachable");
  EXPECT_NE(s.messages[1]["message"].get<std::string>().find("radius 0.30 m"), std::string::npos);
  r = http(port(), "POST", "/api/plan", unsolvable_problem(0.2));
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.json()["warnings"][0]["code"], "goal_unreachable");
  r = http(port(), "POST", "/api/plan", bugtrap_problem_text());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_TRUE(r.json()["warnings"].empty()) << r.body;
}

// Another planner's parameter is accepted (a client may keep one set across planners) and
// said, with the answer and on a run's stream, since it changes nothing; the map's own
// defaults and a parameter two planners share are not.
TEST_F(Api, AnotherPlannersParameterIsSaidToChangeNothing) {
  auto r = http(port(), "POST", "/api/plan",
                R"({"map": "forest", "planner": "rrt", "time_limit_s": 2, "params": {"aim_first": false, "goal_bias": 0.1}})");
  ASSERT_EQ(r.status, 200) << r.body;
  ASSERT_EQ(r.json()["warnings"].size(), 1u) << r.body;
  EXPECT_EQ(r.json()["warnings"][0]["code"], "param_ignored");
  EXPECT_EQ(r.json()["warnings"][0]["field"], "params.aim_first");
  EXPECT_NE(r.json()["warnings"][0]["message"].get<std::string>().find("not a parameter of rrt (bowconnect and bow take it)"),
            std::string::npos)
      << r.body;
  r = http(port(), "POST", "/api/plan", R"({"map": "forest", "params": {"aim_first": false}})");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_TRUE(r.json()["warnings"].empty()) << r.body;
  r = http(port(), "POST", "/api/runs", R"({"map": "forest", "time_limit_s": 2, "params": {"heading_weight": 2}})");
  ASSERT_EQ(r.status, 201) << r.body;
  const auto s = read_stream(server_->ws_port(), "/runs/" + r.json()["id"].get<std::string>());
  ASSERT_GE(s.messages.size(), 2u);
  EXPECT_EQ(s.messages[1]["type"], "notice");
  EXPECT_EQ(s.messages[1]["code"], "param_ignored");
  EXPECT_NE(s.messages[1]["message"].get<std::string>().find("params.heading_weight is not a parameter of bowconnect"),
            std::string::npos);
}

// A map whose own time limit is above the server's cap gets the cap, not a refusal.
TEST(ApiDefaults, AMapsOwnTimeLimitAboveTheCapIsTheCap) {
  ServerProcess s({"--max-time-limit", "0.5"});
  auto r = http(s.http_port(), "POST", "/api/runs", R"({"map": "bugtrap", "paused": true})");
  ASSERT_EQ(r.status, 201) << r.body;
  EXPECT_EQ(r.json()["time_limit_s"], 0.5);
  EXPECT_EQ(http(s.http_port(), "POST", "/api/runs", R"({"map": "bugtrap", "time_limit_s": 2})").status, 422);
}

TEST_F(Api, CancelDuringARun) {
  auto c = http(port(), "POST", "/api/runs", unsolvable_problem(60.0));
  ASSERT_EQ(c.status, 201) << c.body;
  const std::string id = c.json()["id"];
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(http(port(), "DELETE", "/api/runs/" + id).status, 200);
  nlohmann::json st;
  for (int i = 0; i < 100; ++i) {
    st = http(port(), "GET", "/api/runs/" + id).json();
    if (st["status"] == "cancelled") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(st["status"], "cancelled");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  const auto s = read_stream(server_->ws_port(), "/runs/" + id);
  ASSERT_FALSE(s.messages.empty());
  EXPECT_EQ(s.messages.back()["status"], "cancelled");
}

TEST(ApiCapacity, BusyServerAnswers429And503WithRetryAfter) {
  ServerProcess s({"--max-runs", "1", "--max-plans", "1"});
  auto a = http(s.http_port(), "POST", "/api/runs", unsolvable_problem(30.0));
  ASSERT_EQ(a.status, 201);
  auto b = http(s.http_port(), "POST", "/api/runs", unsolvable_problem(30.0));
  EXPECT_EQ(b.status, 429);
  EXPECT_FALSE(b.retry_after.empty());
  auto slow = std::async(std::launch::async, [&] { return http(s.http_port(), "POST", "/api/plan", unsolvable_problem(2.0)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto busy = http(s.http_port(), "POST", "/api/plan", unsolvable_problem(1.0));
  EXPECT_EQ(busy.status, 503);
  EXPECT_FALSE(busy.retry_after.empty());
  EXPECT_EQ(slow.get().status, 200);  // the one that got in is unaffected
  EXPECT_EQ(http(s.http_port(), "DELETE", "/api/runs/" + a.json()["id"].get<std::string>()).status, 200);
}

TEST(ApiShutdown, SigtermDuringRunsExitsCleanly) {
  ServerProcess s;
  for (int i = 0; i < 2; ++i) ASSERT_EQ(http(s.http_port(), "POST", "/api/runs", unsolvable_problem(60.0)).status, 201);
  auto stream = std::async(std::launch::async, [&] {
    const auto id = http(s.http_port(), "POST", "/api/runs", unsolvable_problem(60.0)).json()["id"].get<std::string>();
    return read_stream(s.ws_port(), "/runs/" + id, 20.0);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(s.terminate(10.0), 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  const auto r = stream.get();
  EXPECT_TRUE(r.close_code == 1000 || r.close_code == 1001) << r.close_code;
}

TEST(ApiStatic, ServesTheWebFolderAndNothingOutsideIt) {
  const auto dir = test::temp_dir("web");
  std::ofstream(dir / "index.html") << "<!doctype html><title>studio</title>";
  ServerProcess s({"--web", dir.string()});
  const auto r = http(s.http_port(), "GET", "/");
  EXPECT_EQ(r.status, 200);
  EXPECT_NE(r.body.find("studio"), std::string::npos);
  EXPECT_NE(http(s.http_port(), "GET", "/../../../../etc/passwd").status, 200);
  EXPECT_NE(http(s.http_port(), "GET", "/%2e%2e/%2e%2e/etc/passwd").status, 200);
}

}  // namespace
}  // namespace bowc
