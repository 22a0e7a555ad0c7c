// STL (ASCII and binary) and OBJ meshes (world/mesh_io.hpp), read from a file as users give
// them. Built twice, once per extension (BOWC_MESH_EXTENSION), since the name picks the format.
#include "fuzz_support.hpp"
#include "world/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = bowc::fuzz::write_scratch(std::string("mesh") + BOWC_MESH_EXTENSION, bowc::fuzz::as_text(data, size));
  bowc::fuzz::refusing_is_fine([&] { (void)bowc::read_mesh(path, "map.obstacles[0].file"); });
  return 0;
}
