// Vector maps (FORMATS.md): JSON text, then the map with its obstacles, inline occupancy layer
// and meshes (paths resolve against maps/), built into a World.
#include "fuzz_support.hpp"
#include "io/json_text.hpp"
#include "io/vector_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bowc::fuzz::refusing_is_fine([&] {
    const auto j = bowc::parse_json_text(bowc::fuzz::as_text(data, size), "map.json");
    (void)bowc::load_vector_map(j, bowc::fuzz::maps_dir(), "map", "fuzz", /*max_work=*/1e6);
  });
  return 0;
}
