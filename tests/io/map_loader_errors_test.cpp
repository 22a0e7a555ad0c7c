// Every way a map can be wrong is an InputError naming the field, with a sentence that says
// what to change.
#include <gtest/gtest.h>

#include <cmath>

#include "util/input_error.hpp"
#include "io/map_loader.hpp"
#include "world/synthetic_maps.hpp"

namespace bowc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Caught {
  std::string field, message;
};

template <typename F>
Caught input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

#define EXPECT_MAP_ERROR(expr, want_field, want_text)                                      \
  do {                                                                                     \
    const Caught c_ = input_error_of([&] { (void)(expr); });                               \
    EXPECT_EQ(c_.field, want_field) << c_.message;                                         \
    EXPECT_NE(c_.message.find(want_text), std::string::npos) << "message: " << c_.message; \
  } while (0)

json base2d() { return {{"dimension", 2}, {"bounds", {{"min", {0, 0}}, {"max", {10, 10}}}}}; }

World load(const json& j) { return load_map_json(j, fs::temp_directory_path()); }

TEST(MapLoaderErrors, RosYamlProblems) {
  const fs::path dir = test::temp_dir("yamlerr");
  test::write_ros_yaml(dir / "noimg.yaml", "bugtrap.png", 0.05, 0, 0);
  EXPECT_MAP_ERROR(load_map_file(dir / "noimg.yaml"), "map.image",
                   "map image 'bugtrap.png' not found (looked in " + dir.string());
  test::write_text(dir / "bad.yaml", "image: [a.png\nresolution: 0.05\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "bad.yaml"), "map", "is not valid YAML");
  test::write_text(dir / "scalar.yaml", "just text\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "scalar.yaml"), "map", "must be a YAML mapping");
  test::write_grey_png(dir / "m.png", 2, 2, {255, 255, 255, 255});
  test::write_text(dir / "nores.yaml", "image: m.png\norigin: [0, 0, 0]\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "nores.yaml"), "map.resolution", "map.resolution is missing");
  test::write_text(dir / "negres.yaml", "image: m.png\nresolution: -0.1\norigin: [0, 0, 0]\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "negres.yaml"), "map.resolution", "must be a positive number");
  test::write_text(dir / "strres.yaml", "image: m.png\nresolution: fine\norigin: [0, 0, 0]\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "strres.yaml"), "map.resolution", "must be a number (got 'fine')");
  test::write_text(dir / "nanorg.yaml", "image: m.png\nresolution: 0.1\norigin: [.nan, 0, 0]\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "nanorg.yaml"), "map.origin[0]", "must be a finite number");
  test::write_text(dir / "yaw.yaml", "image: m.png\nresolution: 0.1\norigin: [0, 0, 0.3]\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "yaw.yaml"), "map.origin[2]", "rotated occupancy maps are not supported");
  test::write_text(dir / "thr.yaml", "image: m.png\nresolution: 0.1\norigin: [0, 0]\noccupied_thresh: 1.5\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "thr.yaml"), "map.occupied_thresh", "between 0 and 1");
  test::write_text(dir / "neg.yaml", "image: m.png\nresolution: 0.1\norigin: [0, 0]\nnegate: 2\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "neg.yaml"), "map.negate", "must be 0 or 1");
  test::write_text(dir / "raw.yaml", "image: m.png\nresolution: 0.1\norigin: [0, 0]\nmode: raw\n");
  EXPECT_MAP_ERROR(load_map_file(dir / "raw.yaml"), "map.mode", "'raw' is not supported");
  test::write_grey_png(dir / "black.png", 2, 2, {0, 0, 0, 0});
  test::write_ros_yaml(dir / "black.yaml", "black.png", 0.1, 0, 0);
  EXPECT_MAP_ERROR(load_map_file(dir / "black.yaml"), "map.image", "has no free pixel");
  test::write_text(dir / "junk.png", "not an image");
  test::write_ros_yaml(dir / "junk.yaml", "junk.png", 0.1, 0, 0);
  EXPECT_MAP_ERROR(load_map_file(dir / "junk.yaml"), "map.image", "neither a PNG nor a PGM");
}

TEST(MapLoaderErrors, FilesAndPrefixes) {
  EXPECT_MAP_ERROR(load_map_file("/nonexistent/x.yaml"), "map", "map file '/nonexistent/x.yaml' not found");
  const fs::path dir = test::temp_dir("fileerr");
  test::write_text(dir / "m.txt", "{}");
  EXPECT_MAP_ERROR(load_map_file(dir / "m.txt"), "map", "expected .yaml or .yml");
  test::write_text(dir / "m.json", "{\"bounds\": ");
  EXPECT_MAP_ERROR(load_map_file(dir / "m.json"), "map", "malformed JSON in m.json");
  // Nesting past the limit is refused before parsing, naming where it went too deep.
  test::write_text(dir / "deep.json", "{\"bounds\": {}, \"obstacles\": [" + std::string(100000, '[') + "]}");
  EXPECT_MAP_ERROR(load_map_file(dir / "deep.json"), "map.obstacles[0][0][0][0][0]", "nested deeper than 64 levels");
  EXPECT_MAP_ERROR(load_map_json(json{{"bounds", 3}}, dir, "problems[2].map"), "problems[2].map.bounds",
                   "problems[2].map.bounds must be an object");
  EXPECT_MAP_ERROR(load_map_json(json::array(), dir), "map", "must be a vector map object");
}

TEST(MapLoaderErrors, BoundsProblems) {
  json j = base2d();
  j["bounds"]["min"] = {std::nan(""), 0};
  EXPECT_MAP_ERROR(load(j), "map.bounds.min[0]", "map.bounds.min[0] must be a finite number (got NaN)");
  j = base2d();
  j["bounds"]["max"] = {10, std::numeric_limits<double>::infinity()};
  EXPECT_MAP_ERROR(load(j), "map.bounds.max[1]", "must be a finite number");
  j = base2d();
  j["bounds"]["max"] = {10, 0};
  EXPECT_MAP_ERROR(load(j), "map.bounds.max[1]", "must be greater than map.bounds.min[1]");
  j = base2d();
  j["bounds"]["min"] = {0, 0, 0};
  EXPECT_MAP_ERROR(load(j), "map.bounds.min", "must be an array of 2 numbers");
  j = base2d();
  j.erase("bounds");
  EXPECT_MAP_ERROR(load(j), "map.bounds", "map.bounds is missing");
  j = base2d();
  j["dimension"] = 4;
  EXPECT_MAP_ERROR(load(j), "map.dimension", "must be 2 or 3");
  j = base2d();
  j["sdf_resolution"] = 0.0001;  // 100k x 100k cells
  EXPECT_MAP_ERROR(load(j), "map.sdf_resolution", "more than the limit of 50000000");
  j = base2d();
  j["sdf_resolution"] = -1;
  EXPECT_MAP_ERROR(load(j), "map.sdf_resolution", "must be a positive number");
  j = base2d();
  j["name"] = 7;
  EXPECT_MAP_ERROR(load(j), "map.name", "must be a non-empty string");
}

TEST(MapLoaderErrors, ObstacleProblems) {
  json j = base2d();
  j["obstacles"] = {{{"type", "circle"}, {"center", {1, 1}}, {"radius", 1}},
                    {{"type", "rect"}, {"min", {1, 1}}, {"max", {2, 2}}},
                    {{"type", "triangle"}}};
  EXPECT_MAP_ERROR(load(j), "map.obstacles[2].type",
                   "unknown obstacle type 'triangle' in map.obstacles[2]: expected rect, circle or polygon");
  j["obstacles"] = {{{"type", "rect"}, {"min", {1, 1}}, {"max", {2, 2}}},
                    {{"type", "rect"}, {"min", {1, 1}}, {"max", {2, 2}}},
                    {{"type", "rect"}, {"min", {1, 1}}, {"max", {2, 2}}},
                    {{"type", "circle"}, {"center", {1, 1}}, {"radius", -0.5}}};
  EXPECT_MAP_ERROR(load(j), "map.obstacles[3].radius", "map.obstacles[3].radius must be a positive number (got -0.5)");
  j["obstacles"] = {{{"type", "circle"}, {"center", {1, "x"}}, {"radius", 1}}};
  EXPECT_MAP_ERROR(load(j), "map.obstacles[0].center[1]", "must be a finite number (got \"x\")");
  j["obstacles"] = {{{"type", "rect"}, {"min", {3, 1}}, {"max", {2, 2}}}};
  EXPECT_MAP_ERROR(load(j), "map.obstacles[0].max[0]", "must be at least map.obstacles[0].min[0]");
  j["obstacles"] = {{{"type", "polygon"}, {"points", {{0, 0}, {1, 1}}}}};
  EXPECT_MAP_ERROR(load(j), "map.obstacles[0].points", "at least 3");
  j["obstacles"] = {{{"type", "box"}, {"min", {1, 1, 1}}, {"max", {2, 2, 2}}}};
  EXPECT_MAP_ERROR(load(j), "map.obstacles[0].type", "needs a 3-D map");
  j["obstacles"] = {{{"radius", 1}}};
  EXPECT_MAP_ERROR(load(j), "map.obstacles[0].type", "map.obstacles[0].type is missing");
  j["obstacles"] = {42};
  EXPECT_MAP_ERROR(load(j), "map.obstacles[0]", "must be an object");
  j["obstacles"] = json::object();
  EXPECT_MAP_ERROR(load(j), "map.obstacles", "must be an array");

  json k = {{"dimension", 3}, {"bounds", {{"min", {0, 0, 0}}, {"max", {5, 5, 5}}}}};
  k["obstacles"] = {{{"type", "mesh"}, {"path", "missing.stl"}}};
  EXPECT_MAP_ERROR(load(k), "map.obstacles[0].path", "mesh file 'missing.stl' not found (looked in");
  k["obstacles"] = {{{"type", "circle"}, {"center", {1, 1}}, {"radius", 1}}};
  EXPECT_MAP_ERROR(load(k), "map.obstacles[0].type", "expected box, sphere or mesh");
  k.erase("obstacles");
  k["occupancy"] = "x.yaml";
  EXPECT_MAP_ERROR(load(k), "map.occupancy", "only supported in 2-D maps");
  json o = base2d();
  o["occupancy"] = "nowhere.yaml";
  EXPECT_MAP_ERROR(load(o), "map.occupancy", "not found");
}

TEST(MapLoaderErrors, OccupancyLayerProblems) {
  const fs::path dir = test::temp_dir("occlayer");
  test::write_grey_png(dir / "o.png", 4, 4, std::vector<std::uint8_t>(16, 255));
  test::write_ros_yaml(dir / "o.yaml", "o.png", 0.05, 0.0, 0.0);
  json j = {{"bounds", {{"min", {1000, 1000}}, {"max", {1001, 1001}}}}, {"occupancy", "o.yaml"}};
  EXPECT_MAP_ERROR(load_map_json(j, dir), "map.bounds", "lie so far apart");
  j["bounds"] = {{"min", {0.5, 0.5}}, {"max", {1, 1}}};  // beyond the 0.2 m image: all occupied
  EXPECT_MAP_ERROR(load_map_json(j, dir), "map.occupancy", "no free cell of 'o.yaml' lies inside map.bounds");
  j["bounds"] = {{"min", {0, 0}}, {"max", {1, 1}}};
  j["sdf_resolution"] = 0.1;
  EXPECT_MAP_ERROR(load_map_json(j, dir), "map.sdf_resolution", "cannot be combined with map.occupancy");
}

}  // namespace
}  // namespace bowc
