// The PNG and PGM decoder behind ROS occupancy maps (world/grey_image.hpp), from bytes.
#include <vector>

#include "fuzz_support.hpp"
#include "world/grey_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  bowc::fuzz::refusing_is_fine([&] {
    const bowc::GreyImage img = bowc::decode_grey_image(bytes, "map.png", "map.image", /*max_pixels=*/1 << 20);
    if (img.pixels.size() != static_cast<std::size_t>(img.width) * img.height) __builtin_trap();
  });
  return 0;
}
