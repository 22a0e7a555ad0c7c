// ROS map_server YAML (world/occupancy_map.hpp), read from a file as users give it. The input
// is the YAML; beside it in the scratch directory are small images under the names the seeds
// use (map.png, map.pgm), so that a valid YAML goes on to build its World.
#include <fstream>
#include <iterator>

#include "fuzz_support.hpp"
#include "world/occupancy_map.hpp"

namespace {
void provide_images() {
  static const bool done = [] {
    for (const char* name : {"map.png", "map.pgm"}) {
      std::ifstream in(bowc::fuzz::maps_dir().parent_path() / "tests" / "fuzz" / "images" / name, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      bowc::fuzz::write_scratch(name, bytes);
    }
    return true;
  }();
  (void)done;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  provide_images();
  const auto yaml = bowc::fuzz::write_scratch("map.yaml", bowc::fuzz::as_text(data, size));
  bowc::fuzz::refusing_is_fine([&] { (void)bowc::load_occupancy_world(yaml, "map"); });
  return 0;
}
