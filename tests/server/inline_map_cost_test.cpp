// What the server's cap on an inline map's build cost (--max-map-work) lets through.
#include <filesystem>

#include <gtest/gtest.h>

#include "io/json_text.hpp"
#include "io/map_loader.hpp"
#include "server_config.hpp"
#include "support/test_paths.hpp"

namespace bowc {
namespace {
// The server refuses inline maps costlier to build than --max-map-work; every built-in map,
// sent inline as the studio's editor sends it, must fit well under the default.
TEST(VectorMapBuildCost, EveryBuiltInMapFitsTheServersDefaultCap) {
  const double cap = server::ServerConfig{}.max_map_work;
  int maps = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::maps_dir())) {
    const std::string name = e.path().filename().string();
    if (name.size() < 9 || name.substr(name.size() - 9) != ".map.json") continue;
    const nlohmann::json j = read_json_file(e.path(), "map");
    EXPECT_NO_THROW(load_map_json(j, e.path().parent_path(), "map", cap / 3)) << name;
    ++maps;
  }
  EXPECT_GE(maps, 10);
}

}  // namespace
}  // namespace bowc
